#include "run_validation.hpp"

TEST(LbmValidation, ChannelInletOutlet) { velarium::lbm::test::expectValidationPasses("channel-inlet-outlet"); }
