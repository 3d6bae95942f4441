#include "membrane/mesh/detail/polygon.hpp"

#include "membrane/mesh/mesh_error.hpp"

#include <algorithm>
#include <cmath>

namespace velarium::membrane::detail {
namespace {

double cross(const Eigen::Vector2d& a, const Eigen::Vector2d& b, const Eigen::Vector2d& c) {
  return (b - a).x() * (c - a).y() - (b - a).y() * (c - a).x();
}

bool onSegment(const Eigen::Vector2d& a, const Eigen::Vector2d& b, const Eigen::Vector2d& p) {
  return std::min(a.x(), b.x()) <= p.x() && p.x() <= std::max(a.x(), b.x()) &&
         std::min(a.y(), b.y()) <= p.y() && p.y() <= std::max(a.y(), b.y());
}

// Closed segments [a,b] and [c,d] share a point (orientation test).
bool intersect(const Eigen::Vector2d& a, const Eigen::Vector2d& b, const Eigen::Vector2d& c,
               const Eigen::Vector2d& d) {
  const double d1 = cross(c, d, a), d2 = cross(c, d, b), d3 = cross(a, b, c), d4 = cross(a, b, d);
  if (((d1 > 0 && d2 < 0) || (d1 < 0 && d2 > 0)) && ((d3 > 0 && d4 < 0) || (d3 < 0 && d4 > 0))) return true;
  return (d1 == 0 && onSegment(c, d, a)) || (d2 == 0 && onSegment(c, d, b)) ||
         (d3 == 0 && onSegment(a, b, c)) || (d4 == 0 && onSegment(a, b, d));
}

}  // namespace

double signedArea(const std::vector<Eigen::Vector2d>& p) {
  double a = 0;
  for (size_t k = 0; k < p.size(); ++k) {
    const auto& u = p[k];
    const auto& v = p[(k + 1) % p.size()];
    a += u.x() * v.y() - v.x() * u.y();
  }
  return 0.5 * a;
}

void checkSimplePolygon(const std::vector<Eigen::Vector2d>& p, const std::string& what) {
  const size_t n = p.size();
  if (n < 3) throw MeshError(what + ": a polygon needs at least 3 vertices, got " + std::to_string(n));
  for (size_t i = 0; i < n; ++i)
    for (size_t j = i + 1; j < n; ++j)
      if (p[i] == p[j])
        throw MeshError(what + ": vertices " + std::to_string(i + 1) + " and " + std::to_string(j + 1) +
                        " coincide");
  if (signedArea(p) == 0) throw MeshError(what + ": the polygon has zero area");
  // Sides i and j, not neighbours, must not meet.
  for (size_t i = 0; i < n; ++i) {
    for (size_t j = i + 2; j < n; ++j) {
      if (i == 0 && j == n - 1) continue;
      if (intersect(p[i], p[(i + 1) % n], p[j], p[(j + 1) % n]))
        throw MeshError(what + ": sides " + std::to_string(i + 1) + " and " + std::to_string(j + 1) +
                        " cross; the outline must be a simple polygon");
    }
  }
}

}  // namespace velarium::membrane::detail
