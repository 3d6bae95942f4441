// A cable pretensioned by T between fixed ends, first natural frequency
// against the taut string, f1 = (1/2L)·sqrt(T/μ): from the eigenvalues of
// (K, M) at the prestressed reference with consistent and lumped mass, and
// from a generalized-α free vibration of the plucked cable (period from the
// zero crossings), which tests the dynamics on a many-DOF model.
#include "membrane/solver/generalized_alpha.hpp"
#include "membrane/validation/structural.hpp"

#include <Eigen/Eigenvalues>

#include <cmath>
#include <numbers>

namespace velarium::membrane {
namespace {

Mesh straightCable(double L, int n) {
  Mesh m;
  for (int i = 0; i <= n; ++i) m.nodes.emplace_back(L * i / n, 0, 0);
  for (int i = 0; i < n; ++i) {
    m.lineSets["cable"].push_back(i);
    m.lines.push_back({i, i + 1});
  }
  m.nodeSets["ends"] = {0, n};
  return m;
}

double modalFrequency(const Model& model, bool lumped) {
  Assembler assembler(model);
  SparseMatrix K = assembler.pattern(), M = assembler.pattern();
  Eigen::VectorXd f;
  assembler.internal(Eigen::VectorXd::Zero(model.dofCount()), f, &K);
  assembler.mass(lumped, M);
  const Eigen::MatrixXd Kd(K), Md(M);
  Eigen::GeneralizedSelfAdjointEigenSolver<Eigen::MatrixXd> eig(Kd, Md);
  return std::sqrt(eig.eigenvalues()(0)) / (2 * std::numbers::pi);
}

}  // namespace

std::vector<io::CheckResult> cableFrequency(const io::ValidationOptions& options) {
  const double L = 10, T = 1000, mu = 1, EA = 1e6;
  const int n = options.full ? 80 : 40;
  const double f1 = std::sqrt(T / mu) / (2 * L);
  Model model(straightCable(L, n));
  model.addCables("cable", {EA, T, mu, true});
  model.fix("ends");
  const std::string mesh = " (" + std::to_string(n) + " elements)";
  std::vector<io::CheckResult> out{
      io::relativeCheck("cable_frequency", "f1 modal, consistent mass" + mesh, modalFrequency(model, false), f1, 1e-3),
      io::relativeCheck("cable_frequency", "f1 modal, lumped mass" + mesh, modalFrequency(model, true), f1, 1e-3)};

  // Pluck in the first mode shape (amplitude 1e-4·L keeps the stretching
  // stiffening below 1e-4) and count zero crossings of the mid node.
  GeneralizedAlpha dyn(model, {}, {.rhoInfinity = 1.0});
  Eigen::VectorXd d0 = Eigen::VectorXd::Zero(model.dofCount());
  for (int i = 0; i <= n; ++i) d0(3 * i + 2) = 1e-4 * L * std::sin(std::numbers::pi * i / n);
  dyn.initialize(d0);
  const int perPeriod = 100, periods = 5;
  const double h = 1 / (f1 * perPeriod);
  const int mid = 3 * (n / 2) + 2;
  std::vector<double> crossings;
  double prev = dyn.displacement()(mid);
  for (int s = 0; s < perPeriod * periods + 10; ++s) {
    dyn.advance(h, {});
    const double now = dyn.displacement()(mid);
    if ((prev > 0) != (now > 0)) crossings.push_back(dyn.time() - h * now / (now - prev));
    prev = now;
  }
  const double period = 2 * (crossings.back() - crossings.front()) / (crossings.size() - 1);
  // At h/T = 0.01 the trapezoidal-like ρ∞ = 1 scheme lengthens the period by ≈ 0.03 %.
  out.push_back(io::relativeCheck("cable_frequency", "f1 generalized-alpha, h = T/100" + mesh, 1 / period, f1, 2e-3));
  return out;
}

}  // namespace velarium::membrane
