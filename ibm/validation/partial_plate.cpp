#include "ibm/validation/partial_plate.hpp"

#include "ibm/forcing.hpp"
#include "ibm/validation/plate.hpp"
#include "lbm/lattice.hpp"

#include <cmath>

namespace velarium::ibm {

// Channel periodic in x and z, halfway walls at y = 0 and y = H, driven by a
// body force g (unobstructed flux Q0 = g H^3 D / (12 nu)). The plate stands
// on the lower wall up to H/2. Fluxes are averaged over the last steps.
std::vector<io::CheckResult> partialPlate(const io::ValidationOptions& options) {
  using L = lbm::D3Q19;
  const int blocks = options.full ? 8 : 4;
  const int n = 8;
  const lbm::DomainSpec spec{{blocks, blocks, 1}, n, {true, false, true}};
  lbm::Domain domain(spec, options.comm);
  lbm::CollisionParams collision{};
  collision.tau = 1.0;
  lbm::Fluid<L, double> fluid(domain, collision, {[](const std::array<long, 3>&) { return lbm::CellType::Fluid; }, {}, false, {}});
  fluid.initialize([](const std::array<long, 3>&, double& rho, std::array<double, 3>& u) {
    rho = 1;
    u = {0, 0, 0};
  });
  const double H = double(blocks) * n, Lx = H, D = n;
  const double nu = (collision.tau - 0.5) / 3;
  const double g = 12 * nu * 0.05 / (H * H);  // unobstructed mean velocity 0.05
  const double q0 = g * H * H * H * D / (12 * nu);

  const double x0 = Lx / 2 + 0.3;
  Markers markers(plateX(x0, 0, H / 2, 0, D), 1.0);
  Forcing<L, double> forcing(domain, {KernelType::Peskin4, 5});
  const int steps = options.full ? 24000 : 6000, window = 500;
  const long plane = long(std::floor(x0));
  // "Through the plate": below the plate's rim minus the kernel half-width
  // and one cell, where the flow turns around the edge.
  const long rim = long(H / 2) - 3;
  double qPlate = 0, qSection = 0, qFar = 0;
  for (int t = 0; t < steps; ++t) {
    fluid.clearForces();
    addBodyForce(fluid, {g, 0, 0});
    forcing.apply(fluid, markers);
    fluid.step();
    if (t >= steps - window) {
      qPlate += fluxX(fluid, plane, 0, rim) / window;
      qSection += fluxX(fluid, plane) / window;
      qFar += fluxX(fluid, 0) / window;
    }
  }
  const double leak = std::abs(qPlate) / qSection;
  const double passes = qSection / q0;
  return {
      {"ibm_partial_plate", "flux through the plate area / flux through the section", leak, 0, leak, 0.01,
       leak <= 0.01},
      io::relativeCheck("ibm_partial_plate", "flux through the plate's section / flux far from it", qSection, qFar,
                        0.005),
      {"ibm_partial_plate", "flux around the plate / unobstructed flux (> 0.05: the flow passes)", passes, 0.05,
       passes, 0.05, passes > 0.05},
  };
}

}  // namespace velarium::ibm
