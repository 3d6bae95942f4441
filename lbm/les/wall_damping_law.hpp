#pragma once
// Wall damping of the Smagorinsky length, two laws:
// - the mixing-length blend of atmospheric LES (Mason & Thomson 1992,
//   J. Fluid Mech. 242, 51-78),
//     1/l^n = 1/(C_s dx)^n + 1/(kappa (d + z0))^n,
//   d the distance of the cell centre from the nearest wall, z0 that wall's
//   roughness length (0 for smooth walls and obstacles), kappa = 0.41. Near
//   a wall l -> kappa (d + z0), the log-law mixing length; far from it
//   l -> C_s dx. For coarse LES over rough ground, where no friction
//   velocity is needed.
// - Van Driest's damping (Van Driest 1956, J. Aeronaut. Sci. 23, 1007-1011),
//     l = C_s dx (1 - exp(-y+/A+)),  y+ = d u_tau / nu,  A+ = 26,
//   for wall-resolved LES (first cell at y+ of a few). u_tau is the case's:
//   at the Reynolds numbers of wind on buildings (1e6-1e7) the first cell
//   sits at y+ ~ 1e3-1e4, where the factor is 1 and it damps nothing.
// WALE is not offered: it needs the velocity gradient, of which the
// kernel's local non-equilibrium stress gives only the symmetric part.
#include <cmath>

namespace velarium::lbm {

struct LesWallDamping {
  enum class Law { None, MasonThomson, VanDriest };
  Law law = Law::None;          // None: plain Smagorinsky
  double exponent = 2;          // n of the Mason-Thomson blend
  double frictionVelocity = 0;  // u_tau of Van Driest's y+ (m/s)
  double aPlus = 26;            // A+ of Van Driest
  bool enabled() const { return law != Law::None; }
};

// (l / (C_s dx))^2, the factor the kernel applies to C_s^2 (so nu_t = l^2 |S|):
// smagorinskyLength = C_s dx, wallLength = kappa (d + z0), same unit.
inline double masonThomsonScale(double smagorinskyLength, double wallLength, double exponent) {
  if (!(smagorinskyLength > 0)) return 1;
  if (!(wallLength > 0)) return 0;
  const double r = std::pow(smagorinskyLength / wallLength, exponent);
  return std::pow(1 + r, -2 / exponent);
}

// (l / (C_s dx))^2 of Van Driest's damping at y+ (wall units), A+ its constant.
inline double vanDriestScale(double yPlus, double aPlus) {
  const double f = -std::expm1(-yPlus / aPlus);  // 1 - exp(-y+/A+), accurate at small y+
  return f * f;
}

}  // namespace velarium::lbm
