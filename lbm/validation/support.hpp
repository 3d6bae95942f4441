#pragma once
// Small helpers the validations share: the whole velocity field gathered on
// every rank by global cell index, a uniform body force, and the observed
// order of convergence between two resolutions.
#include "io/validation.hpp"
#include "lbm/fluid.hpp"

#include <mpi.h>

#include <algorithm>
#include <array>
#include <cmath>
#include <cstddef>
#include <string>
#include <utility>
#include <vector>

namespace velarium::lbm::validation {

// rho, ux, uy, uz of every cell of the domain, x fastest. Cells in
// unallocated blocks and non-fluid cells hold rho = 1, u = 0 (rho = 0 before
// the sum for cells owned elsewhere, so the MPI sum adds exact zeros and the
// result does not depend on the number of ranks).
struct GlobalField {
  std::array<long, 3> cells{0, 0, 0};
  std::vector<double> rho, ux, uy, uz;
  std::size_t index(long x, long y, long z) const { return std::size_t((z * cells[1] + y) * cells[0] + x); }
};

template <class L, class Real>
GlobalField gather(const Fluid<L, Real>& fluid) {
  const Domain& d = fluid.domain();
  GlobalField g;
  g.cells = d.cells();
  const std::size_t total = std::size_t(g.cells[0] * g.cells[1] * g.cells[2]);
  std::vector<double> buf(4 * total, 0.0);
  const int n = fluid.shape().n;
  for (std::size_t lb = 0; lb < fluid.blocks().size(); ++lb) {
    const auto m = fluid.macroscopic(int(lb));
    const auto& c = fluid.blocks()[lb].coord;
    std::size_t k = 0;
    for (int z = 0; z < n; ++z)
      for (int y = 0; y < n; ++y)
        for (int x = 0; x < n; ++x, ++k) {
          const std::size_t i = g.index(long(c[0]) * n + x, long(c[1]) * n + y, long(c[2]) * n + z);
          buf[i] = m.rho[k] - 1.0;  // deviation, so unowned cells add zero
          buf[total + i] = m.ux[k];
          buf[2 * total + i] = m.uy[k];
          buf[3 * total + i] = m.uz[k];
        }
  }
  MPI_Allreduce(MPI_IN_PLACE, buf.data(), int(buf.size()), MPI_DOUBLE, MPI_SUM, d.comm());
  g.rho.assign(buf.begin(), buf.begin() + long(total));
  for (auto& r : g.rho) r += 1.0;
  g.ux.assign(buf.begin() + long(total), buf.begin() + long(2 * total));
  g.uy.assign(buf.begin() + long(2 * total), buf.begin() + long(3 * total));
  g.uz.assign(buf.begin() + long(3 * total), buf.end());
  return g;
}

// The same body force (lattice units) in every cell of every local block.
template <class L, class Real>
void setUniformForce(Fluid<L, Real>& fluid, const std::array<double, 3>& F) {
  const std::size_t cells = fluid.shape().cells;
  for (std::size_t lb = 0; lb < fluid.blocks().size(); ++lb) {
    Real* f = fluid.force(int(lb));
    for (int a = 0; a < 3; ++a) std::fill(f + a * cells, f + (a + 1) * cells, Real(F[a]));
  }
}

// The mode u_y ~ e^{i k x} of a gathered field, as the sums (sin, cos) of
// u_y sin(k x) and u_y cos(k x) over all cells (a shear wave's amplitude
// is their hypot, its phase their angle).
inline std::pair<double, double> shearWaveSums(const GlobalField& g, double k) {
  double s = 0, c = 0;
  for (long z = 0; z < g.cells[2]; ++z)
    for (long y = 0; y < g.cells[1]; ++y)
      for (long x = 0; x < g.cells[0]; ++x) {
        s += g.uy[g.index(x, y, z)] * std::sin(k * double(x));
        c += g.uy[g.index(x, y, z)] * std::cos(k * double(x));
      }
  return {s, c};
}

// Observed order from errors e1 at resolution n1 and e2 at n2 > n1.
inline double observedOrder(double e1, double n1, double e2, double n2) {
  return std::log(e1 / e2) / std::log(n2 / n1);
}

// max |a - b| / max |b| (0 when both vanish).
inline double maxRelativeDifference(const std::vector<double>& a, const std::vector<double>& b) {
  double diff = 0, scale = 0;
  for (std::size_t i = 0; i < a.size(); ++i) {
    diff = std::max(diff, std::abs(a[i] - b[i]));
    scale = std::max(scale, std::abs(b[i]));
  }
  return scale > 0 ? diff / scale : diff;
}

// |value| against an absolute bound (an error norm, a drift); reference 0.
inline io::CheckResult boundCheck(std::string name, std::string quantity, double value, double bound) {
  io::CheckResult r{std::move(name), std::move(quantity), value, 0.0, std::abs(value), bound, false};
  r.pass = r.error <= bound;
  return r;
}

// An observed order against the design order: error is the shortfall
// (design - observed), so a higher order than designed passes.
inline io::CheckResult orderCheck(std::string name, std::string quantity, double observed, double design,
                                  double allowedShortfall) {
  io::CheckResult r{std::move(name), std::move(quantity), observed, design, design - observed, allowedShortfall,
                    false};
  r.pass = std::isfinite(observed) && r.error <= allowedShortfall;
  return r;
}

}  // namespace velarium::lbm::validation
