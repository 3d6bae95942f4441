#include "membrane/mesh/detail/ring_strip.hpp"

#include <cstddef>
#include <numbers>

namespace velarium::membrane::detail {

void stitchRings(const std::vector<int>& inner, const std::vector<double>& innerAngle,
                 const std::vector<int>& outer, const std::vector<double>& outerAngle,
                 std::vector<std::array<int, 3>>& triangles) {
  const size_t m = inner.size(), n = outer.size();
  if (m == 1) {
    for (size_t j = 0; j < n; ++j) triangles.push_back({inner[0], outer[j], outer[(j + 1) % n]});
    return;
  }
  // Angle of position k on a ring, unwrapped past 2π.
  auto at = [](const std::vector<double>& a, size_t k) {
    return k < a.size() ? a[k] : a[k - a.size()] + 2 * std::numbers::pi;
  };
  // Twice the mid-angle of the ring segment that starts at position k.
  auto mid = [&](const std::vector<double>& a, size_t k) { return at(a, k) + at(a, k + 1); };
  size_t i = 0, j = 0;
  while (i < m || j < n) {
    // Advance the ring whose next segment is centred first: with nodes that
    // line up radially (the hexagonal disc) this avoids the 30°-30°-120°
    // sliver that comparing node angles produces.
    const bool advanceOuter = j < n && (i == m || mid(outerAngle, j) <= mid(innerAngle, i));
    if (advanceOuter) {
      triangles.push_back({inner[i % m], outer[j], outer[(j + 1) % n]});
      ++j;
    } else {
      triangles.push_back({inner[i], outer[j % n], inner[(i + 1) % m]});
      ++i;
    }
  }
}

}  // namespace velarium::membrane::detail
