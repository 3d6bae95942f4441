#pragma once
// Global URS residual and tangent: every membrane element and cable of the
// mesh for reference positions X and current positions x.
#include "membrane/mesh/mesh.hpp"

#include <Eigen/Core>
#include <Eigen/SparseCore>

#include <vector>

namespace velarium::membrane::detail {

struct UrsLoading {
  std::vector<Eigen::Matrix2d> triangleSigma, quadSigma;  // N/m, local frame
  std::vector<Eigen::Vector3d> triangleWarp, quadWarp;
  std::vector<double> lineForce;  // N; 0: the line is not a cable
  double lambda = 0;
};

// R (size 3·nodes) and, if K != nullptr, the tangent as triplets (global
// DOF 3·node + component). Throws std::runtime_error naming a folded or
// degenerate element.
void assembleUrs(const Mesh& mesh, const UrsLoading& loading, const std::vector<Eigen::Vector3d>& X,
                 const std::vector<Eigen::Vector3d>& x, Eigen::VectorXd& R,
                 std::vector<Eigen::Triplet<double>>* K);

}  // namespace velarium::membrane::detail
