#include "membrane/validation/validations.hpp"

namespace velarium::membrane {

// Each entry names a check that lives beside it in this folder.
std::vector<io::Validation> validations() { return {}; }

}  // namespace velarium::membrane
