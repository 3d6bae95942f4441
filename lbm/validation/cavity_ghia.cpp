// Lid-driven cavity at Re = U N / nu = 100, quasi-2D: N x N cells between
// halfway bounce-back walls (x = -1/2, x = N - 1/2, y = -1/2), the lid a row
// of Velocity cells above y = N - 1 moving at U in x, periodic in z over one
// block of 8 cells. Run to a steady state, then u(y)/U on the vertical
// centreline x = 1/2 (mean of the two centre columns, quadratic in y) is
// compared with the multigrid solution of
//   U. Ghia, K. N. Ghia, C. T. Shin, "High-Re solutions for incompressible flow
//   using the Navier-Stokes equations and a multigrid method",
//   J. Comput. Phys. 48 (1982) 387-411, Table I, column Re = 100 (129^2 grid).
#include "lbm/lattice.hpp"
#include "lbm/validation/checks.hpp"
#include "lbm/validation/support.hpp"

#include <algorithm>
#include <cmath>
#include <cstdio>
#include <string>

namespace velarium::lbm::validation {

namespace {

struct GhiaPoint {
  double y, u;
};
// Table I, Re = 100, without the two wall points (y = 0: u = 0, y = 1: u = 1).
constexpr GhiaPoint kGhiaRe100[] = {
    {0.9766, 0.84123},  {0.9688, 0.78871},  {0.9609, 0.73722},  {0.9531, 0.68717},  {0.8516, 0.23151},
    {0.7344, 0.00332},  {0.6172, -0.13641}, {0.5000, -0.20581}, {0.4531, -0.21090}, {0.2813, -0.15662},
    {0.1719, -0.10150}, {0.1016, -0.06434}, {0.0703, -0.04775}, {0.0625, -0.04192}, {0.0547, -0.03717},
};

struct CavityResult {
  double maxDeviation = 0;  // max |u/U - Ghia|
  double worstY = 0;
  long steps = 0;
  bool steady = false;
};

template <class L, class Real>
CavityResult cavity(int N, double U, MPI_Comm comm) {
  constexpr int kBlock = 8;
  const DomainSpec spec{{N / kBlock, N / kBlock, 1}, kBlock, {false, false, true}};
  const Domain domain(spec, comm);
  Geometry geometry;
  geometry.cellType = [N](const std::array<long, 3>& c) {
    if (c[1] >= N) return c[0] >= 0 && c[0] < N ? CellType::Velocity : CellType::Wall;
    if (c[0] < 0 || c[0] >= N || c[1] < 0) return CellType::Wall;
    return CellType::Fluid;
  };
  geometry.boundaryValue = [U](const std::array<long, 3>&, long, std::array<double, 3>& u, double& rho) {
    u = {U, 0, 0};
    rho = 1;
  };
  CollisionParams cp;
  cp.model = CollisionModel::TRT;
  const double nu = U * N / 100.0;
  cp.tau = 3 * nu + 0.5;
  Fluid<L, Real> fluid(domain, cp, geometry);
  fluid.initialize([](const std::array<long, 3>&, double& rho, std::array<double, 3>& u) {
    rho = 1;
    u = {0, 0, 0};
  });

  // u(y) on the centreline, averaged over z.
  auto centreline = [&] {
    const auto g = gather(fluid);
    std::vector<double> u(std::size_t(N), 0.0);
    for (long z = 0; z < g.cells[2]; ++z)
      for (long y = 0; y < N; ++y)
        u[std::size_t(y)] += 0.5 * (g.ux[g.index(N / 2 - 1, y, z)] + g.ux[g.index(N / 2, y, z)]);
    for (auto& v : u) v /= double(g.cells[2]) * U;
    return u;
  };

  // Steady when the centreline moves by less than 1e-5 U per interval; the
  // flow settles in a few tens of lid passages N/U.
  CavityResult r;
  const long interval = 1000;
  const long maxSteps = long(200.0 * N / U);
  std::vector<double> previous(std::size_t(N), 0.0), u;
  while (r.steps < maxSteps) {
    for (long s = 0; s < interval; ++s) fluid.step();
    r.steps += interval;
    u = centreline();
    double change = 0;
    for (int y = 0; y < N; ++y) change = std::max(change, std::abs(u[y] - previous[y]));
    previous = u;
    if (change < 1e-5) {
      r.steady = true;
      break;
    }
  }
  for (const auto& p : kGhiaRe100) {
    // Quadratic through the three cell centres nearest to p.y (centres at (j + 1/2)/N).
    const double s = p.y * N - 0.5;
    const int j = std::clamp(int(std::lround(s)), 1, N - 2);
    const double t = s - j;
    const double value = u[j - 1] * t * (t - 1) / 2 + u[j] * (1 - t * t) + u[j + 1] * t * (t + 1) / 2;
    const double dev = std::abs(value - p.u);
    if (dev > r.maxDeviation) {
      r.maxDeviation = dev;
      r.worstY = p.y;
    }
  }
  return r;
}

}  // namespace

std::vector<io::CheckResult> cavityGhia(const io::ValidationOptions& options) {
  const std::string name = "cavity-ghia";
  const int N = options.full ? 128 : 64;
  const double U = 0.1;
  const auto r = cavity<D3Q19, double>(N, U, options.comm);
  std::vector<io::CheckResult> out;
  char where[64];
  std::snprintf(where, sizeof where, "%.4f", r.worstY);
  out.push_back(boundCheck(name,
                           "D3Q19 TRT N=" + std::to_string(N) + " max |u/U - Ghia| on x=1/2 (worst at y=" + where +
                               ")",
                           r.maxDeviation, 0.02));
  out.push_back(boundCheck(name, "steady state reached (steps " + std::to_string(r.steps) + "; 0 = yes)",
                           r.steady ? 0.0 : 1.0, 0.0));
  return out;
}

}  // namespace velarium::lbm::validation
