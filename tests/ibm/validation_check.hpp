#pragma once
// Prints every check of a validation (rank 0) and asserts it passed.
#include "io/validation.hpp"

#include <gtest/gtest.h>
#include <mpi.h>

#include <cstdio>
#include <vector>

inline void expectAll(const std::vector<velarium::io::CheckResult>& checks) {
  ASSERT_FALSE(checks.empty());
  int rank = 0;
  MPI_Comm_rank(MPI_COMM_WORLD, &rank);
  for (const auto& c : checks) {
    if (rank == 0)
      std::printf("%-22s %-60s value %.6g  reference %.6g  error %.3g (tolerance %.3g)\n", c.name.c_str(),
                  c.quantity.c_str(), c.value, c.reference, c.error, c.tolerance);
    EXPECT_TRUE(c.pass) << c.quantity << ": " << c.value << " vs " << c.reference;
  }
}
