#pragma once
// The 2-point hat (trilinear interpolation): support |r| < 1. Zeroth and
// first moments hold; cheapest, but the interpolated velocity is only C0 in
// the marker position, so moving markers see a force ripple at cell faces.
#include <cmath>

namespace velarium::ibm {

inline double linear2(double r) {
  const double a = std::abs(r);
  return a < 1 ? 1 - a : 0;
}

}  // namespace velarium::ibm
