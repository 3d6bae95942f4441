#include "lbm/benchmark/wind_tunnel_benchmark.hpp"

#include "lbm/fluid.hpp"
#include "lbm/inflow/inlet_layer.hpp"
#include "lbm/lattice.hpp"
#include "lbm/obstacles/obstacle_links.hpp"
#include "lbm/outflow/sponge_layer.hpp"
#include "lbm/solver/case_geometry.hpp"

#include <algorithm>
#include <cmath>
#include <ctime>
#include <stdexcept>
#include <vector>

namespace velarium::lbm {

namespace {

// CPU time of the process (all its threads): on a shared machine it counts
// only what this run computed, not the time other jobs held the cores.
struct Clock {
  using time_point = double;
  static double now() {
    timespec t{};
    clock_gettime(CLOCK_PROCESS_CPUTIME_ID, &t);
    return double(t.tv_sec) + 1e-9 * double(t.tv_nsec);
  }
};
double seconds(double a, double b) { return b - a; }

FluidCase tunnelCase(const WindTunnelBenchmarkOptions& o) {
  FluidCase c;
  const int n = o.cells;
  c.blockSize = o.blockSize;
  c.cells = {n, n, n};
  c.unitsInput.dx = 1.0;
  c.unitsInput.viscosity = 1.5e-5;
  c.unitsInput.referenceVelocity = 40;
  c.unitsInput.mach = 0.1;
  c.min = {0, 0, 0};
  c.max = {double(n), double(n), double(n)};
  FaceBoundary& in = c.faces[0];
  in.type = FaceType::Velocity;
  in.velocity = {20, 0, 0};
  in.profile = Profile::Wind;
  in.wind.referenceHeight = n / 4.0;
  in.wind.minimumHeight = 2;
  in.timeFactor = TimeTable({0, 1000}, {0.5, 1.0});
  in.turbulence.intensity = {0.1, 0.08, 0.05};
  in.turbulence.lengthScale = {n / 8.0, n / 16.0, n / 16.0};
  c.faces[1].type = FaceType::Pressure;
  c.faces[1].spongeThickness = n / 16.0;
  c.faces[2].type = c.faces[3].type = c.faces[5].type = FaceType::Slip;
  c.faces[4].type = FaceType::Wall;  // ground
  Obstacle building;
  building.name = "building";
  building.kind = ObstacleKind::Box;
  building.lower = {n / 4.0, 7 * n / 16.0, -1};
  building.upper = {n / 4.0 + n / 8.0, 9 * n / 16.0, n / 4.0};
  Obstacle mast;
  mast.name = "mast";
  mast.kind = ObstacleKind::Cylinder;
  mast.center = {n / 2.0, n / 2.0, n / 4.0};
  mast.radius = n / 32.0;
  mast.length = n / 2.0;
  c.obstacles = {building, mast};
  if (o.leaves("obstacles")) c.obstacles.clear();
  if (o.leaves("turbulence")) {
    in.turbulence = {};
    in.timeFactor = TimeTable();
  }
  if (o.leaves("profile")) in.profile = Profile::Uniform;
  if (o.leaves("outlet")) {
    c.faces[1].type = FaceType::Slip;
    c.faces[1].spongeThickness = 0;
  }
  if (o.leaves("inlet")) in.type = FaceType::Slip;
  return c;
}

template <class L, class Real>
WindTunnelBenchmarkResult run(const WindTunnelBenchmarkOptions& o, MPI_Comm comm) {
  WindTunnelBenchmarkResult r;
  const int n = o.cells, nb = n / o.blockSize;
  // Bulk: periodic box.
  DomainSpec bulkSpec{{nb, nb, nb}, o.blockSize, {true, true, true}};
  Domain bulkDomain(bulkSpec, comm);
  Geometry all;
  all.cellType = [](const std::array<long, 3>&) { return CellType::Fluid; };
  auto atRest = [](const std::array<long, 3>&, double& rho, std::array<double, 3>& u) {
    rho = 1;
    u = {0.05, 0, 0};
  };
  Fluid<L, Real> bulk(bulkDomain, o.collision, all);
  bulk.initialize(atRest);
  // Tunnel.
  const FluidCase c = tunnelCase(o);
  const Units units = c.units();
  const ObstacleSet obstacles(c.obstacles, c.min, units.dx());
  DomainSpec spec{{nb, nb, nb}, o.blockSize, {false, false, false}};
  Domain domain(spec, comm, [&](const std::array<int, 3>& b) { return blockHasFluid(c, obstacles, b); });
  CollisionParams cp = o.collision;
  Fluid<L, Real> tunnel(domain, cp, caseGeometry(c, obstacles));
  const double u0 = units.velocityToLattice(10);
  tunnel.initialize([&](const std::array<long, 3>&, double& rho, std::array<double, 3>& u) {
    rho = 1;
    u = {u0, 0, 0};
  });
  ObstacleLinks<L, Real> links(tunnel, obstacles);
  const bool withSponge = !o.leaves("sponge") && !o.leaves("outlet");
  SpongeLayer<L, Real> sponge(tunnel, withSponge ? std::vector{SpongeFace{1, n / 16, 0.05}} : std::vector<SpongeFace>{},
                              1.0, {}, false);
  const InletLayer<L, Real> inlet(tunnel, o.leaves("inlet_layer") ? std::vector<int>{} : std::vector<int>{0});
  // The bulk and the tunnel trade their population arrays after every group
  // of steps, so each runs on both: where an array lands in memory changed
  // the same kernel's speed by up to 6.7 % between processes (two bulk boxes,
  // one allocated before the tunnel, one after), as much as the boundaries
  // cost. The values are each other's (both even, at rest or nearly); the
  // kernels' speed does not depend on them.
  const bool trade = bulk.blocks().size() == tunnel.blocks().size();
  auto tradePopulations = [&] {
    if (!trade) return;
    for (std::size_t lb = 0; lb < bulk.blocks().size(); ++lb) std::swap(bulk.blocks()[lb].f, tunnel.blocks()[lb].f);
  };

  long steps = o.steps;
  if (steps <= 0) {
    for (int i = 0; i < 4; ++i) bulk.step();
    MPI_Barrier(comm);
    const auto t0 = Clock::now();
    for (int i = 0; i < 4; ++i) bulk.step();
    double dt = seconds(t0, Clock::now()) / 4;
    MPI_Allreduce(MPI_IN_PLACE, &dt, 1, MPI_DOUBLE, MPI_MAX, comm);
    steps = std::max(4L, long(2.0 / dt));
  }
  steps = (steps + 7) / 8 * 8;  // groups of four, on each set of arrays in turn
  // The inlet layer and the sponge run inside the step, on each chunk the
  // kernel has loaded (as CaseFluid::step does), too finely to be timed
  // call by call: their share is the difference to steps without them.
  const typename Fluid<L, Real>::ChunkHook layers = [&](int lb, std::size_t chunk, Real* f, int) {
    inlet.applyChunk(tunnel, lb, chunk, f);
    sponge.applyChunk(tunnel, lb, chunk, f);
  };
  auto tunnelStep = [&](bool withLayers) {
    sponge.prepare(tunnel);
    if (withLayers) tunnel.step(layers);
    else tunnel.step();
  };
  for (int i = 0; i < 4; ++i) {  // warm-up
    tunnelStep(true);
    links.apply(tunnel);
  }
  // Interleaved in groups of four steps (the sponge acts in one step of
  // four), so a change of machine load during the run affects all alike:
  // the bulk, the tunnel, and the tunnel without its layers.
  double bulkTime = 0, stepTime = 0, linkTime = 0, bareTime = 0;
  double bulkTimes[2] = {0, 0};  // on its own arrays, on the tunnel's
  // One per two groups of four steps (one on each set of arrays): how much
  // the host's drift moves the ratio.
  std::vector<double> groupOverheads;
  double pairBulk = 0, pairTunnel = 0;
  const double bulkCells = double(bulkDomain.allocatedCells()), tunnelCells = double(domain.allocatedCells());
  for (long i = 0; i < steps; i += 4) {
    MPI_Barrier(comm);
    const auto a0 = Clock::now();
    const int which = int(i / 4 % 2);
    for (int k = 0; k < 4; ++k) bulk.step();
    MPI_Barrier(comm);
    const double bulkGroup = seconds(a0, Clock::now());
    bulkTime += bulkGroup;
    bulkTimes[which] += bulkGroup;
    double tunnelGroup = 0;
    for (int k = 0; k < 4; ++k) {
      const auto a = Clock::now();
      tunnelStep(true);
      const auto b = Clock::now();
      links.apply(tunnel);
      const auto d = Clock::now();
      stepTime += seconds(a, b);
      linkTime += seconds(b, d);
      tunnelGroup += seconds(a, d);
    }
    pairBulk += bulkGroup;
    pairTunnel += tunnelGroup;
    if (which == 1) {
      groupOverheads.push_back((pairTunnel / tunnelCells) / (pairBulk / bulkCells) - 1);
      pairBulk = pairTunnel = 0;
    }
    MPI_Barrier(comm);
    for (int k = 0; k < 4; ++k) {
      const auto a = Clock::now();
      tunnelStep(false);
      bareTime += seconds(a, Clock::now());
      links.apply(tunnel);
    }
    tradePopulations();
    MPI_Barrier(comm);
  }
  const double tunnelTime = stepTime + linkTime;
  r.bulkPlacement = trade && bulkTimes[0] > 0 ? bulkTimes[1] / bulkTimes[0] - 1 : 0;
  r.cells = bulkDomain.allocatedCells();
  r.tunnelCells = domain.allocatedCells();
  r.steps = steps;
  r.bulkSecondsPerCell = bulkTime / double(steps) / double(r.cells);
  r.tunnelSecondsPerCell = tunnelTime / double(steps) / double(r.tunnelCells);
  r.overhead = r.tunnelSecondsPerCell / r.bulkSecondsPerCell - 1;
  std::sort(groupOverheads.begin(), groupOverheads.end());
  const auto quantile = [&](double q) {
    return groupOverheads[std::size_t(q * double(groupOverheads.size() - 1) + 0.5)];
  };
  r.groupOverhead = {quantile(0.25), quantile(0.5), quantile(0.75)};
  r.stepShare = stepTime / tunnelTime;
  r.obstacleShare = linkTime / tunnelTime;
  r.layerShare = (stepTime - bareTime) / tunnelTime;
  long counts[2] = {long(links.size()), long(sponge.size())};
  MPI_Allreduce(MPI_IN_PLACE, counts, 2, MPI_LONG, MPI_SUM, comm);
  r.links = counts[0];
  r.spongeCells = counts[1];
  return r;
}

}  // namespace

WindTunnelBenchmarkResult runWindTunnelBenchmark(const WindTunnelBenchmarkOptions& o, MPI_Comm comm) {
  if (o.cells % o.blockSize != 0) throw std::invalid_argument("bench: --cells must be a multiple of --block");
  const bool dbl = o.precision == "double";
  if (o.lattice == "D3Q19") return dbl ? run<D3Q19, double>(o, comm) : run<D3Q19, float>(o, comm);
  if (o.lattice == "D3Q27") return dbl ? run<D3Q27, double>(o, comm) : run<D3Q27, float>(o, comm);
  throw std::invalid_argument("bench: unknown lattice " + o.lattice);
}

}  // namespace velarium::lbm
