#pragma once
// A run that started but cannot go on (divergence): exit code 3, the last
// good checkpoint kept. Input problems are io::InputError (exit code 2).
#include <stdexcept>

namespace velarium::app {

struct RunError : std::runtime_error {
  using std::runtime_error::runtime_error;
};

}  // namespace velarium::app
