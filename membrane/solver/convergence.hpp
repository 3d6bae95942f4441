#pragma once
// The level below which a residual is round-off: positions x = X + u carry
// an error of ~eps·|x| and the stiffness turns it into force noise of
// ~eps·|x|·K_ii per DOF. In prestressed cables and stiff membranes this
// noise can exceed any relative tolerance on the (small) net load, so the
// Newton loops also stop when the residual reaches this floor.
#include "membrane/solver/assembler.hpp"

#include <cmath>
#include <limits>

namespace velarium::membrane {

inline double roundoffResidual(const SparseMatrix& K, const Model& model, const Eigen::VectorXd& u) {
  double xmax = 0;
  for (int n = 0; n < model.nodeCount(); ++n)
    xmax = std::max(xmax, (model.reference()[n] + u.segment<3>(3 * n)).cwiseAbs().maxCoeff());
  return 4 * std::numeric_limits<double>::epsilon() * xmax * K.diagonal().norm();
}

}  // namespace velarium::membrane
