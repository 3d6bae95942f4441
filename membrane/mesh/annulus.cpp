#include "membrane/mesh/annulus.hpp"

#include "membrane/mesh/detail/sets.hpp"
#include "membrane/mesh/mesh_error.hpp"

#include <cmath>
#include <numbers>
#include <string>

namespace velarium::membrane {

Mesh annulus(const AnnulusOptions& o) {
  if (!(o.bottom.radius > 0) || !(o.top.radius > 0))
    throw MeshError("annulus: ring radii must be positive, got bottom " +
                    std::to_string(o.bottom.radius) + " m, top " + std::to_string(o.top.radius) + " m");
  if (o.bottom.radius == o.top.radius && o.bottom.z == o.top.z)
    throw MeshError("annulus: the two rings coincide (same radius and height)");
  GridOptions g;
  g.nu = o.around;
  g.nv = o.along;
  g.shape = o.shape;
  g.periodicU = true;
  g.staggerU = o.stagger && o.shape == CellShape::triangles;
  Mesh mesh = structuredGrid(g, [&](double u, double v) {
    const double theta = 2 * std::numbers::pi * u;
    const double r = (1 - v) * o.bottom.radius + v * o.top.radius;
    const double z = (1 - v) * o.bottom.z + v * o.top.z;
    return Eigen::Vector3d(o.axis.x() + r * std::cos(theta), o.axis.y() + r * std::sin(theta),
                           o.axis.z() + z);
  });

  for (const auto& [name, j] : {std::pair<std::string, int>{"ring_bottom", 0}, {"ring_top", o.along}}) {
    auto& nodes = mesh.nodeSets[name];
    for (int i = 0; i < o.around; ++i) nodes.push_back(gridNode(g, i, j));
    for (int i = 0; i < o.around; ++i) {
      mesh.lineSets[name].push_back(static_cast<int>(mesh.lines.size()));
      mesh.lines.push_back({nodes[i], nodes[(i + 1) % o.around]});
    }
  }
  mesh.nodeSets["boundary"] = detail::unionOf(mesh, {"ring_bottom", "ring_top"});
  return mesh;
}

}  // namespace velarium::membrane
