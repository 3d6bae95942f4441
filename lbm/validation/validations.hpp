#pragma once
// The lbm validations that `velarium validate` knows; each also backs a test.
#include "io/validation.hpp"

#include <vector>

namespace velarium::lbm {
std::vector<io::Validation> validations();
}
