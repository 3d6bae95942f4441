// Free-slip (specular reflection) faces on force-driven channel flow:
//  (a) a half channel: halfway wall at y = -1/2, slip at y = H - 1/2, periodic
//      x and z. Its solution is the lower half of the channel of height 2H,
//      u(s) = F/(2 nu) s (2H - s), s = y + 1/2; with TRT at Lambda = 3/16 the
//      wall is exact and the mirror is exact for flow parallel to the face,
//      so the error is the steady-state tolerance (D3Q19 and D3Q27).
//  (b) a full channel (walls at both y faces) whose z faces are slip instead
//      of periodic: the flow must stay independent of z; compared with the
//      periodic-z solution (differences only from the wall/slip edges).
//  (c) uniform flow between two velocity faces (inlet and outlet at U),
//      slip faces below and above, periodic across: u = U is exact, so it
//      must stay, to round-off, also in the cells at the inlet/slip edges
//      (where a plain bounce-back of the unpaired mirror link took 1/6 of U
//      per step from the edge cell before: 15 % of U after 200 steps; D3Q19
//      TRT and D3Q27 regularized + Smagorinsky).
#include "lbm/lattice.hpp"
#include "lbm/validation/checks.hpp"
#include "lbm/validation/support.hpp"

#include <algorithm>
#include <cmath>
#include <string>

namespace velarium::lbm::validation {

namespace {

constexpr int kBlock = 8;

template <class L>
GlobalField steadyChannel(int H, int depth, bool slipTop, bool slipSides, double F, MPI_Comm comm) {
  const DomainSpec spec{{1, H / kBlock, depth / kBlock}, kBlock, {true, false, !slipSides}};
  const Domain domain(spec, comm);
  Geometry geometry;
  geometry.cellType = [=](const std::array<long, 3>& c) {
    const bool belowY = c[1] < 0, aboveY = c[1] >= H;
    const bool outZ = slipSides && (c[2] < 0 || c[2] >= depth);
    if (belowY || (aboveY && !slipTop)) return CellType::Wall;
    int mask = 0;
    if (aboveY) mask |= 2;
    if (outZ) mask |= 4;
    return mask ? CellType(slipType(mask)) : CellType::Fluid;
  };
  CollisionParams cp;
  cp.model = CollisionModel::TRT;
  cp.tau = 0.8;
  Fluid<L, double> fluid(domain, cp, geometry);
  setUniformForce(fluid, {F, 0, 0});
  fluid.initialize([](const std::array<long, 3>&, double& rho, std::array<double, 3>& u) {
    rho = 1;
    u = {0, 0, 0};
  });
  const double nu = (cp.tau - 0.5) / 3;
  const double height = slipTop ? 2.0 * H : double(H);
  const long steps = long(25.0 * height * height / (M_PI * M_PI * nu)) / 2 * 2;
  for (long s = 0; s < steps; ++s) fluid.step();
  return gather(fluid);
}

// Largest |u - (U, 0, 0)| / U after `steps` steps of case (c).
template <class L>
double uniformBetweenVelocityFaces(const CollisionParams& cp, long steps, MPI_Comm comm) {
  constexpr int Lx = 32, Ly = 8, Lz = 16;
  constexpr double U = 0.05;
  const DomainSpec spec{{Lx / kBlock, Ly / kBlock, Lz / kBlock}, kBlock, {false, true, false}};
  const Domain domain(spec, comm);
  Geometry geometry;
  geometry.cellType = [](const std::array<long, 3>& c) {
    if (c[0] < 0 || c[0] >= Lx) return CellType::Velocity;  // also the edge and corner cells
    if (c[2] < 0 || c[2] >= Lz) return CellType(slipType(4));
    return CellType::Fluid;
  };
  geometry.boundaryValue = [](const std::array<long, 3>&, long, std::array<double, 3>& u, double& rho) {
    u = {U, 0, 0};
    rho = 1;
  };
  Fluid<L, double> fluid(domain, cp, geometry);
  fluid.initialize([](const std::array<long, 3>&, double& rho, std::array<double, 3>& u) {
    rho = 1;
    u = {U, 0, 0};
  });
  for (long s = 0; s < steps; ++s) fluid.step();
  const GlobalField g = gather(fluid);
  double worst = 0;
  for (std::size_t i = 0; i < g.ux.size(); ++i)
    worst = std::max({worst, std::abs(g.ux[i] - U) / U, std::abs(g.uy[i]) / U, std::abs(g.uz[i]) / U});
  return worst;
}

}  // namespace

std::vector<io::CheckResult> freeSlip(const io::ValidationOptions& options) {
  const std::string name = "free-slip";
  std::vector<io::CheckResult> out;
  const int H = options.full ? 32 : 16;
  const double uMax = 0.05, nu = 0.1;
  // (a) half channel: u(s) = F/(2 nu) s (2H - s), maximum F H^2/(2 nu) at the slip face.
  const double F = 2 * nu * uMax / (double(H) * H);
  auto halfChannel = [&](const GlobalField& g) {
    double err = 0, ref = 0;
    for (long z = 0; z < g.cells[2]; ++z)
      for (long y = 0; y < H; ++y)
        for (long x = 0; x < g.cells[0]; ++x) {
          const double s = double(y) + 0.5, exact = F / (2 * nu) * s * (2 * H - s);
          err += std::pow(g.ux[g.index(x, y, z)] - exact, 2);
          ref += exact * exact;
        }
    return std::sqrt(err / ref);
  };
  out.push_back(boundCheck(name, "D3Q19 H=" + std::to_string(H) + " wall + slip: rel. L2 vs half of the 2H parabola",
                           halfChannel(steadyChannel<D3Q19>(H, 8, true, false, F, options.comm)), 1e-6));
  out.push_back(boundCheck(name, "D3Q27 H=" + std::to_string(H) + " wall + slip: rel. L2 vs half of the 2H parabola",
                           halfChannel(steadyChannel<D3Q27>(H, 8, true, false, F, options.comm)), 1e-6));
  // (b) slip sides in z against the periodic-z channel.
  const double F2 = 8 * nu * uMax / (double(H) * H);
  const GlobalField periodic = steadyChannel<D3Q19>(H, 16, false, false, F2, options.comm);
  const GlobalField sides = steadyChannel<D3Q19>(H, 16, false, true, F2, options.comm);
  out.push_back(boundCheck(name, "D3Q19 slip z faces: max |u - u(periodic z)| / u_max",
                           maxRelativeDifference(sides.ux, periodic.ux), 1e-3));
  // (c) uniform flow between velocity faces under and over slip faces.
  CollisionParams trt;
  trt.model = CollisionModel::TRT;
  trt.tau = 0.8;
  CollisionParams regularized;
  regularized.model = CollisionModel::Regularized;
  regularized.les = true;
  regularized.tau = 0.8;
  out.push_back(boundCheck(name, "D3Q19 TRT uniform flow between velocity faces, slip below and above: max |u - U| / U",
                           uniformBetweenVelocityFaces<D3Q19>(trt, 200, options.comm), 1e-12));
  out.push_back(boundCheck(name,
                           "D3Q27 regularized + LES uniform flow between velocity faces, slip below and above: max "
                           "|u - U| / U",
                           uniformBetweenVelocityFaces<D3Q27>(regularized, 200, options.comm), 1e-12));
  return out;
}

}  // namespace velarium::lbm::validation
