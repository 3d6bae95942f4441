// The catenoid validation: every check must pass (quick version here, the
// mesh-convergence study in the long test).
#include "membrane/formfinding/validation/catenoid.hpp"
#include "membrane/formfinding/validation/sail.hpp"

#include <gtest/gtest.h>

#include <cstdio>

namespace velarium::membrane {
namespace {

void expectAllPass(const std::vector<io::CheckResult>& checks) {
  ASSERT_FALSE(checks.empty());
  for (const auto& c : checks) {
    std::printf("%-10s %-58s %.7g (ref %.7g) err %.3e tol %.1e %s\n", c.name.c_str(), c.quantity.c_str(), c.value,
                c.reference, c.error, c.tolerance, c.pass ? "pass" : "FAIL");
    EXPECT_TRUE(c.pass) << c.quantity << ": " << c.value << " vs " << c.reference;
  }
}

TEST(Catenoid, Quick) { expectAllPass(catenoidValidation({})); }

TEST(Sail, Quick) { expectAllPass(sailValidation({})); }

TEST(CatenoidLong, MeshConvergence) {
  io::ValidationOptions o;
  o.full = true;
  expectAllPass(catenoidValidation(o));
}

}  // namespace
}  // namespace velarium::membrane
