#pragma once
// One cell's populations, read and changed in place by the boundary passes
// (inlet layer, wall function): f points at the cell's first population, n
// is the stride between directions (the block's cell count in memory, the
// lane count in a chunk the kernel holds), and the populations sit in their
// natural slots.
#include <cstddef>

namespace velarium::lbm {

struct CellMoment {
  double rho = 1;
  double j[3] = {0, 0, 0};  // momentum
};

template <class L, class Real>
CellMoment cellMoment(const Real* f, std::size_t n) {
  CellMoment m;
  double drho = 0;
  for (int i = 0; i < L::Q; ++i) {
    const double v = f[std::size_t(i) * n];
    drho += v;
    for (int a = 0; a < 3; ++a) m.j[a] += L::c[i][a] * v;
  }
  m.rho = 1 + drho;
  return m;
}

// Replaces the equilibrium part at velocity u by the one at `to` (same
// density), keeping the non-equilibrium part: the cell's velocity becomes
// `to` and its stresses stay.
template <class L, class Real>
void shiftEquilibrium(Real* f, std::size_t n, double rho, const double u[3], const double to[3]) {
  const double usq = u[0] * u[0] + u[1] * u[1] + u[2] * u[2];
  const double tsq = to[0] * to[0] + to[1] * to[1] + to[2] * to[2];
  for (int i = 0; i < L::Q; ++i) {
    const double cu = L::c[i][0] * u[0] + L::c[i][1] * u[1] + L::c[i][2] * u[2];
    const double ct = L::c[i][0] * to[0] + L::c[i][1] * to[1] + L::c[i][2] * to[2];
    const double shift = L::w[i] * rho * (3 * (ct - cu) + 4.5 * (ct * ct - cu * cu) - 1.5 * (tsq - usq));
    Real& v = f[std::size_t(i) * n];
    v = Real(double(v) + shift);
  }
}

}  // namespace velarium::lbm
