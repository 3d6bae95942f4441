#pragma once
// Static equilibrium f_int(u) = λ·f_ext(u) by Newton–Raphson: the load factor
// λ goes to 1 in equal steps; each step iterates with the consistent tangent
// (non-symmetric with follower pressure, then SparseLU) and a line search on
// the energy product Δu·r. Converged when the residual or the energy
// criterion holds: the energy one is quadratic in the residual and catches
// the round-off floor of the residual (x = X + u carries ~1e-16·|X|, which
// E·h turns into force noise in stiff membranes); and at the residual's
// round-off floor (solver/convergence.hpp). Starts from displacement(): set an initial shape with
// setDisplacement, e.g. for an unstressed flat membrane under pressure.
#include "membrane/solver/assembler.hpp"
#include "membrane/solver/linear_solver.hpp"


namespace velarium::membrane {

struct StaticsOptions {
  int loadSteps = 1;
  int maxIterations = 50;             // per load step
  double residualTolerance = 1e-8;    // ||r|| <= tol·max(||f_ext||, ||f_int||) over free DOF
  double energyTolerance = 1e-20;     // |Δu·r| <= tol·|Δu·r| of the step's first iteration
  bool lineSearch = true;
};

struct StaticsReport {
  bool converged = false;
  int iterations = 0;        // in all load steps
  double residual = 0;       // final relative residual
};

class Statics {
 public:
  explicit Statics(const Model& model, StaticsOptions options = {});

  StaticsReport solve(const Loads& loads);

  const Eigen::VectorXd& displacement() const { return u_; }  // full size (3 per node)
  void setDisplacement(const Eigen::VectorXd& u) { u_ = u; }
  const Assembler& assembler() const { return assembler_; }
  // Reactions and internal forces of the last solve, full size.
  const Eigen::VectorXd& internalForce() const { return fint_; }

 private:
  // Residual r = f_int − f_ext (reduced) at u; tangent into K_ if wanted.
  Eigen::VectorXd residual(const Eigen::VectorXd& u, const Loads& loads, double factor, bool tangent,
                           double* scale);

  const Model& model_;
  StaticsOptions options_;
  Assembler assembler_;
  LinearSolver solver_;
  SparseMatrix K_;
  Eigen::VectorXd u_, fint_;
};

}  // namespace velarium::membrane
