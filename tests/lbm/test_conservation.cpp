#include "run_validation.hpp"

TEST(LbmValidation, Conservation) { velarium::lbm::test::expectValidationPasses("conservation"); }
