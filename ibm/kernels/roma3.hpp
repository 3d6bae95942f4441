#pragma once
// Roma, Peskin & Berger (1999) 3-point delta: support |r| < 1.5, narrower
// than Peskin's 4-point (sharper interface, 27 instead of 64 cells per
// marker). Zeroth and first moments hold, and sum phi^2 = 1/2 for every r.
#include <cmath>

namespace velarium::ibm {

inline double roma3(double r) {
  const double a = std::abs(r);
  if (a < 0.5) return (1 + std::sqrt(1 - 3 * a * a)) / 3;
  if (a < 1.5) {
    const double b = 1 - a;
    return (5 - 3 * a - std::sqrt(1 - 3 * b * b)) / 6;
  }
  return 0;
}

}  // namespace velarium::ibm
