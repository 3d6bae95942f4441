#pragma once
// The one exception type for mistakes in user input (case files, --set,
// missing files). Its message is a single line that already names the file,
// line, key, value and what would be valid, so the CLI prints it as is and
// exits with code 2.
#include <stdexcept>
#include <string>

namespace velarium::io {

class InputError : public std::runtime_error {
 public:
  using std::runtime_error::runtime_error;
};

}  // namespace velarium::io
