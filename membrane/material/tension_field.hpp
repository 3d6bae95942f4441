#pragma once
// Tension-field wrinkling: a membrane has no bending stiffness, so it wrinkles
// instead of carrying compression. At each integration point the trial stress
// S = C·E + S0 decides the state:
//   taut      minor principal stress > 0: S and C unchanged;
//   wrinkled  otherwise, if a uniaxial tension field exists: the strain is
//             split into an elastic part and a wrinkling strain w·(m⊗m) across
//             the wrinkles, with (w, θ) such that the stress is uniaxial along
//             n(θ) (S_mm = S_nm = 0); tension along n > 0;
//   slack     no such tension (for an unprestressed isotropic sheet: major
//             principal strain <= 0): no stress, no stiffness.
// The consistent tangent of the wrinkled state follows from the implicit
// function theorem on (w, θ), so Newton keeps its quadratic rate. The same
// code serves isotropic and orthotropic laws (for isotropic the local
// iteration converges at once: n is the principal direction of the trial).
#include <Eigen/Core>

namespace velarium::membrane {

enum class WrinkleState { taut = 0, wrinkled = 1, slack = 2 };

struct StressPoint {
  Eigen::Vector3d S;  // PK2 [S11, S22, S12], Pa
  Eigen::Matrix3d C;  // dS/dE with E = [E11, E22, 2E12]
  WrinkleState state = WrinkleState::taut;
};

// E Green–Lagrange strain (Voigt, engineering shear), C elastic law, S0
// prestress. `residual` blends that fraction of the elastic trial back into
// wrinkled and slack points, S = (1−η)·S_tf + η·S_trial (and so C): without it
// a fully wrinkled region is a mechanism and a static tangent is singular.
StressPoint tensionField(const Eigen::Vector3d& E, const Eigen::Matrix3d& C,
                         const Eigen::Vector3d& S0, double residual = 0);

}  // namespace velarium::membrane
