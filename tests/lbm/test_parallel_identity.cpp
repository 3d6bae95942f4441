#include "run_validation.hpp"

// Runs as 1 and as 2 ranks (RANKS 1 2): each compares MPI_COMM_WORLD with
// MPI_COMM_SELF in the same process, and 1 with 2 OpenMP threads.
TEST(LbmValidation, ParallelIdentity) { velarium::lbm::test::expectValidationPasses("parallel-identity"); }
