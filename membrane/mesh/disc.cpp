#include "membrane/mesh/disc.hpp"

#include "membrane/mesh/detail/ring_strip.hpp"
#include "membrane/mesh/mesh_error.hpp"

#include <cmath>
#include <numbers>
#include <string>

namespace velarium::membrane {

Mesh disc(const DiscOptions& o) {
  if (!(o.radius > 0))
    throw MeshError("disc: radius must be positive, got " + std::to_string(o.radius) + " m");
  if (o.rings < 1)
    throw MeshError("disc: needs at least 1 ring, got rings = " + std::to_string(o.rings));

  Mesh mesh;
  mesh.nodes.push_back(o.centre);
  std::vector<int> inner{0};
  std::vector<double> innerAngle{0.0};
  for (int k = 1; k <= o.rings; ++k) {
    const int count = 6 * k;
    const double r = o.radius * k / o.rings;
    std::vector<int> ring;
    std::vector<double> angle;
    for (int j = 0; j < count; ++j) {
      const double a = 2 * std::numbers::pi * j / count;
      ring.push_back(static_cast<int>(mesh.nodes.size()));
      angle.push_back(a);
      mesh.nodes.push_back(o.centre + Eigen::Vector3d(r * std::cos(a), r * std::sin(a), 0));
    }
    detail::stitchRings(inner, innerAngle, ring, angle, mesh.triangles);
    inner = std::move(ring);
    innerAngle = std::move(angle);
  }

  mesh.nodeSets["centre"] = {0};
  mesh.nodeSets["boundary"] = inner;
  for (size_t j = 0; j < inner.size(); ++j) {
    mesh.lineSets["boundary"].push_back(static_cast<int>(mesh.lines.size()));
    mesh.lines.push_back({inner[j], inner[(j + 1) % inner.size()]});
  }
  return mesh;
}

}  // namespace velarium::membrane
