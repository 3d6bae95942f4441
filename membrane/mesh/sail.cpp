#include "membrane/mesh/sail.hpp"

#include "membrane/mesh/detail/sets.hpp"
#include "membrane/mesh/mesh_error.hpp"

#include <string>

namespace velarium::membrane {

Mesh fourPointSail(const SailOptions& o) {
  const auto& p = o.corners;
  for (int a = 0; a < 4; ++a)
    for (int b = a + 1; b < 4; ++b)
      if ((p[a] - p[b]).norm() == 0.0)
        throw MeshError("four-point sail: corners " + std::to_string(a + 1) + " and " +
                        std::to_string(b + 1) + " coincide");
  GridOptions g;
  g.nu = o.n12;
  g.nv = o.n23;
  g.shape = o.shape;
  g.diagonal = o.diagonal;
  // Bilinear patch: straight lines in u and v, a hypar for non-planar corners.
  Mesh mesh = structuredGrid(g, [&](double u, double v) -> Eigen::Vector3d {
    return (1 - u) * (1 - v) * p[0] + u * (1 - v) * p[1] + u * v * p[2] + (1 - u) * v * p[3];
  });

  // Boundary walk corner 1 → 2 → 3 → 4 → 1 in grid coordinates.
  std::array<std::vector<int>, 4> edgeNodes;
  for (int i = 0; i <= g.nu; ++i) edgeNodes[0].push_back(gridNode(g, i, 0));
  for (int j = 0; j <= g.nv; ++j) edgeNodes[1].push_back(gridNode(g, g.nu, j));
  for (int i = g.nu; i >= 0; --i) edgeNodes[2].push_back(gridNode(g, i, g.nv));
  for (int j = g.nv; j >= 0; --j) edgeNodes[3].push_back(gridNode(g, 0, j));

  for (int k = 0; k < 4; ++k) {
    const std::string name = "edge_" + std::to_string(k + 1);
    const auto& nodes = edgeNodes[k];
    for (size_t s = 0; s + 1 < nodes.size(); ++s) {
      mesh.lineSets[name].push_back(static_cast<int>(mesh.lines.size()));
      mesh.lineSets["edge_cable"].push_back(static_cast<int>(mesh.lines.size()));
      mesh.lines.push_back({nodes[s], nodes[s + 1]});
    }
    mesh.nodeSets[name] = nodes;
    mesh.nodeSets["corner_" + std::to_string(k + 1)] = {nodes.front()};
  }
  mesh.nodeSets["boundary"] = detail::nodesOfLines(mesh, mesh.lineSets["edge_cable"]);
  return mesh;
}

}  // namespace velarium::membrane
