// Synthetic inflow turbulence carried into the fluid: a uniform stream U
// through a velocity inlet with the divergence-free spectral von Karman
// field (case keys domain.x_min.turbulence; synthetic_turbulence.hpp),
// imposed on the first fluid layer (inflow/inlet_layer.hpp), periodic
// sides, a pressure outlet with a sponge.
// On the plane 3.5 cells behind the inlet, over one period of the frozen box
// (box length / U), the turbulence intensity sigma_i/U of each component is
// compared with its target (10 %) and the integral length scale with its
// target (20 %). L is the integral of the correlation function over the
// box period (Taylor's hypothesis: r = U tau) with the ensemble mean, which
// for a time-periodic signal is L = (1/2) Lbox sum_p mean_t(u')^2 / sum_p mean_t(u'^2).
#include "lbm/inflow/inlet_layer.hpp"
#include "lbm/lattice.hpp"
#include "lbm/options/fluid_case.hpp"
#include "lbm/outflow/sponge_layer.hpp"
#include "lbm/solver/case_geometry.hpp"
#include "lbm/validation/checks.hpp"
#include "lbm/validation/plane_statistics.hpp"
#include "lbm/validation/support.hpp"

#include <cmath>
#include <cstdio>
#include <cstdlib>
#include <string>

namespace velarium::lbm::validation {

std::vector<io::CheckResult> turbulentInflow(const io::ValidationOptions& options) {
  const std::string name = "turbulent-inflow";
  constexpr int kBlock = 8;
  const int N = options.full ? 48 : 32, Lx = 2 * N;
  FluidCase c;
  c.blockSize = kBlock;
  c.cells = {Lx, N, N};
  c.unitsInput.dx = 0.1;
  c.unitsInput.referenceVelocity = 10;
  c.unitsInput.viscosity = 0.005;  // tau = 0.5015: the decay over 3.5 cells stays small
  c.unitsInput.density = 1.2;
  c.unitsInput.dt = 1e-3;  // U = 5 m/s -> 0.05 lattice
  c.min = {0, 0, 0};
  c.max = {Lx * 0.1, N * 0.1, N * 0.1};
  const double U = 5;
  FaceBoundary& in = c.faces[0];
  in.type = FaceType::Velocity;
  in.velocity = {U, 0, 0};
  in.turbulence.intensity = {0.10, 0.08, 0.06};
  in.turbulence.lengthScale = {0.8, 0.5, 0.4};  // 8, 5, 4 cells
  in.turbulence.seed = 7;
  c.faces[1].type = FaceType::Pressure;
  for (int f = 2; f < 6; ++f) c.faces[f].type = FaceType::Periodic;
  const Units units = c.units();

  const DomainSpec spec{{Lx / kBlock, N / kBlock, N / kBlock}, kBlock, {false, true, true}};
  const Domain domain(spec, options.comm);
  CollisionParams cp;
  cp.model = CollisionModel::Regularized;  // the high-Re model the wind tunnel runs with (TRT diverges here)
  cp.tau = units.tau();
  const Geometry geometry = caseGeometry(c);
  Fluid<D3Q19, double> fluid(domain, cp, geometry);
  const double uLat = units.velocityToLattice(U);
  fluid.initialize([&](const std::array<long, 3>&, double& rho, std::array<double, 3>& u) {
    rho = 1;
    u = {uLat, 0, 0};
  });
  SpongeLayer<D3Q19, double> sponge(fluid, {SpongeFace{1, N / 2, 0.05}}, 1.0,
                                    [&](const std::array<long, 3>&, long, std::array<double, 3>& u) {
                                      u = {uLat, 0, 0};
                                      return true;
                                    },
                                    false);

  // One box period in steps, sampled every second step, on planes x = 0
  // (first fluid cell), 3 (3.5 cells in: checked) and 8 (one streamwise
  // length scale L_u in: printed with VELARIUM_TI_TRACE, see lbm/README.md).
  const SyntheticTurbulence box(in.turbulence, N, N, c.unitsInput.dx, U);
  const long period = std::lround(box.boxLength() / uLat);
  const long warmup = 2 * Lx;
  const std::vector<int> planes{0, 3, 8};
  const long samples = period / 2;
  std::vector<PlaneStatistics> stats;
  for (int plane : planes) stats.emplace_back(plane, N, N);
  // The fluctuation is imposed on the first fluid layer (InletLayer), as the case solver does.
  const InletLayer<D3Q19, double> inlet(fluid, {0});
  auto stepBoth = [&] {
    sponge.prepare(fluid);
    fluid.step([&](int lb, std::size_t chunk, double* f, int) {
      inlet.applyChunk(fluid, lb, chunk, f);
      sponge.applyChunk(fluid, lb, chunk, f);
    });
  };
  for (long s = 0; s < warmup; ++s) stepBoth();
  for (long k = 0; k < samples; ++k) {
    stepBoth();
    stepBoth();
    for (auto& st : stats) st.sample(fluid, options.comm);
  }
  if (std::getenv("VELARIUM_TI_TRACE")) {
    for (int cpt = 0; cpt < 3; ++cpt) {
      double s2 = 0;
      for (long k = 0; k < samples; ++k)
        for (int j = 0; j < N; ++j)
          for (int q = 0; q < N; ++q) {
            const double v = box.fluctuation(cpt, j, q, double(warmup + 2 * k + 2) * units.dt());
            s2 += v * v;
          }
      std::printf("imposed %c: sigma/U %.4f\n", "uvw"[cpt], std::sqrt(s2 / double(samples * N * N)) / U);
    }
  }
  std::vector<io::CheckResult> out;
  const char* comp = "uvw";
  for (std::size_t ip = 0; ip < planes.size(); ++ip) {
    for (int cpt = 0; cpt < 3; ++cpt) {
      // About the plane's mean (the inflow is uniform), and the time means' share of it.
      const double mean = stats[ip].mean(cpt, 0, N);
      const auto [sigma, fraction] = stats[ip].sigmaAndLengthFraction(cpt, 0, N, [mean](int) { return mean; });
      const double lengthCells = fraction * box.boxLength();
      const std::string at = std::to_string(planes[ip]) + ".5 cells behind the inlet";
      const std::string tag = std::string(1, comp[cpt]) + ", N=" + std::to_string(N) + ": ";
      if (planes[ip] != 3) {
        if (std::getenv("VELARIUM_TI_TRACE"))
          std::printf("%s %c: sigma/U %.4f L %.3f m\n", at.c_str(), comp[cpt], sigma / uLat, lengthCells * c.unitsInput.dx);
        continue;
      }
      out.push_back(io::relativeCheck(name, tag + "intensity sigma/U " + at + " vs target", sigma / uLat,
                                      in.turbulence.intensity[cpt], 0.10));
      out.push_back(io::relativeCheck(name, tag + "integral length scale (m) " + at + " vs target",
                                      lengthCells * c.unitsInput.dx, in.turbulence.lengthScale[cpt], 0.20));
    }
  }
  return out;
}

}  // namespace velarium::lbm::validation
