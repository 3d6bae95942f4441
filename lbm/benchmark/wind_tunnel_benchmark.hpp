#pragma once
// `velarium bench --wind-tunnel`: what the wind-tunnel boundaries cost. The
// same n^3 box is stepped twice in one run: fully periodic (bulk kernel
// only), and as a wind tunnel (log-law inlet with synthetic turbulence and a
// gust table, pressure outlet with a sponge, slip sides and top, wall
// ground, a box building and a cylinder mast with Bouzidi walls and loads).
// The overhead is (tunnel time per cell - bulk time per cell) / bulk time
// per cell, with the separate passes also timed on their own; the two
// trade their population arrays after every group of steps.
#include "lbm/kernel/collision_model.hpp"

#include <mpi.h>

#include <algorithm>
#include <array>
#include <string>
#include <vector>

namespace velarium::lbm {

struct WindTunnelBenchmarkOptions {
  std::string lattice = "D3Q19";
  std::string precision = "double";
  CollisionParams collision{};
  int cells = 128;
  int blockSize = 32;
  int steps = 0;  // 0: about two seconds per variant; rounded up to a multiple of 8
  // Parts left out, to see what each costs (the difference of two runs'
  // overheads): obstacles, sponge, inlet_layer, turbulence (and the gust
  // table), profile (uniform inflow), outlet (slip instead of pressure),
  // inlet (slip instead of velocity).
  std::vector<std::string> without;
  bool leaves(const std::string& part) const { return std::find(without.begin(), without.end(), part) != without.end(); }
};

struct WindTunnelBenchmarkResult {
  double bulkSecondsPerCell = 0, tunnelSecondsPerCell = 0;
  double overhead = 0;  // (tunnel - bulk) / bulk
  // The bulk kernel on the tunnel's population arrays against its own, -1:
  // what the arrays' place in memory alone does to the same kernel (0 when
  // the tunnel has fewer blocks and the two cannot trade arrays).
  double bulkPlacement = 0;
  // The same ratio for each eight interleaved steps (bulk, then tunnel, in
  // two groups of four, one on each set of arrays): its quartiles and
  // median. Their spread is the host's drift within the run (other guests'
  // memory traffic slows the tunnel's scattered boundary accesses more than
  // the bulk's streams).
  std::array<double, 3> groupOverhead{};
  // Of the tunnel time: the step (kernel, ghost exchange, and the inlet layer
  // and sponge that run inside it chunk by chunk), the obstacle links after
  // it, and the part of the step spent in the inlet layer and sponge (the
  // difference to steps without them, interleaved with the others).
  double stepShare = 0, obstacleShare = 0, layerShare = 0;
  long cells = 0, tunnelCells = 0, links = 0, spongeCells = 0, steps = 0;
};

WindTunnelBenchmarkResult runWindTunnelBenchmark(const WindTunnelBenchmarkOptions& options, MPI_Comm comm);

}  // namespace velarium::lbm
