#include "coupling/validation/validations.hpp"

namespace velarium::coupling {

// Each entry names a check that lives beside it in this folder.
std::vector<io::Validation> validations() { return {}; }

}  // namespace velarium::coupling
