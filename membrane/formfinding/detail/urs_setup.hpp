#pragma once
// Translating FormFindingOptions into per-element URS data (stress, warp,
// cable forces, fixed nodes) with the input checks, and the pieces of the
// form finder that are not the iteration itself.
#include "membrane/formfinding/detail/urs_assembly.hpp"
#include "membrane/formfinding/form_finder.hpp"

#include <vector>

namespace velarium::membrane::detail {

struct UrsSetup {
  UrsLoading loading;
  std::vector<char> fixed;  // per node
  bool allIsotropic = true;
  double size = 1;        // bounding-box diagonal, m
  double forceScale = 1;  // largest stress × size or cable force, N
};

// Throws std::invalid_argument naming unknown sets (with those that exist)
// or a bad λ, tolerance or iteration count.
UrsSetup ursSetup(const Mesh& mesh, const FormFindingOptions& options);

// Tangential springs α·k_n (I − n nᵀ)(x − X) at every free node, k_n the
// mean diagonal stiffness of the node already in K, n the reference normal.
void addTangentialSprings(const Mesh& reference, double alpha, const std::vector<Eigen::Vector3d>& X,
                          const std::vector<Eigen::Vector3d>& x, const std::vector<int>& dof,
                          Eigen::VectorXd& R, std::vector<Eigen::Triplet<double>>& K);

// Element stresses and line forces of the found shape into `result`.
void ursStressOutput(const Mesh& shape, const UrsSetup& setup, FormFindingResult& result);

}  // namespace velarium::membrane::detail
