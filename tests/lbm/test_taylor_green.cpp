#include "run_validation.hpp"

TEST(LbmValidation, TaylorGreen) { velarium::lbm::test::expectValidationPasses("taylor-green"); }
