#pragma once
// `velarium bench`: a periodic box of the bulk kernel against the in-place
// bandwidth bound measured in the same run.
#include "lbm/kernel/collision_model.hpp"

#include <mpi.h>

#include <string>

namespace velarium::lbm {

struct BenchmarkOptions {
  std::string lattice = "D3Q19";
  std::string precision = "double";
  CollisionParams collision{};
  int cells = 128;      // edge of the cubic box
  int blockSize = 64;
  int steps = 0;        // 0: batches of about 0.25 s
  int rounds = 8;       // alternating kernel batches and bandwidth sweeps
  bool forced = false;  // a uniform body force on every cell (the forced kernel)
};

struct BenchmarkResult {
  double mlups = 0, boundMlups = 0, fraction = 0;
  double bandwidthGBs = 0, streamCopyGBs = 0, streamTriadGBs = 0;
  int threads = 1, ranks = 1;
  long cells = 0;
  long steps = 0;
};

BenchmarkResult runLatticeBenchmark(const BenchmarkOptions& options, MPI_Comm comm);

}  // namespace velarium::lbm
