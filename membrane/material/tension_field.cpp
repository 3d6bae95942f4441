#include "membrane/material/tension_field.hpp"

#include <Eigen/Dense>

#include <algorithm>
#include <cmath>

namespace velarium::membrane {
namespace {

// For the wrinkle direction m = (-sin θ, cos θ) and the tension direction
// n = (cos θ, sin θ): a is m⊗m as a strain in Voigt form, and a·S = S_mm;
// b·S = S_nm; t·S = S_nn. Note da/dθ = -2b and db/dθ = a - t.
struct Directions {
  Eigen::Vector3d a, b, t;
  explicit Directions(double theta) {
    const double c = std::cos(theta), s = std::sin(theta);
    a = {s * s, c * c, -2 * s * c};
    b = {-c * s, s * c, c * c - s * s};
    t = {c * c, s * s, 2 * s * c};
  }
};

}  // namespace

namespace {
StressPoint blend(StressPoint p, const Eigen::Vector3d& trial, const Eigen::Matrix3d& C, double eta) {
  p.S = (1 - eta) * p.S + eta * trial;
  p.C = (1 - eta) * p.C + eta * C;
  return p;
}
}  // namespace

StressPoint tensionField(const Eigen::Vector3d& E, const Eigen::Matrix3d& C,
                         const Eigen::Vector3d& S0, double residual) {
  const Eigen::Vector3d trial = C * E + S0;
  const double centre = 0.5 * (trial(0) + trial(1));
  const double radius = std::hypot(0.5 * (trial(0) - trial(1)), trial(2));
  if (centre - radius > 0) return {trial, C, WrinkleState::taut};

  // Local Newton on (w, θ) from the trial's principal axes.
  double theta = 0.5 * std::atan2(2 * trial(2), trial(0) - trial(1));
  double w = 0;
  {
    const Directions d(theta);
    w = d.a.dot(trial) / d.a.dot(C * d.a);
  }
  const double scale = std::abs(centre) + radius;
  Eigen::Matrix2d J;
  Eigen::Vector3d S;
  for (int it = 0; it < 30; ++it) {
    const Directions d(theta);
    const Eigen::Vector3d Ca = C * d.a, Cb = C * d.b;
    S = trial - w * Ca;
    const Eigen::Vector2d R(d.a.dot(S), d.b.dot(S));
    J << -d.a.dot(Ca), -2 * d.b.dot(S) + 2 * w * d.a.dot(Cb),  //
        -d.b.dot(Ca), (d.a - d.t).dot(S) + 2 * w * d.b.dot(Cb);
    if (R.norm() <= 1e-13 * scale) break;
    Eigen::Vector2d step = J.partialPivLu().solve(-R);
    step(1) = std::clamp(step(1), -0.3, 0.3);  // keep θ within its basin
    w += step(0);
    theta += step(1);
  }
  const Directions d(theta);
  if (d.t.dot(S) <= 0)
    return blend({Eigen::Vector3d::Zero(), Eigen::Matrix3d::Zero(), WrinkleState::slack}, trial, C, residual);

  // d(w,θ)/dE = -J⁻¹ ∂R/∂E with ∂R/∂E = [aᵀC; bᵀC]; S = trial - w·C·a(θ).
  Eigen::Matrix<double, 2, 3> dRdE;
  dRdE.row(0) = (C * d.a).transpose();
  dRdE.row(1) = (C * d.b).transpose();
  const Eigen::Matrix<double, 2, 3> dz = -J.partialPivLu().solve(dRdE);
  Eigen::Matrix3d Ct = C - (C * d.a) * dz.row(0) + 2 * w * (C * d.b) * dz.row(1);
  return blend({S, Ct, WrinkleState::wrinkled}, trial, C, residual);
}

}  // namespace velarium::membrane
