#include "lbm/benchmark/lattice_benchmark.hpp"

#include "lbm/benchmark/bandwidth.hpp"
#include "lbm/fluid.hpp"
#include "lbm/lattice.hpp"

#include <omp.h>

#include <chrono>
#include <algorithm>
#include <cmath>
#include <stdexcept>

namespace velarium::lbm {

namespace {

// The slowest rank's time of f(), all ranks starting together.
template <class F>
double timedOnAllRanks(MPI_Comm comm, F&& f) {
  MPI_Barrier(comm);
  const auto t0 = std::chrono::steady_clock::now();
  f();
  double t = std::chrono::duration<double>(std::chrono::steady_clock::now() - t0).count();
  MPI_Allreduce(MPI_IN_PLACE, &t, 1, MPI_DOUBLE, MPI_MAX, comm);
  return t;
}

// Kernel batches and in-place sweeps alternate, and each side keeps its best
// round: both are then measured under the same (best observed) conditions of
// a shared host, whose bandwidth drifts within seconds.
template <class L, class Real>
void measure(const BenchmarkOptions& o, MPI_Comm comm, BenchmarkResult& r) {
  DomainSpec spec;
  const int nb = std::max(1, o.cells / o.blockSize);
  spec.blocks = {nb, nb, nb};
  spec.blockSize = o.blockSize;
  spec.periodic = {true, true, true};
  Domain domain(spec, comm);
  Geometry geo;
  geo.cellType = [](const std::array<long, 3>&) { return CellType::Fluid; };
  Fluid<L, Real> fluid(domain, o.collision, geo);
  const double twoPi = 2 * M_PI;
  const long n = spec.blocks[0] * long(spec.blockSize);
  fluid.initialize([&](const std::array<long, 3>& c, double& rho, std::array<double, 3>& u) {
    rho = 1;
    u = {0.05 * std::sin(twoPi * c[1] / n), 0.05 * std::sin(twoPi * c[2] / n), 0.05 * std::sin(twoPi * c[0] / n)};
  });
  // A body force small enough not to accelerate the flow noticeably over the
  // run: the point is the forced kernel's cost, whose force arrays it reads.
  if (o.forced) {
    const std::size_t cells = BlockShape(spec.blockSize).cells;
    for (std::size_t b = 0; b < domain.localBlocks().size(); ++b) {
      Real* f = fluid.force(int(b));
      std::fill(f, f + cells, Real(1e-7));
    }
  }
  // The bound: every rank sweeps as many cells as it updates.
  InPlaceSweep sweep(L::Q, domain.localBlocks().size() * std::size_t(spec.blockSize) * spec.blockSize * spec.blockSize,
                     int(sizeof(Real)));
  for (int i = 0; i < 4; ++i) fluid.step();  // warm-up: pages, caches, threads

  // Batches of about 0.25 s (an even number of steps: both AA parities).
  long batch = 2;
  if (o.steps > 0) {
    batch = std::max(2L, long(o.steps) / o.rounds / 2 * 2);
  } else {
    const double t = timedOnAllRanks(comm, [&] { for (int i = 0; i < 4; ++i) fluid.step(); }) / 4;
    batch = std::max(2L, long(0.25 / t) / 2 * 2);
  }
  double bestKernel = 1e30, bestSweep = 1e30;
  for (int round = 0; round < o.rounds; ++round) {
    bestKernel = std::min(bestKernel, timedOnAllRanks(comm, [&] { for (long i = 0; i < batch; ++i) fluid.step(); }));
    for (int k = 0; k < 3; ++k) bestSweep = std::min(bestSweep, timedOnAllRanks(comm, [&] { sweep.run(); }));
  }
  double bytes = sweep.bytesPerSweep();
  MPI_Allreduce(MPI_IN_PLACE, &bytes, 1, MPI_DOUBLE, MPI_SUM, comm);
  r.steps = batch * o.rounds;
  r.mlups = double(domain.allocatedCells()) * double(batch) / bestKernel / 1e6;
  r.bandwidthGBs = bytes / bestSweep / 1e9;
  // The forced kernel also reads three force values per cell.
  r.boundMlups = r.bandwidthGBs * 1e9 / ((2.0 * L::Q + (o.forced ? 3 : 0)) * sizeof(Real)) / 1e6;
}

}  // namespace

BenchmarkResult runLatticeBenchmark(const BenchmarkOptions& o, MPI_Comm comm) {
  if (o.cells % o.blockSize != 0) throw std::invalid_argument("bench: --cells must be a multiple of --block");
  if (o.rounds < 1) throw std::invalid_argument("bench: --rounds must be at least 1");
  BenchmarkResult r;
  MPI_Comm_size(comm, &r.ranks);
  r.threads = omp_get_max_threads();
  const bool dbl = o.precision == "double";
  const long n = o.cells;
  r.cells = n * n * n;
  if (o.lattice == "D3Q19") dbl ? measure<D3Q19, double>(o, comm, r) : measure<D3Q19, float>(o, comm, r);
  else if (o.lattice == "D3Q27") dbl ? measure<D3Q27, double>(o, comm, r) : measure<D3Q27, float>(o, comm, r);
  else throw std::invalid_argument("bench: unknown lattice " + o.lattice);
  r.fraction = r.mlups / r.boundMlups;
  // STREAM figures for reference, summed over ranks that ran simultaneously.
  BandwidthResult bw;
  MPI_Barrier(comm);
  measureStream(bw);
  MPI_Allreduce(MPI_IN_PLACE, &bw.copyGBs, 1, MPI_DOUBLE, MPI_SUM, comm);
  MPI_Allreduce(MPI_IN_PLACE, &bw.triadGBs, 1, MPI_DOUBLE, MPI_SUM, comm);
  r.streamCopyGBs = bw.copyGBs;
  r.streamTriadGBs = bw.triadGBs;
  return r;
}

}  // namespace velarium::lbm
