// Generalized-α on the undamped oscillator m·ü + k·u = 0 (a mass on a truss,
// m = k = 1, T = 2π). Period error and algorithmic damping come from the
// eigenvalues of the amplification matrix, which is measured column by
// column by advancing the real integrator one step from the unit states
// (d, h·v, h²·a) = e_k: for the principal pair λ = exp(ω̄h(−ξ̄ ± i)),
// T̄/T − 1 = ωh/arg λ − 1 and ξ̄ = −ln|λ|/arg λ (Chung & Hulbert 1993, Fig. 3–4).
// The order of accuracy comes from the largest error of the free response
// over two periods for h = T/20, T/40, T/80. Amplitudes of 1e-7·L keep the truss linear to 1e-7.
#include "membrane/solver/generalized_alpha.hpp"
#include "membrane/validation/structural.hpp"

#include <Eigen/Eigenvalues>

#include <algorithm>
#include <cmath>
#include <complex>
#include <cstdio>
#include <numbers>

namespace velarium::membrane {
namespace {

Model oscillator() {
  Mesh m;
  m.nodes = {Eigen::Vector3d(0, 0, 0), Eigen::Vector3d(1, 0, 0)};
  m.lines = {{0, 1}};
  m.lineSets["spring"] = {0};
  Model model(std::move(m));
  model.addCables("spring", {1.0, 0.0, 2.0, false});  // k = EA/L = 1, lumped m = μL/2 = 1
  for (int d = 0; d < 3; ++d) model.fix(0, d);
  model.fix(1, 1);
  model.fix(1, 2);
  return model;
}

std::string fmt(double v) {
  char b[32];
  std::snprintf(b, sizeof b, "%g", v);
  return b;
}

io::CheckResult pointsCheck(std::string quantity, double value, double reference) {
  io::CheckResult r{"generalized_alpha", std::move(quantity), value, reference, std::abs(value - reference), 0.05, false};
  r.pass = r.error <= r.tolerance;
  return r;
}

}  // namespace

std::vector<io::CheckResult> generalizedAlphaOscillator(const io::ValidationOptions&) {
  struct Row {
    double rho, period, damping;  // reference, %
  };
  const Row rows[] = {{1.0, 3.21, 0.0}, {0.8, 3.38, 0.016}, {0.5, 4.67, 0.378}, {0.0, 12.32, 5.50}};
  const double T = 2 * std::numbers::pi, delta = 1e-7;
  const int x = 3;  // DOF of node 1 along the truss
  std::vector<io::CheckResult> out;
  const Model model = oscillator();
  for (const Row& row : rows) {
    GeneralizedAlpha ga(model, {}, {.rhoInfinity = row.rho, .lumpedMass = true, .residualTolerance = 1e-12});
    const double h = 0.1 * T;
    Eigen::Matrix3d A;
    for (int k = 0; k < 3; ++k) {
      State s = ga.save();
      s.d.setZero();
      s.v.setZero();
      s.a.setZero();
      (k == 0 ? s.d : k == 1 ? s.v : s.a)(x) = delta / std::pow(h, k);
      ga.restore(s);
      ga.advance(h, {});
      A.col(k) << ga.displacement()(x), h * ga.velocity()(x), h * h * ga.acceleration()(x);
      A.col(k) /= delta;
    }
    const Eigen::Vector3cd lambda = Eigen::EigenSolver<Eigen::Matrix3d>(A).eigenvalues();
    int p = 0;
    for (int i = 1; i < 3; ++i)
      if (std::abs(lambda(i).imag()) > std::abs(lambda(p).imag())) p = i;
    const double arg = std::abs(std::arg(lambda(p)));
    const double periodError = 100 * (2 * std::numbers::pi * 0.1 / arg - 1);
    const double damping = 100 * -std::log(std::abs(lambda(p))) / arg;
    out.push_back(pointsCheck("period error % (rho_inf=" + fmt(row.rho) + ", h/T=0.1)", periodError, row.period));
    out.push_back(pointsCheck("damping ratio % (rho_inf=" + fmt(row.rho) + ", h/T=0.1)", damping, row.damping));
  }

  // Observed order from the free response: d(0) = δ, v(0) = 0; exact δ·cos t.
  for (double rho : {1.0, 0.5, 0.0}) {
    double err[3];
    for (int i = 0; i < 3; ++i) {
      const int steps = 20 << i;
      GeneralizedAlpha ga(model, {}, {.rhoInfinity = rho, .lumpedMass = true, .residualTolerance = 1e-12});
      Eigen::VectorXd d0 = Eigen::VectorXd::Zero(model.dofCount());
      d0(x) = delta;
      ga.initialize(d0);
      // The largest error over the history: at t = nT alone the phase
      // error would enter squared and fake a fourth order.
      err[i] = 0;
      for (int s = 0; s < 2 * steps; ++s) {
        ga.advance(T / steps, {});
        err[i] = std::max(err[i], std::abs(ga.displacement()(x) - delta * std::cos(ga.time())) / delta);
      }
    }
    const double order = std::log2(err[1] / err[2]);
    out.push_back(io::relativeCheck("generalized_alpha",
                                    "observed order (rho_inf=" + fmt(rho) + ", h=T/40..T/80; T/20: " +
                                        fmt(std::log2(err[0] / err[1])) + ")",
                                    order, 2.0, 0.05));
  }
  return out;
}

}  // namespace velarium::membrane
