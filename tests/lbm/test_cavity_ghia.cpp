#include "run_validation.hpp"

TEST(LbmValidation, CavityGhia) { velarium::lbm::test::expectValidationPasses("cavity-ghia"); }
