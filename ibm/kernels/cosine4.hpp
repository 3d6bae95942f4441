#pragma once
// The cosine delta (Peskin 1972): support |r| < 2, smooth (C1) everywhere.
// Zeroth moment and the even/odd split hold exactly; the first moment only
// approximately (|error| < 0.03 of a cell), so it shifts the interface a
// little more than Peskin's 4-point.
#include <cmath>
#include <numbers>

namespace velarium::ibm {

inline double cosine4(double r) {
  const double a = std::abs(r);
  return a < 2 ? (1 + std::cos(std::numbers::pi * a / 2)) / 4 : 0;
}

}  // namespace velarium::ibm
