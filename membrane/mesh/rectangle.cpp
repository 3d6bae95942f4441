#include "membrane/mesh/rectangle.hpp"

#include "membrane/mesh/detail/sets.hpp"
#include "membrane/mesh/mesh_error.hpp"

#include <string>

namespace velarium::membrane {

Mesh rectangle(const RectangleOptions& o) {
  if (!(o.lx > 0) || !(o.ly > 0))
    throw MeshError("rectangle: lx and ly must be positive, got lx = " + std::to_string(o.lx) +
                    " m, ly = " + std::to_string(o.ly) + " m");
  GridOptions g;
  g.nu = o.nx;
  g.nv = o.ny;
  g.shape = o.shape;
  g.diagonal = o.diagonal;
  Mesh mesh = structuredGrid(g, [&](double u, double v) {
    return Eigen::Vector3d(o.origin.x() + u * o.lx, o.origin.y() + v * o.ly, o.origin.z());
  });

  auto& sets = mesh.nodeSets;
  for (int j = 0; j <= o.ny; ++j) {
    sets["edge_xmin"].push_back(gridNode(g, 0, j));
    sets["edge_xmax"].push_back(gridNode(g, o.nx, j));
  }
  for (int i = 0; i <= o.nx; ++i) {
    sets["edge_ymin"].push_back(gridNode(g, i, 0));
    sets["edge_ymax"].push_back(gridNode(g, i, o.ny));
  }
  sets["corner_xmin_ymin"] = {gridNode(g, 0, 0)};
  sets["corner_xmax_ymin"] = {gridNode(g, o.nx, 0)};
  sets["corner_xmax_ymax"] = {gridNode(g, o.nx, o.ny)};
  sets["corner_xmin_ymax"] = {gridNode(g, 0, o.ny)};
  sets["boundary"] = detail::unionOf(mesh, {"edge_xmin", "edge_xmax", "edge_ymin", "edge_ymax"});
  return mesh;
}

Mesh strip(double length, double width, int n, CellShape shape) {
  RectangleOptions o;
  o.lx = length;
  o.ly = width;
  o.nx = n;
  o.ny = 1;
  o.shape = shape;
  return rectangle(o);
}

}  // namespace velarium::membrane
