// Stability of LES at wind-engineering Reynolds numbers (issue 4): a square
// prism D = 10 m across a uniform 20 m/s wind of air (nu = 1.5e-5 m^2/s),
// Re = U D / nu = 1.3e7, on a grid of 6 cells per D, so the boundary layers
// and most of the wake are sub-grid: regularized collision (plain, then
// recursive) + Smagorinsky (C_s = 0.14) at tau - 1/2 = 1.4e-7. The prism
// spans a periodic y (2.7 D); slip planes at z 10.7 D apart (blockage
// 9.4 %); velocity inlet 4 D in front, pressure outlet with a 2 D sponge
// 11 D behind; impulsive start from the uniform wind. Built from a FluidCase through makeFluidSolver, the
// path a case file takes.
//
// Quick: 3 flow-through times (L/U of the 16 D domain); --full: 50. Checks
// over the whole run: every cell finite (maxLatticeSpeed is NaN otherwise),
// the largest lattice speed below 0.3 (Ma 0.52; the first sign of a
// diverging run is a speed near c_s = 0.577), the mass within 1 % of its
// start (the outlet holds the density; a drift means the outflow is not
// stable), and (--full) the mean drag coefficient c_D = F_x / (rho/2 U^2 D b) after
// the first flow-through within 25 % of c_f,0 = 2.1, the force coefficient
// of a square section with sharp corners (EN 1991-1-4, Figure 7.23, d/b = 1;
// Re-independent above about 1e4, sharp edges fix the separation): a broad
// band, for a 6-cell body, 9 % blockage and a few shedding cycles.
#include "lbm/options/fluid_case.hpp"
#include "lbm/solver/fluid_solver.hpp"
#include "lbm/validation/checks.hpp"
#include "lbm/validation/support.hpp"

#include <mpi.h>

#include <algorithm>
#include <cmath>
#include <cstdio>
#include <cstdlib>
#include <limits>
#include <string>

namespace velarium::lbm::validation {

namespace {

constexpr double kD = 10, kU = 20, kNu = 1.5e-5, kRho = 1.2;

// cellsPerD: 6 for the checks; VELARIUM_HRS_CELLS (a multiple of 2) scales
// the whole grid for a resolution study.
FluidCase prismInWind(int cellsPerD, bool recursive) {
  const int Lx = 16 * cellsPerD, Ly = 16 * cellsPerD / 6, Lz = 64 * cellsPerD / 6;
  const double dx = kD / cellsPerD;
  FluidCase c;
  c.collision.model = CollisionModel::Regularized;
  c.collision.recursive = recursive;
  c.collision.les = true;
  c.collision.smagorinsky = 0.14;
  c.blockSize = Ly % 16 == 0 && Lz % 16 == 0 ? 16 : 8;
  c.cells = {Lx, Ly, Lz};
  c.min = {0, 0, 0};
  c.max = {Lx * dx, Ly * dx, Lz * dx};
  c.unitsInput.dx = dx;
  c.unitsInput.viscosity = kNu;
  c.unitsInput.density = kRho;
  c.unitsInput.referenceVelocity = kU;
  c.unitsInput.dt = 0.1 * dx / kU;  // U -> 0.1 lattice
  c.collision.tau = c.units().tau();
  c.initialVelocity = {kU, 0, 0};
  FaceBoundary& in = c.faces[0];
  in.type = FaceType::Velocity;
  in.velocity = {kU, 0, 0};
  FaceBoundary& out = c.faces[1];
  out.type = FaceType::Pressure;
  out.spongeThickness = 2 * kD;
  c.faces[2].type = c.faces[3].type = FaceType::Periodic;
  c.faces[4].type = c.faces[5].type = FaceType::Slip;
  // Faces on cell faces; one cell above the mid-plane, so the shedding does
  // not wait for round-off to break the symmetry.
  Obstacle prism;
  prism.name = "prism";
  prism.kind = ObstacleKind::Box;
  prism.lower = {4 * kD, -dx, (Lz / 2 - cellsPerD / 2 + 1) * dx};
  prism.upper = {5 * kD, (Ly + 1) * dx, (Lz / 2 + cellsPerD / 2 + 1) * dx};
  prism.interpolated = false;  // q = 1/2 on every link of an aligned box
  c.obstacles = {prism};
  return c;
}

// Mean lattice density of the fluid cells, over all ranks.
double meanDensity(const FluidSolver& solver, MPI_Comm comm) {
  const FieldSnapshot f = solver.fields();
  double sum[2] = {0, 0};
  for (std::size_t k = 0; k < f.pressure.size(); ++k) {
    if (CellType(f.cellType[k]) != CellType::Fluid) continue;
    sum[0] += solver.units().pressureToLatticeDensity(f.pressure[k]);
    sum[1] += 1;
  }
  MPI_Allreduce(MPI_IN_PLACE, sum, 2, MPI_DOUBLE, MPI_SUM, comm);
  return sum[0] / sum[1];
}

// One run of the prism with the plain or the recursive regularized model; its checks.
void runPrism(const io::ValidationOptions& options, bool recursive, std::vector<io::CheckResult>& out) {
  const std::string name = "high-re-stability";
  const char* cellsEnv = std::getenv("VELARIUM_HRS_CELLS");
  const int cellsPerD = cellsEnv ? std::atoi(cellsEnv) : 6;
  const FluidCase c = prismInWind(cellsPerD, recursive);
  const auto solver = makeFluidSolver(c, options.comm);
  const int flowThroughs = options.full ? 50 : 3;
  const long perFlowThrough = std::lround(c.cells[0] / 0.1);
  const double span = c.cells[1] * c.unitsInput.dx, q = 0.5 * kRho * kU * kU;
  const bool trace = std::getenv("VELARIUM_HRS_TRACE") != nullptr;
  int rank = 0;
  MPI_Comm_rank(options.comm, &rank);

  const double rho0 = meanDensity(*solver, options.comm);
  double maxSpeed = 0, maxMassChange = 0, cdSum = 0, cdWindow = 0;
  long cdSamples = 0, windowSamples = 0;
  bool finite = true;
  for (int ft = 0; ft < flowThroughs && finite; ++ft) {
    for (long s = 0; s < perFlowThrough; ++s) {
      solver->step();
      if (s % 50 == 49) {
        const double v = solver->maxLatticeSpeed();
        if (!std::isfinite(v)) { finite = false; break; }
        maxSpeed = std::max(maxSpeed, v);
      }
      if (ft >= 1 && s % 10 == 9) {
        const auto loads = solver->obstacleLoads();
        const double cd = loads.at(0).force[0] / (q * kD * span);
        cdSum += cd;
        cdWindow += cd;
        ++cdSamples;
        ++windowSamples;
      }
    }
    if (!finite) break;
    maxMassChange = std::max(maxMassChange, std::abs(meanDensity(*solver, options.comm) / rho0 - 1));
    if (trace && rank == 0) {
      std::printf("flow-through %d: max lattice speed %.4f, mass change %.2e, c_D this flow-through %.4f\n", ft + 1,
                  maxSpeed, maxMassChange, windowSamples ? cdWindow / windowSamples : 0.0);
      std::fflush(stdout);
    }
    cdWindow = 0;
    windowSamples = 0;
  }
  const double nan = std::numeric_limits<double>::quiet_NaN();
  const double cd = finite && cdSamples ? cdSum / cdSamples : nan;
  char tag[160];
  std::snprintf(tag, sizeof tag, "%s, square prism Re=%.2g, D=%d cells, %d flow-throughs: ",
                recursive ? "recursive regularized" : "regularized", kU * kD / kNu, cellsPerD, flowThroughs);
  out.push_back(boundCheck(name, std::string(tag) + "non-finite cells (0: none)", finite ? 0.0 : 1.0, 0.0));
  out.push_back(boundCheck(name, std::string(tag) + "largest lattice speed", finite ? maxSpeed : nan, 0.3));
  out.push_back(boundCheck(name, std::string(tag) + "largest relative mass change", finite ? maxMassChange : nan, 0.01));
  // The drag is checked in the long run only: over 2 flow-throughs of a
  // 6-cell body it sits 24 % low, at the edge of the band, where the round-off
  // of another machine could tip a chaotic wake across it.
  if (options.full)
    out.push_back(io::relativeCheck(name, std::string(tag) + "mean c_D vs c_f,0 = 2.1 (EN 1991-1-4 Fig. 7.23)", cd,
                                    2.1, 0.25));
  else if (int rank = 0; MPI_Comm_rank(options.comm, &rank) == MPI_SUCCESS && rank == 0)
    std::printf("%smean c_D %.4f (c_f,0 = 2.1; checked with --full)\n", tag, cd);
}

}  // namespace

// Both high-Re models a case can choose: the plain regularized one and the
// recursive one the shipped wind cases use.
std::vector<io::CheckResult> highReStability(const io::ValidationOptions& options) {
  std::vector<io::CheckResult> out;
  runPrism(options, false, out);
  runPrism(options, true, out);
  return out;
}

}  // namespace velarium::lbm::validation
