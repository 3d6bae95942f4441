#include "ibm/validation/plate_leakage.hpp"

#include "ibm/forcing.hpp"
#include "ibm/pressure.hpp"
#include "ibm/validation/plate.hpp"
#include "lbm/lattice.hpp"

#include <cmath>

namespace velarium::ibm {

// Channel: periodic in x (flow) and z, halfway walls at y = 0 and y = H. The
// body force g gives the unobstructed flux Q0 = g H^3 D / (12 nu) (exact for
// TRT with Lambda = 3/16). With the plate the flow stops; the momentum g
// puts in every step is taken out by the plate, and what still leaks is the
// slip the forcing leaves at its markers.
std::vector<io::CheckResult> plateLeakage(const io::ValidationOptions& options) {
  using L = lbm::D3Q19;
  const int blocksY = options.full ? 8 : 4;
  const int n = 8;
  const lbm::DomainSpec spec{{blocksY, blocksY, 1}, n, {true, false, true}};
  lbm::Domain domain(spec, options.comm);
  const lbm::CollisionParams collision{};  // TRT, tau 0.8
  lbm::Fluid<L, double> fluid(domain, collision, {[](const std::array<long, 3>&) { return lbm::CellType::Fluid; }, {}, false, {}});
  fluid.initialize([](const std::array<long, 3>&, double& rho, std::array<double, 3>& u) {
    rho = 1;
    u = {0, 0, 0};
  });
  const double H = double(blocksY) * n, Lx = H, D = n;
  const double nu = (collision.tau - 0.5) / 3;
  const double uMean = 0.05;  // of the unobstructed flow
  const double g = 12 * nu * uMean / (H * H);
  const double q0 = g * H * H * H * D / (12 * nu);

  const Surface plate = plateX(Lx / 2 + 0.3, 0, H, 0, D);
  Markers markers(plate, 1.0);
  Forcing<L, double> forcing(domain, {KernelType::Peskin4, options.full ? 8 : 5});
  const int steps = options.full ? 8000 : 3000, window = 200;
  double q = 0, slip = 0;
  for (int t = 0; t < steps; ++t) {
    fluid.clearForces();
    addBodyForce(fluid, {g, 0, 0});
    const auto rep = forcing.apply(fluid, markers);
    fluid.step();
    if (t >= steps - window) {
      q += fluxX(fluid, 0) / window;
      slip = std::max(slip, rep.slipMax);
    }
  }
  const double leak = std::abs(q) / q0;
  io::CheckResult r{"ibm_plate_leakage", "flux through spanning plate / unobstructed flux", leak, 0, leak, 0.005,
                    leak <= 0.005};
  // The plate carries the whole driving force g * volume in steady state.
  const double drive = g * Lx * H * D;
  double fx = 0;
  for (int m = 0; m < markers.size(); ++m) fx -= markers.force[m][0] * markers.area[m];
  // Two-sided pressure: away from the plate the fluid is at rest, so the
  // pressure climbs with the body force, dp/dx = g, and drops across the
  // plate by g Lx; probes at +-d therefore read dp = -g (Lx - 2 d).
  const double d = 3;
  PressureProbe<L, double> probe(domain, KernelType::Peskin4, {d, 0.5 * uMean * uMean, 0});
  const auto p = probe.measure(fluid, markers);
  double dp = 0, area = 0;
  for (int m = 0; m < markers.size(); ++m) {
    dp += p.jump[m] * markers.area[m];
    area += markers.area[m];
  }
  dp /= area;
  return {r, io::relativeCheck("ibm_plate_leakage", "load on plate / body force on the fluid", fx, drive, 0.01),
          io::relativeCheck("ibm_plate_leakage", "mean p+ - p- at d = 3 / -g (Lx - 2d)", dp, -g * (Lx - 2 * d), 0.02)};
}

}  // namespace velarium::ibm
