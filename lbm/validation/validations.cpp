#include "lbm/validation/validations.hpp"

namespace velarium::lbm {

// Each entry names a check that lives beside it in this folder.
std::vector<io::Validation> validations() { return {}; }

}  // namespace velarium::lbm
