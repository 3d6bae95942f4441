#include "membrane/formfinding/detail/free_solver.hpp"

#include <cmath>
#include <stdexcept>
#include <string>

namespace velarium::membrane::detail {

FreeSolver::FreeSolver(std::vector<int> dof, int freeCount, bool symmetric)
    : dof_(std::move(dof)), freeCount_(freeCount), symmetric_(symmetric), K_(freeCount, freeCount) {}

Eigen::VectorXd FreeSolver::solve(const std::vector<Eigen::Triplet<double>>& triplets, const Eigen::VectorXd& R,
                                  const std::vector<double>& coef, int iteration) {
  std::vector<Eigen::Triplet<double>> free;
  free.reserve(triplets.size());
  for (const auto& t : triplets)
    if (dof_[t.row()] >= 0 && dof_[t.col()] >= 0)
      free.emplace_back(dof_[t.row()], dof_[t.col()], coef[t.row()] * coef[t.col()] * t.value());
  K_.setFromTriplets(free.begin(), free.end());  // duplicates are summed: Tᵀ K T
  Eigen::VectorXd rhs = Eigen::VectorXd::Zero(freeCount_);
  for (size_t g = 0; g < dof_.size(); ++g)
    if (dof_[g] >= 0) rhs[dof_[g]] -= coef[g] * R[static_cast<Eigen::Index>(g)];

  // A free DOF without stiffness: name the node rather than fail in the solver.
  const Eigen::VectorXd diag = K_.diagonal();
  for (size_t g = 0; g < dof_.size(); ++g)
    if (dof_[g] >= 0 && coef[g] != 0 && !(std::abs(diag[dof_[g]]) > 0))
      throw std::runtime_error("form finding: node " + std::to_string(g / 3) +
                               " is free but carries no stress (it is on no element and no cable with a force); "
                               "fix it or give its cable a force");
  Eigen::VectorXd dx;
  bool ok = false;
  if (symmetric_) {
    if (!analysed_) ldlt_.analyzePattern(K_);
    ldlt_.factorize(K_);
    ok = ldlt_.info() == Eigen::Success;
    if (ok) dx = ldlt_.solve(rhs);
  } else {
    if (!analysed_) lu_.analyzePattern(K_);
    lu_.factorize(K_);
    ok = lu_.info() == Eigen::Success;
    if (ok) dx = lu_.solve(rhs);
  }
  analysed_ = true;
  if (!ok || !dx.allFinite())
    throw std::runtime_error("form finding: singular system at iteration " + std::to_string(iteration) +
                             ": the free nodes are not held in every direction (fix more nodes, or use a "
                             "smaller lambda)");
  return dx;
}

}  // namespace velarium::membrane::detail
