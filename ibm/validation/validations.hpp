#pragma once
// The ibm validations that `velarium validate` knows; each also backs a test.
#include "io/validation.hpp"

#include <vector>

namespace velarium::ibm {
std::vector<io::Validation> validations();
}
