#pragma once
// The linear solve of each URS update on the free DOFs. The sparsity pattern
// is the same in every update (same elements), so it is analysed once.
#include <Eigen/SparseCholesky>
#include <Eigen/SparseCore>
#include <Eigen/SparseLU>

#include <vector>

namespace velarium::membrane::detail {

class FreeSolver {
 public:
  // dof[g]: free index of global DOF g, or -1 if fixed; several global DOFs
  // may share one free index (a node that moves along its normal only).
  // symmetric: use LDLᵀ, else LU (an anisotropic stress with λ > 0 has a
  // non-symmetric tangent).
  FreeSolver(std::vector<int> dof, int freeCount, bool symmetric);

  // Free unknowns u for K dx = −R with dx_g = coef[g]·u[dof[g]] (the
  // reduced system Tᵀ K T u = −Tᵀ R). Throws std::runtime_error naming a
  // node without stiffness, or saying the system is singular.
  Eigen::VectorXd solve(const std::vector<Eigen::Triplet<double>>& K, const Eigen::VectorXd& R,
                        const std::vector<double>& coef, int iteration);

 private:
  std::vector<int> dof_;
  int freeCount_;
  bool symmetric_;
  bool analysed_ = false;
  Eigen::SparseMatrix<double> K_;
  Eigen::SimplicialLDLT<Eigen::SparseMatrix<double>> ldlt_;
  Eigen::SparseLU<Eigen::SparseMatrix<double>> lu_;
};

}  // namespace velarium::membrane::detail
