#pragma once
// How far the shape moved in one URS update. Inside the surface only the
// normal movement counts; on its boundary also the movement across the
// boundary line (an edge cable pulling in), but not along it. Sliding of
// nodes along the surface or the boundary changes the mesh, not the shape,
// and decays far slower than the shape itself.
#include "membrane/mesh/mesh.hpp"

#include <vector>

namespace velarium::membrane::detail {

class ShapeChange {
 public:
  explicit ShapeChange(const Mesh& mesh);

  // Largest shape movement of a node from X to x, in m.
  double operator()(const std::vector<Eigen::Vector3d>& X, const std::vector<Eigen::Vector3d>& x) const;

 private:
  Mesh mesh_;                                   // connectivity (positions replaced per call)
  std::vector<std::vector<int>> boundaryNext_;  // per node: neighbours along the boundary
};

}  // namespace velarium::membrane::detail
