#pragma once
// Sparse direct solve of the free×free system: SimplicialLDLT for symmetric
// tangents, SparseLU for the non-symmetric one of follower pressure. The
// symbolic analysis runs once per pattern; each call refactorizes values.
// A singular matrix throws SingularStructure naming the nodes and directions
// that nothing holds.
#include "membrane/solver/assembler.hpp"
#include "membrane/solver/errors.hpp"

#include <Eigen/SparseCholesky>
#include <Eigen/SparseLU>

#include <string>

namespace velarium::membrane {

class LinearSolver {
 public:
  explicit LinearSolver(const Assembler& assembler) : assembler_(assembler) {}

  // `what` says which matrix it is, for the message (e.g. "tangent stiffness").
  void factorize(const SparseMatrix& K, bool symmetric, const std::string& what = "tangent stiffness");
  Eigen::VectorXd solve(const Eigen::VectorXd& b) const;

 private:
  [[noreturn]] void singular(const std::vector<int>& equations, const std::string& what) const;

  const Assembler& assembler_;
  bool symmetric_ = true, analyzedLdlt_ = false, analyzedLu_ = false;
  Eigen::SimplicialLDLT<SparseMatrix> ldlt_;
  Eigen::SparseLU<SparseMatrix> lu_;
};

}  // namespace velarium::membrane
