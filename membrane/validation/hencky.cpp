// Hencky's clamped circular membrane under uniform pressure, solved with the
// full nonlinear model (Green–Lagrange strain, follower pressure) at a small
// load, p·a/(E·h) = 1e-4 (w0/a ≈ 3 %), where the Föppl–von Kármán
// assumptions behind Hencky's series hold to O((w0/a)²) ≈ 0.1 %.
#include "membrane/material/plane_stress.hpp"
#include "membrane/mesh/disc.hpp"
#include "membrane/solver/statics.hpp"
#include "membrane/validation/structural.hpp"

#include <cmath>

namespace velarium::membrane {
namespace {

double centreDeflection(double nu, int rings, int* iterations) {
  const double a = 1, E = 1e9, h = 1e-3, load = 1e-4, p = load * E * h / a, C = nu > 0 ? 0.6534 : 0.7183;
  Model model(disc({.radius = a, .rings = rings}));
  MembraneSection s;
  s.C = isotropicPlaneStress(E, nu);
  s.thickness = h;
  model.setMembraneSection(s);
  model.fix("boundary");
  Statics statics(model, {.loadSteps = 1, .maxIterations = 40});
  // An unstressed flat disc has no stiffness out of plane; start Newton from
  // a paraboloid of half Hencky's height (the converged answer does not
  // depend on it).
  Eigen::VectorXd u = Eigen::VectorXd::Zero(model.dofCount());
  const double guess = 0.5 * C * a * std::cbrt(load);
  for (int n = 0; n < model.nodeCount(); ++n)
    u(3 * n + 2) = guess * (1 - model.reference()[n].squaredNorm() / (a * a));
  for (int n : model.nodeSet("boundary")) u(3 * n + 2) = 0;
  statics.setDisplacement(u);
  Loads loads;
  loads.pressure = p;
  const StaticsReport r = statics.solve(loads);
  if (iterations) *iterations = r.iterations;
  return statics.displacement()(3 * model.nodeSet("centre")[0] + 2) / a;
}

}  // namespace

std::vector<io::CheckResult> henckyMembrane(const io::ValidationOptions& options) {
  const int rings = options.full ? 64 : 32;
  std::vector<io::CheckResult> out;
  for (double nu : {0.3, 0.0}) {
    const double C = nu > 0 ? 0.6534 : 0.7183;
    const double w0 = centreDeflection(nu, rings, nullptr);
    out.push_back(io::relativeCheck("hencky", "w0/a (nu=" + std::string(nu > 0 ? "0.3" : "0") + ", " +
                                                  std::to_string(rings) + " rings)",
                                    w0, C * std::cbrt(1e-4), 0.01));
  }
  return out;
}

}  // namespace velarium::membrane
