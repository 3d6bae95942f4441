#include "membrane/mesh/structured_grid.hpp"

#include "membrane/mesh/mesh_error.hpp"

#include <string>

namespace velarium::membrane {

int gridNode(const GridOptions& o, int i, int j) {
  const int rowLength = o.periodicU ? o.nu : o.nu + 1;
  if (o.periodicU) i = ((i % o.nu) + o.nu) % o.nu;
  return j * rowLength + i;
}

Mesh structuredGrid(const GridOptions& o,
                    const std::function<Eigen::Vector3d(double, double)>& map) {
  if (o.nu < 1 || o.nv < 1)
    throw MeshError("structured grid: needs at least one cell in each direction, got nu = " +
                    std::to_string(o.nu) + ", nv = " + std::to_string(o.nv));
  if (o.periodicU && o.nu < 3)
    throw MeshError("structured grid: a closed ring needs at least 3 cells around, got nu = " +
                    std::to_string(o.nu));

  Mesh mesh;
  const int rowLength = o.periodicU ? o.nu : o.nu + 1;
  mesh.nodes.reserve(static_cast<size_t>(rowLength) * (o.nv + 1));
  for (int j = 0; j <= o.nv; ++j) {
    const double shift = (o.staggerU && j % 2 == 1) ? 0.5 : 0.0;
    for (int i = 0; i < rowLength; ++i) {
      double u = (i + shift) / o.nu;
      // An open grid keeps its u edges straight: staggering only the interior
      // nodes would bend the edge, so the end nodes of odd rows stay put.
      if (!o.periodicU && shift != 0.0 && (i == 0 || i == o.nu)) u = static_cast<double>(i) / o.nu;
      mesh.nodes.push_back(map(u, static_cast<double>(j) / o.nv));
    }
  }

  for (int j = 0; j < o.nv; ++j) {
    for (int i = 0; i < o.nu; ++i) {
      const int a = gridNode(o, i, j), b = gridNode(o, i + 1, j);
      const int c = gridNode(o, i + 1, j + 1), d = gridNode(o, i, j + 1);
      if (o.shape == CellShape::quads) {
        mesh.quads.push_back({a, b, c, d});
        continue;
      }
      bool forward = true;
      if (o.staggerU)
        forward = (j % 2 == 1);  // the short diagonal of a sheared cell
      else if (o.diagonal == Diagonal::backward)
        forward = false;
      else if (o.diagonal == Diagonal::alternating)
        forward = ((i + j) % 2 == 0);
      if (forward) {
        mesh.triangles.push_back({a, b, c});
        mesh.triangles.push_back({a, c, d});
      } else {
        mesh.triangles.push_back({a, b, d});
        mesh.triangles.push_back({b, c, d});
      }
    }
  }
  return mesh;
}

}  // namespace velarium::membrane
