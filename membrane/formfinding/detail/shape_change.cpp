#include "membrane/formfinding/detail/shape_change.hpp"

#include "membrane/mesh/measure.hpp"
#include "membrane/mesh/topology.hpp"

#include <algorithm>
#include <cmath>

namespace velarium::membrane::detail {

ShapeChange::ShapeChange(const Mesh& mesh) : mesh_(mesh), boundaryNext_(mesh.nodes.size()) {
  for (const auto& [a, b] : boundaryEdges(mesh)) {
    boundaryNext_[a].push_back(b);
    boundaryNext_[b].push_back(a);
  }
}

double ShapeChange::operator()(const std::vector<Eigen::Vector3d>& X, const std::vector<Eigen::Vector3d>& x) const {
  Mesh reference = mesh_;
  reference.nodes = X;
  const std::vector<Eigen::Vector3d> normal = nodeNormals(reference);
  double worst = 0;
  for (size_t n = 0; n < X.size(); ++n) {
    const Eigen::Vector3d d = x[n] - X[n];
    double move = 0;
    if (boundaryNext_[n].empty()) {
      // Interior (or a node on lines only, whose normal is zero: full movement).
      move = normal[n].squaredNorm() > 0 ? std::abs(normal[n].dot(d)) : d.norm();
    } else {
      // Tangent of the boundary line: the chord between its two neighbours.
      Eigen::Vector3d t = Eigen::Vector3d::Zero();
      if (boundaryNext_[n].size() == 2) t = X[boundaryNext_[n][1]] - X[boundaryNext_[n][0]];
      move = t.norm() > 0 ? (d - d.dot(t.normalized()) * t.normalized()).norm() : d.norm();
    }
    worst = std::max(worst, move);
  }
  return worst;
}

}  // namespace velarium::membrane::detail
