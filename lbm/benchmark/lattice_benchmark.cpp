#include "lbm/benchmark/lattice_benchmark.hpp"

#include "lbm/benchmark/bandwidth.hpp"
#include "lbm/fluid.hpp"
#include "lbm/lattice.hpp"

#include <omp.h>

#include <chrono>
#include <cmath>
#include <stdexcept>

namespace velarium::lbm {

namespace {

template <class L, class Real>
double timeKernel(const BenchmarkOptions& o, MPI_Comm comm, long& steps) {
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
  auto now = [] { return std::chrono::steady_clock::now(); };
  for (int i = 0; i < 4; ++i) fluid.step();  // warm-up: pages, caches, threads
  long nsteps = o.steps;
  if (nsteps <= 0) {
    MPI_Barrier(comm);
    auto t0 = now();
    for (int i = 0; i < 4; ++i) fluid.step();
    double dt = std::chrono::duration<double>(now() - t0).count() / 4;
    MPI_Allreduce(MPI_IN_PLACE, &dt, 1, MPI_DOUBLE, MPI_MAX, comm);
    nsteps = std::max(4L, long(2.0 / dt) / 2 * 2);
  }
  MPI_Barrier(comm);
  auto t0 = now();
  for (long i = 0; i < nsteps; ++i) fluid.step();
  MPI_Barrier(comm);
  double t = std::chrono::duration<double>(now() - t0).count();
  steps = nsteps;
  return double(domain.allocatedCells()) * nsteps / t / 1e6;
}

}  // namespace

BenchmarkResult runLatticeBenchmark(const BenchmarkOptions& o, MPI_Comm comm) {
  if (o.cells % o.blockSize != 0) throw std::invalid_argument("bench: --cells must be a multiple of --block");
  BenchmarkResult r;
  MPI_Comm_size(comm, &r.ranks);
  r.threads = omp_get_max_threads();
  const bool dbl = o.precision == "double";
  const int q = o.lattice == "D3Q27" ? 27 : 19;
  const long n = o.cells;
  r.cells = n * n * n;
  if (o.lattice == "D3Q19") r.mlups = dbl ? timeKernel<D3Q19, double>(o, comm, r.steps) : timeKernel<D3Q19, float>(o, comm, r.steps);
  else if (o.lattice == "D3Q27") r.mlups = dbl ? timeKernel<D3Q27, double>(o, comm, r.steps) : timeKernel<D3Q27, float>(o, comm, r.steps);
  else throw std::invalid_argument("bench: unknown lattice " + o.lattice);
  // The bound: every rank sweeps its share of the same number of cells.
  int ranks = r.ranks;
  const std::size_t perRank = std::size_t(r.cells / ranks);
  MPI_Barrier(comm);
  BandwidthResult bw = measureBandwidth(q, perRank, dbl ? 8 : 4);
  // Aggregate bandwidth over ranks that measured simultaneously.
  MPI_Allreduce(MPI_IN_PLACE, &bw.inPlaceGBs, 1, MPI_DOUBLE, MPI_SUM, comm);
  MPI_Allreduce(MPI_IN_PLACE, &bw.copyGBs, 1, MPI_DOUBLE, MPI_SUM, comm);
  MPI_Allreduce(MPI_IN_PLACE, &bw.triadGBs, 1, MPI_DOUBLE, MPI_SUM, comm);
  r.bandwidthGBs = bw.inPlaceGBs;
  r.streamCopyGBs = bw.copyGBs;
  r.streamTriadGBs = bw.triadGBs;
  r.boundMlups = bw.inPlaceGBs * 1e9 / (2.0 * q * (dbl ? 8 : 4)) / 1e6;
  r.fraction = r.mlups / r.boundMlups;
  return r;
}

}  // namespace velarium::lbm
