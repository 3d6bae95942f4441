#include "lbm/inflow/wind_profile.hpp"

#include <algorithm>
#include <cmath>

namespace velarium::lbm {

double WindProfile::factor(double height) const {
  const double z = std::max(height, minimumHeight);
  if (kind == WindProfileKind::Logarithmic) {
    if (z <= roughnessLength) return 0;
    return std::log(z / roughnessLength) / std::log(referenceHeight / roughnessLength);
  }
  return z > 0 ? std::pow(z / referenceHeight, exponent) : 0;
}

}  // namespace velarium::lbm
