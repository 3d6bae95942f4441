#pragma once
// The third-order Hermite polynomials on a lattice, for recursive regularization:
// per pair p (0: xxy/yzz along y, 1: xzz/xyy along x, 2: yyz/xxz along z)
// their sum and difference, which are orthogonal on D3Q19 and D3Q27 alike
// (D3Q19 lacks xyz and gives the difference a norm of its own), and xyz.
namespace velarium::lbm::hermite3 {
// The pair's axis and its two partner axes: H_aab + H_bbc type sums.
constexpr int kAxis[3][3] = {{1, 0, 2}, {0, 2, 1}, {2, 1, 0}};  // {along, first squared, second squared}
template <class L>
constexpr double value(int i, int p, int sign) {
  const auto& c = L::c[i];
  const double a = c[kAxis[p][0]], s1 = c[kAxis[p][1]], s2 = c[kAxis[p][2]];
  return ((s1 * s1 - 1.0 / 3) + sign * (s2 * s2 - 1.0 / 3)) * a;
}
template <class L>
constexpr double norm(int p, int sign) {
  double s = 0;
  for (int i = 0; i < L::Q; ++i) s += L::w[i] * value<L>(i, p, sign) * value<L>(i, p, sign);
  return s;
}
template <class L>
constexpr double normXyz() {
  double s = 0;
  for (int i = 0; i < L::Q; ++i) {
    const double h = double(L::c[i][0]) * L::c[i][1] * L::c[i][2];
    s += L::w[i] * h * h;
  }
  return s;
}
}  // namespace velarium::lbm::hermite3
