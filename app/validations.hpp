#pragma once
// Every validation `velarium validate` knows, from every room.
#include "io/validation.hpp"

#include <vector>

namespace velarium::app {
std::vector<io::Validation> allValidations();
}
