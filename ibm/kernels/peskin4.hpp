#pragma once
// Peskin's 4-point regularized delta (Peskin 2002, eq. 6.27): support |r| < 2.
// It satisfies the zeroth and first discrete moments, the even/odd split
// (sum over even and over odd points is 1/2 each, which suppresses the
// checkerboard mode) and sum phi^2 = 3/8 for every shift r.
#include <cmath>

namespace velarium::ibm {

inline double peskin4(double r) {
  const double a = std::abs(r);
  if (a < 1) return (3 - 2 * a + std::sqrt(1 + 4 * a - 4 * a * a)) / 8;
  if (a < 2) return (5 - 2 * a - std::sqrt(-7 + 12 * a - 4 * a * a)) / 8;
  return 0;
}

}  // namespace velarium::ibm
