// Pressure-driven channel through the open boundaries: a parabolic Velocity
// inlet one cell before x = 0, a Pressure outlet (rho = 1) one cell after
// x = L - 1, halfway bounce-back walls at y = -1/2 and y = H - 1/2, periodic
// in z. At steady state the mass flux sum(rho u_x) of every section equals
// the flux the inlet injects, the momentum profile is a parabola, and
// the pressure falls linearly with dp/dx = -8 nu j_max / H^2 (j = rho u; the
// lattice's dynamic viscosity is rho nu, so j is what stays parabolic).
#include "lbm/lattice.hpp"
#include "lbm/validation/checks.hpp"
#include "lbm/validation/support.hpp"

#include <cmath>
#include <string>

namespace velarium::lbm::validation {

std::vector<io::CheckResult> channelInletOutlet(const io::ValidationOptions& options) {
  const std::string name = "channel-inlet-outlet";
  constexpr int kBlock = 8;
  const int H = options.full ? 32 : 16, L = 4 * H;
  const double uMax = 0.02;
  const DomainSpec spec{{L / kBlock, H / kBlock, 1}, kBlock, {false, false, true}};
  const Domain domain(spec, options.comm);
  auto inlet = [&](long y) {
    const double s = double(y) + 0.5;
    return 4 * uMax * s * (H - s) / (double(H) * H);
  };
  Geometry geometry;
  geometry.cellType = [&](const std::array<long, 3>& c) {
    const bool channel = c[1] >= 0 && c[1] < H;
    if (!channel) return CellType::Wall;
    if (c[0] < 0) return CellType::Velocity;
    if (c[0] >= L) return CellType::Pressure;
    return CellType::Fluid;
  };
  geometry.boundaryValue = [&](const std::array<long, 3>& c, long, std::array<double, 3>& u, double& rho) {
    u = {c[0] < 0 ? inlet(c[1]) : 0.0, 0, 0};
    rho = 1;
  };
  CollisionParams cp;
  cp.model = CollisionModel::TRT;
  cp.tau = 0.8;
  const double nu = (cp.tau - 0.5) / 3;
  Fluid<D3Q19, double> fluid(domain, cp, geometry);
  fluid.initialize([](const std::array<long, 3>&, double& rho, std::array<double, 3>& u) {
    rho = 1;
    u = {0, 0, 0};
  });

  // Steady when rho and u change by less than 1e-10 (max, relative to uMax)
  // over an interval.
  const long interval = 500;
  const long maxSteps = 400L * L;
  long steps = 0;
  GlobalField g = gather(fluid), previous = g;
  bool steady = false;
  while (steps < maxSteps && !steady) {
    for (long s = 0; s < interval; ++s) fluid.step();
    steps += interval;
    g = gather(fluid);
    double change = 0;
    for (std::size_t i = 0; i < g.ux.size(); ++i)
      change = std::max({change, std::abs(g.ux[i] - previous.ux[i]), std::abs(g.rho[i] - previous.rho[i])});
    steady = change < 1e-10 * uMax;
    previous = g;
  }

  auto sectionFlux = [&](long x) {
    double q = 0;
    for (long z = 0; z < g.cells[2]; ++z)
      for (long y = 0; y < H; ++y) q += g.rho[g.index(x, y, z)] * g.ux[g.index(x, y, z)];
    return q / double(g.cells[2]);
  };
  auto meanRho = [&](long x) {
    double r = 0;
    for (long z = 0; z < g.cells[2]; ++z)
      for (long y = 0; y < H; ++y) r += g.rho[g.index(x, y, z)];
    return r / double(g.cells[2] * H);
  };
  // What the link-wise inlet injects: cell y receives 6 sum_i w_i c_ix c_i.u_b
  // over its links, and the diagonal links reach the inlet cells at y -+ 1,
  // so the flux is u(y) + (u(y-1) - 2u(y) + u(y+1))/6 with u = 0 in the
  // corner walls: sum(u) - (u(0) + u(H-1))/6, an O(1/H^2) deficit.
  double inletFlux = 0, parabolaFlux = 0;
  for (long y = 0; y < H; ++y) {
    const double below = y > 0 ? inlet(y - 1) : 0.0, above = y < H - 1 ? inlet(y + 1) : 0.0;
    inletFlux += inlet(y) + (below - 2 * inlet(y) + above) / 6;
    parabolaFlux += inlet(y);
  }

  std::vector<io::CheckResult> out;
  const std::string tag = "H=" + std::to_string(H) + " ";
  out.push_back(boundCheck(name, "steady state reached (steps " + std::to_string(steps) + "; 0 = yes)",
                           steady ? 0.0 : 1.0, 0.0));
  double worstFlux = 0;
  for (long x = 0; x < L; ++x) worstFlux = std::max(worstFlux, std::abs(sectionFlux(x) - inletFlux) / inletFlux);
  out.push_back(boundCheck(name, tag + "max over sections |flux - injected inlet flux|/flux", worstFlux, 1e-6));
  out.push_back(boundCheck(name, tag + "injected flux deficit vs sum of u_b (link-wise inlet, O(1/H^2))",
                           (parabolaFlux - inletFlux) / parabolaFlux, 8.0 / (double(H) * H)));

  // Momentum profile in the middle against the parabola of the same flux.
  const double scale = inletFlux / parabolaFlux;
  double err = 0, ref = 0;
  for (long y = 0; y < H; ++y) {
    double j = 0;
    for (long z = 0; z < g.cells[2]; ++z) j += g.rho[g.index(L / 2, y, z)] * g.ux[g.index(L / 2, y, z)];
    j /= double(g.cells[2]);
    err += std::pow(j - scale * inlet(y), 2);
    ref += std::pow(scale * inlet(y), 2);
  }
  out.push_back(boundCheck(name, tag + "rho*u_x profile at x=L/2 vs parabola of that flux (rel. L2)",
                           std::sqrt(err / ref), 1e-3));

  // Pressure gradient over the middle half (p = rho/3).
  const long x1 = L / 4, x2 = 3 * L / 4;
  const double gradient = (meanRho(x1) - meanRho(x2)) / 3.0 / double(x2 - x1);
  out.push_back(io::relativeCheck(name, tag + "-dp/dx vs 8 nu j_max/H^2", gradient,
                                  8 * nu * scale * uMax / (double(H) * H), 0.01));
  return out;
}

}  // namespace velarium::lbm::validation
