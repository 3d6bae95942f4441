#include "run_validation.hpp"

TEST(LbmValidation, Poiseuille) { velarium::lbm::test::expectValidationPasses("poiseuille"); }
