#pragma once
// Runs one registered lbm validation on MPI_COMM_WORLD, prints its records
// (rank 0) and asserts that every check passes.
#include "lbm/validation/validations.hpp"

#include <gtest/gtest.h>
#include <mpi.h>

#include <cstdio>
#include <string>

namespace velarium::lbm::test {

inline void expectValidationPasses(const std::string& name, bool full = false) {
  int rank = 0;
  MPI_Comm_rank(MPI_COMM_WORLD, &rank);
  for (const auto& v : validations()) {
    if (v.name != name) continue;
    io::ValidationOptions options;
    options.full = full;
    options.comm = MPI_COMM_WORLD;
    const auto checks = v.run(options);
    ASSERT_FALSE(checks.empty()) << name << " returned no checks";
    for (const auto& c : checks) {
      if (rank == 0)
        std::printf("  %-4s %-70s value %.6e ref %.6e error %.3e tol %.3e\n", c.pass ? "ok" : "FAIL",
                    c.quantity.c_str(), c.value, c.reference, c.error, c.tolerance);
      EXPECT_TRUE(c.pass) << c.quantity << ": value " << c.value << ", reference " << c.reference << ", error "
                          << c.error << " > tolerance " << c.tolerance;
    }
    return;
  }
  FAIL() << "no lbm validation named '" << name << "'";
}

}  // namespace velarium::lbm::test
