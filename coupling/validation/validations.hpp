#pragma once
// The coupling validations that `velarium validate` knows; each also backs a test.
#include "io/validation.hpp"

#include <vector>

namespace velarium::coupling {
std::vector<io::Validation> validations();
}
