#pragma once
// Geometric measures of a surface mesh: areas and normals. Used by the tests
// (disc area → πR²), form finding (catenoid area) and the input checks.
#include "membrane/mesh/mesh.hpp"

namespace velarium::membrane {

// Area vector (normal × area) of a triangle / quad. For a warped quad this is
// half the cross product of its diagonals: the exact vector area of the
// bilinear patch, whose length is close to its area for mild warping.
Eigen::Vector3d triangleAreaVector(const Mesh& mesh, int t);
Eigen::Vector3d quadAreaVector(const Mesh& mesh, int q);

// Total area of all triangles and quads (bilinear quads integrated with 2×2 Gauss).
double surfaceArea(const Mesh& mesh);

// Area of one quad as the integral of |x_ξ × x_η| over the bilinear patch.
double quadArea(const Mesh& mesh, int q);

// Lumped unit normals at the nodes: the area-weighted mean of the adjacent
// element normals (zero for nodes on lines only).
std::vector<Eigen::Vector3d> nodeNormals(const Mesh& mesh);

}  // namespace velarium::membrane
