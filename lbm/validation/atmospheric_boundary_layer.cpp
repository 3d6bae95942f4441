// Empty-domain atmospheric boundary layer (issue 4): a logarithmic inlet
// profile u(z) = u_ref ln(z/z0)/ln(z_ref/z0) over rough ground (z0 = 0.3 m,
// EN 1991-1-4 terrain III, u_ref = 10 m/s at z_ref ~ 45 m) with the
// divergence-free synthetic turbulence, a 160 m deep domain six depths long,
// periodic sides, a slip top, a pressure outlet with a sponge; LES
// (recursive regularized collision + Smagorinsky) at the air's viscosity, so coarse
// that the first cell centre sits at 5 m (quick) and the log layer is not
// resolved: the case the wall function is for. Built from a FluidCase
// through makeFluidSolver, the path a case file takes.
//
// Run twice: ground with the log-law wall function, and with halfway
// bounce-back. Time- and span-averaged u(z) on a plane 3.5 cells behind the
// inlet and on one 4 cells in front of the sponge, over one flow-through
// after 1.5 of warm-up. Checks: with the wall function the mean velocity at
// z_ref changes by at most 5 % from inlet to outlet (the bound), the
// outlet profile's rms deviation from the log law over the lower half is
// smaller with the wall function than with bounce-back (ratio < 1), and
// the inflow turbulence (intensity 0.10/0.08/0.06, integral length
// 40/25/20 m) on the plane 3.5 cells in, over one period of the frozen box,
// about the local mean flow: sigma_i within 10 % (quick and --full), L_i
// within 20 % (--full, H = 32).
//
// Study knobs (environment, with VELARIUM_ABL_TRACE; see the README):
// VELARIUM_ABL_H (grid), VELARIUM_ABL_X0 (turbulence plane),
// VELARIUM_ABL_BULK_TAU (fluid.bulk_relaxation_time), VELARIUM_ABL_TI (a
// factor on the intensities), VELARIUM_ABL_UNIFORM (uniform inflow),
// VELARIUM_ABL_START (start at u_ref instead of rest), VELARIUM_ABL_NU (the
// viscosity, m^2/s), VELARIUM_ABL_WALL_DAMPING, VELARIUM_ABL_PLAIN (the plain
// regularized model instead of the recursive one).
#include "lbm/inflow/synthetic_turbulence.hpp"
#include "lbm/lattice.hpp"
#include "lbm/options/fluid_case.hpp"
#include "lbm/solver/case_fluid.hpp"
#include "lbm/solver/fluid_solver.hpp"
#include "lbm/validation/checks.hpp"
#include "lbm/validation/plane_statistics.hpp"
#include "lbm/validation/support.hpp"

#include <mpi.h>

#include <algorithm>
#include <array>
#include <cmath>
#include <cstdio>
#include <cstdlib>
#include <stdexcept>
#include <string>
#include <utility>
#include <vector>

namespace velarium::lbm::validation {

namespace {

// Integral length scales of the inflow turbulence (m), the same on every grid.
constexpr std::array<double, 3> kLengthScale{40, 25, 20};

struct Profiles {
  std::vector<double> inlet, outlet;  // m/s, mean u per cell layer
  // The synthetic turbulence 3.5 cells behind the inlet (VELARIUM_ABL_X0
  // picks another plane), over one period of its frozen box: sigma_i / u_ref
  // and the integral length scale (m) of each component, over rows 3 .. H-4
  // (the ground's and the top's first cells), about the local mean flow.
  std::array<double, 3> intensity{}, lengthScale{};
  long station = 3;  // cells behind the inlet of that plane
};

Profiles runBoundaryLayer(int H, bool wallFunction, double z0, double zRef, double uRef, MPI_Comm comm) {
  const int Lx = 6 * H, Ly = H, block = H % 16 == 0 ? 16 : 8;
  const double depth = 160, dx = depth / H;
  FluidCase c;
  c.collision.model = CollisionModel::Regularized;
  c.collision.les = true;
  // Recursive regularization: the plain regularized model at tau - 1/2 ~
  // 1e-7 grows a spanwise noise in this sheared layer (README);
  // VELARIUM_ABL_PLAIN=1 runs it for comparison.
  c.collision.recursive = std::getenv("VELARIUM_ABL_PLAIN") == nullptr;
  if (std::getenv("VELARIUM_ABL_BULK_TAU")) c.collision.bulkTau = std::atof(std::getenv("VELARIUM_ABL_BULK_TAU"));
  // A study, not a check: VELARIUM_ABL_WALL_DAMPING=1 runs both grounds with
  // the Mason-Thomson damped Smagorinsky length (les/wall_damping_law.hpp).
  if (std::getenv("VELARIUM_ABL_WALL_DAMPING")) c.lesWallDamping.law = LesWallDamping::Law::MasonThomson;
  c.blockSize = block;
  c.cells = {Lx, Ly, H};
  c.min = {0, 0, 0};
  c.max = {Lx * dx, Ly * dx, H * dx};
  c.unitsInput.dx = dx;
  c.unitsInput.viscosity = std::getenv("VELARIUM_ABL_NU") ? std::atof(std::getenv("VELARIUM_ABL_NU")) : 1.5e-5;
  c.unitsInput.density = 1.2;
  c.unitsInput.referenceVelocity = 2 * uRef;
  c.unitsInput.dt = 0.06 * dx / uRef;  // u_ref -> 0.06 lattice
  c.collision.tau = c.units().tau();
  FaceBoundary& in = c.faces[0];
  in.type = FaceType::Velocity;
  in.velocity = {uRef, 0, 0};
  in.profile = std::getenv("VELARIUM_ABL_UNIFORM") ? Profile::Uniform : Profile::Wind;
  in.wind.kind = WindProfileKind::Logarithmic;
  in.wind.roughnessLength = z0;
  in.wind.minimumHeight = 0;
  in.wind.referenceHeight = zRef;
  in.verticalAxis = 2;
  in.turbulence.intensity = {0.10, 0.08, 0.06};
  if (const char* factor = std::getenv("VELARIUM_ABL_TI"))
    for (auto& i : in.turbulence.intensity) i *= std::atof(factor);
  in.turbulence.lengthScale = kLengthScale;
  in.turbulence.seed = 3;
  FaceBoundary& out = c.faces[1];
  out.type = FaceType::Pressure;
  out.spongeThickness = (H / 2) * dx;
  c.faces[2].type = c.faces[3].type = FaceType::Periodic;
  c.faces[4].type = FaceType::Wall;
  c.faces[4].wallFunction = wallFunction;
  c.faces[4].wind.roughnessLength = z0;
  c.faces[5].type = FaceType::Slip;
  if (std::getenv("VELARIUM_ABL_START")) c.initialVelocity = {uRef, 0, 0};

  const auto solver = makeFluidSolver(c, comm);
  const double uLat = 0.06;
  const long flowThrough = std::lround(Lx / uLat);
  const long warmup = 3 * flowThrough / 2, every = 20;
  const long stations[2] = {std::getenv("VELARIUM_ABL_X0") ? std::atol(std::getenv("VELARIUM_ABL_X0")) : 3, Lx - H / 2 - 4};
  const int n = block;
  // The same box the inlet carries in (case_geometry.cpp), for its period.
  const SyntheticTurbulence box(in.turbulence, Ly, H, dx, uRef);
  const bool trace = std::getenv("VELARIUM_ABL_TRACE") != nullptr;
  // The inflow turbulence is measured (and checked) with the wall function.
  const bool study = wallFunction || trace;
  const auto* caseFluid = dynamic_cast<const CaseFluid<D3Q19, double>*>(solver.get());
  if (study && !caseFluid) throw std::logic_error("atmospheric-boundary-layer: expected a D3Q19 double fluid");
  const long period = study ? std::lround(box.boxLength() / uLat) : 0;
  PlaneStatistics turbulence(stations[0], Ly, H), imposed(stations[0], Ly, H);
  std::vector<double> sum(2 * H, 0.0);
  long samples = 0;
  for (long s = 0; s < warmup; ++s) solver->step();
  for (long s = 0; s < std::max(flowThrough, period); ++s) {
    solver->step();
    if (study && s < period && (warmup + s + 1) % 2 == 0) {  // after even steps, as turbulent-inflow
      turbulence.sample(caseFluid->lattice(), comm);
      // What the inlet imposes at this time, for comparison.
      const double t = double(warmup + s + 1) * *c.unitsInput.dt;
      std::vector<double> values(3 * std::size_t(Ly) * H);
      for (int k = 0; k < 3; ++k)
        for (int z = 0; z < H; ++z)
          for (int y = 0; y < Ly; ++y) values[imposed.index(k, z, y)] = box.fluctuation(k, y, z, t) / uRef * uLat;
      imposed.add(values);
    }
    if (s >= flowThrough || s % every != 0) continue;
    ++samples;
    const FieldSnapshot f = solver->fields();
    const std::size_t per = std::size_t(n) * n * n;
    for (std::size_t b = 0; b < f.origins.size(); ++b) {
      const long bx = std::lround(f.origins[b][0] / dx), bz = std::lround(f.origins[b][2] / dx);
      for (int k = 0; k < 2; ++k) {
        if (stations[k] < bx || stations[k] >= bx + n) continue;
        const long x = stations[k] - bx;
        for (int z = 0; z < n; ++z)
          for (int y = 0; y < n; ++y) sum[k * H + bz + z] += f.velocity[3 * (b * per + (std::size_t(z) * n + y) * n + x)];
      }
    }
  }
  MPI_Allreduce(MPI_IN_PLACE, sum.data(), int(sum.size()), MPI_DOUBLE, MPI_SUM, comm);
  Profiles p;
  for (int z = 0; z < H; ++z) {
    p.inlet.push_back(sum[z] / double(samples * Ly));
    p.outlet.push_back(sum[H + z] / double(samples * Ly));
  }
  p.station = stations[0];
  if (!study) return p;
  // The local mean flow of row z: the fluid's mean over the span and the
  // period, less the part of it the imposed turbulence carries itself (its
  // streamwise-constant modes that are also constant across the span, which
  // belong to L). Not the inflow's log profile: behind the inlet the flow
  // adjusts to the ground, and its mean upward w (about 0.01 u_ref over
  // the lower half) would count as turbulence, with an L of its own.
  auto localMean = [&](int k) {
    return [&, k](int z) { return turbulence.mean(k, z, z + 1) - imposed.mean(k, z, z + 1); };
  };
  // The inflow's mean (the log profile along x, nothing across), for the
  // study's comparison.
  auto inflowMean = [&](int k) {
    return [&, k](int z) { return k == 0 ? uLat * in.wind.factor((z + 0.5) * dx) : 0.0; };
  };
  for (int z = 0; z < H && trace; ++z) {
    std::printf("%s ground, row %2d: sigma/u_ref, L (m):", wallFunction ? "wall-function" : "bounce-back", z);
    for (int k = 0; k < 3; ++k) {
      const auto [sigma, fraction] = turbulence.sigmaAndLengthFraction(k, z, z + 1, localMean(k));
      std::printf("  %c %.4f %.2f", "uvw"[k], sigma / uLat, fraction * box.boxLength() * dx);
    }
    std::printf("   mean - inflow mean:");
    for (int k = 0; k < 3; ++k) std::printf(" %c %+.5f", "uvw"[k], (localMean(k)(z) - inflowMean(k)(z)) / uLat);
    std::printf("\n");
  }
  for (int k = 0; k < 3 && trace; ++k) {
    const auto [sigmaImposed, fractionImposed] = imposed.sigmaAndLengthFraction(k, 3, H - 3, [](int) { return 0.0; });
    const auto [sigmaInflow, fractionInflow] = turbulence.sigmaAndLengthFraction(k, 3, H - 3, inflowMean(k));
    std::printf("%c: imposed sigma/u_ref %.4f, L %.2f m; fluid about the inflow's mean %.4f, L %.2f m\n", "uvw"[k],
                sigmaImposed / uLat, fractionImposed * box.boxLength() * dx, sigmaInflow / uLat,
                fractionInflow * box.boxLength() * dx);
  }
  for (int k = 0; k < 3; ++k) {
    const auto [sigma, fraction] = turbulence.sigmaAndLengthFraction(k, 3, H - 3, localMean(k));
    p.intensity[k] = sigma / uLat;  // lattice velocities: u_ref is uLat
    p.lengthScale[k] = fraction * box.boxLength() * dx;
  }
  return p;
}

}  // namespace

std::vector<io::CheckResult> atmosphericBoundaryLayer(const io::ValidationOptions& options) {
  const std::string name = "atmospheric-boundary-layer";
  // --full: H = 32, where the integral lengths span 4-8 cells (at H = 16
  // only 2-4, too few to carry them).
  const int H = std::getenv("VELARIUM_ABL_H") ? std::atoi(std::getenv("VELARIUM_ABL_H")) : options.full ? 32 : 16;
  const double dx = 160.0 / H, z0 = 0.3, uRef = 10;
  const int kRef = int(std::lround(45 / dx - 0.5));
  const double zRef = (kRef + 0.5) * dx;
  const Profiles wall = runBoundaryLayer(H, true, z0, zRef, uRef, options.comm);
  const Profiles bounce = runBoundaryLayer(H, false, z0, zRef, uRef, options.comm);
  // rms of (u - u_log)/u_ref over the lower half of the depth.
  auto deviation = [&](const std::vector<double>& u) {
    double s = 0;
    for (int z = 0; z < H / 2; ++z) {
      const double log = uRef * std::log((z + 0.5) * dx / z0) / std::log(zRef / z0);
      s += std::pow((u[z] - log) / uRef, 2);
    }
    return std::sqrt(s / (H / 2));
  };
  const double dWall = deviation(wall.outlet), dBounce = deviation(bounce.outlet);
  const bool trace = std::getenv("VELARIUM_ABL_TRACE") != nullptr;
  if (trace) {
    std::printf("z (m)   log    wf in  wf out  bb in  bb out\n");
    for (int z = 0; z < H; ++z)
      std::printf("%6.1f %6.3f %6.3f %6.3f %6.3f %6.3f\n", (z + 0.5) * dx,
                  uRef * std::log((z + 0.5) * dx / z0) / std::log(zRef / z0), wall.inlet[z], wall.outlet[z],
                  bounce.inlet[z], bounce.outlet[z]);
    std::printf("rms deviation from the log law, lower half, outlet: wall function %.4f, bounce-back %.4f\n", dWall,
                dBounce);
  }
  const std::string tag = "H=" + std::to_string(H) + " cells, z_ref=" + std::to_string(int(std::lround(zRef))) + " m: ";
  std::vector<io::CheckResult> out;
  out.push_back(io::relativeCheck(name, tag + "wall function: mean u(z_ref) at the outlet vs at the inlet",
                                  wall.outlet[kRef], wall.inlet[kRef], 0.05));
  out.push_back(boundCheck(name,
                           tag + "rms deviation from the log law (outlet, lower half), wall function / bounce-back",
                           dBounce > 0 ? dWall / dBounce : 1.0, 0.999));
  // The synthetic turbulence near the inlet (issue 4: intensity within 10 %
  // and integral length within 20 % of the targets), over rows 3 .. H-4 of
  // the plane 3.5 cells in, one period of the frozen box, about the local
  // mean flow. The lengths are checked from H = 32 on (--full), where they
  // span 4-8 cells; at H = 16 (2-4 cells) the grid does not carry them.
  const std::string at = tag + "turbulence " + std::to_string(wall.station) + ".5 cells in: ";
  for (int k = 0; k < 3; ++k)
    out.push_back(io::relativeCheck(name, at + "sigma_" + std::string(1, "uvw"[k]) + "/u_ref", wall.intensity[k],
                                    std::array{0.10, 0.08, 0.06}[k], 0.10));
  for (int k = 0; k < 3 && H >= 32; ++k)
    out.push_back(io::relativeCheck(name, at + "integral length L_" + std::string(1, "uvw"[k]) + " (m)",
                                    wall.lengthScale[k], kLengthScale[k], 0.20));
  if (trace)
    for (int k = 0; k < 3; ++k)
      std::printf("wall function, %c at x = %ld.5 cells: sigma/u_ref %.4f (target %.2f), L %.2f m (target %.1f)\n",
                  "uvw"[k], wall.station, wall.intensity[k], std::array{0.10, 0.08, 0.06}[k], wall.lengthScale[k],
                  kLengthScale[k]);
  return out;
}

}  // namespace velarium::lbm::validation
