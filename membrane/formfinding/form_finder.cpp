#include "membrane/formfinding/form_finder.hpp"

#include "membrane/formfinding/detail/free_solver.hpp"
#include "membrane/formfinding/detail/shape_change.hpp"
#include "membrane/formfinding/detail/urs_assembly.hpp"
#include "membrane/formfinding/detail/urs_setup.hpp"
#include "membrane/mesh/measure.hpp"
#include "membrane/mesh/topology.hpp"

#include <cmath>
#include <stdexcept>
#include <string>

namespace velarium::membrane {
namespace {

using Triplets = std::vector<Eigen::Triplet<double>>;

}  // namespace

FormFindingResult findForm(const Mesh& initial, const FormFindingOptions& o) {
  const detail::UrsSetup setup = detail::ursSetup(initial, o);
  const size_t nodes = initial.nodes.size();
  // Free unknowns: three per free node, or one (along the normal) per
  // interior node under mesh control.
  std::vector<char> alongNormal(nodes, 0);
  if (o.normalOnly) {
    alongNormal.assign(nodes, 1);
    for (int n : boundaryNodes(initial)) alongNormal[n] = 0;
  }
  std::vector<int> dof(3 * nodes, -1);
  int freeCount = 0;
  for (size_t n = 0; n < nodes; ++n) {
    if (setup.fixed[n]) continue;
    for (int c = 0; c < 3; ++c) dof[3 * n + c] = alongNormal[n] ? freeCount : freeCount + c;
    freeCount += alongNormal[n] ? 1 : 3;
  }
  std::vector<double> coef(3 * nodes, 1.0);

  std::vector<Eigen::Vector3d> X = initial.nodes, x = initial.nodes;
  Eigen::VectorXd R;
  Triplets K;
  FormFindingResult result;
  result.mesh = initial;
  const detail::ShapeChange shapeChange(initial);
  // For λ = 0 or isotropic stress the tangent derives from a potential.
  detail::FreeSolver solver(dof, freeCount, o.lambda == 0 || setup.allIsotropic);

  for (int it = 1; it <= o.maxIterations; ++it) {
    if (o.normalOnly) {
      Mesh reference = initial;
      reference.nodes = X;
      const std::vector<Eigen::Vector3d> normal = nodeNormals(reference);
      for (size_t n = 0; n < nodes; ++n)
        if (alongNormal[n])
          for (int c = 0; c < 3; ++c) coef[3 * n + c] = normal[n][c];
    }
    for (int step = 0; step < o.newtonStepsPerUpdate; ++step) {
      detail::assembleUrs(initial, setup.loading, X, x, R, &K);
      if (o.regularization > 0) {
        Mesh reference = initial;
        reference.nodes = X;
        detail::addTangentialSprings(reference, o.regularization, X, x, dof, R, K);
      }
      const Eigen::VectorXd u = solver.solve(K, R, coef, it);
      for (size_t n = 0; n < nodes; ++n)
        for (int c = 0; c < 3; ++c)
          if (dof[3 * n + c] >= 0) x[n][c] += coef[3 * n + c] * u[dof[3 * n + c]];
    }
    const double change = shapeChange(X, x) / setup.size;
    result.shapeChange.push_back(change);
    result.iterations = it;
    X = x;  // the update of the reference that gives URS its name
    if (change < o.tolerance) {
      result.converged = true;
      break;
    }
  }

  // The true out-of-balance force at the found shape: with X = x every λ
  // gives the same (F = I), so this is the equilibrium of the prescribed stress.
  detail::assembleUrs(initial, setup.loading, x, x, R, nullptr);
  // Under mesh control only the balance along the normal is sought.
  double worst = 0;
  for (size_t n = 0; n < nodes; ++n) {
    if (setup.fixed[n]) continue;
    const Eigen::Vector3d r = R.segment<3>(3 * static_cast<Eigen::Index>(n));
    const Eigen::Vector3d c(coef[3 * n], coef[3 * n + 1], coef[3 * n + 2]);
    worst = std::max(worst, alongNormal[n] ? std::abs(c.dot(r)) : r.cwiseAbs().maxCoeff());
  }
  result.residual = worst / setup.forceScale;

  result.mesh.nodes = x;
  detail::ursStressOutput(result.mesh, setup, result);
  return result;
}

}  // namespace velarium::membrane
