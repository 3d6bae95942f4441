// The ibm validations that compare rank layouts; run on 1 and 2 ranks.
#include "ibm/validation/moving_plate.hpp"
#include "validation_check.hpp"

using namespace velarium;

TEST(Validation, ForceIdentity) { expectAll(ibm::forceIdentity({})); }
TEST(Validation, OscillatingPlate) { expectAll(ibm::oscillatingPlate({})); }
