#pragma once
// membrane::Mesh (SI) -> ibm::Surface (lattice units). Header only, so ibm
// depends on the mesh header and Eigen but never links velarium_membrane.
#include "ibm/surface.hpp"
#include "membrane/mesh/mesh.hpp"

namespace velarium::ibm {

// origin: the SI position of the fluid domain's lower corner (x = 0 in
// lattice units); dx: the cell size in m.
inline Surface surfaceFromMesh(const membrane::Mesh& mesh, const std::array<double, 3>& origin, double dx) {
  Surface s;
  s.nodes.reserve(mesh.nodes.size());
  for (const auto& p : mesh.nodes)
    s.nodes.push_back({(p.x() - origin[0]) / dx, (p.y() - origin[1]) / dx, (p.z() - origin[2]) / dx});
  s.triangles = mesh.triangles;
  s.quads = mesh.quads;
  return s;
}

}  // namespace velarium::ibm
