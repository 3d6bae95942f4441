#pragma once
// The membrane validations that `velarium validate` knows; each also backs a test.
#include "io/validation.hpp"

#include <vector>

namespace velarium::membrane {
std::vector<io::Validation> validations();
}
