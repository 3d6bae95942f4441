#include "lbm/units.hpp"

#include <cmath>
#include <cstdio>
#include <stdexcept>

namespace velarium::lbm {

Units::Units(const UnitsInput& in) : dx_(in.dx), rho_(in.density) {
  if (!(in.dx > 0) || !(in.referenceVelocity > 0) || !(in.viscosity > 0) || !(in.density > 0))
    throw std::invalid_argument("Units: dx, reference velocity, viscosity and density must be positive");
  if (in.dt) dt_ = *in.dt;
  else if (in.mach) dt_ = *in.mach * kCs * in.dx / in.referenceVelocity;
  else throw std::invalid_argument("Units: give either dt or a lattice Mach number");
  nuLattice_ = in.viscosity * dt_ / (dx_ * dx_);
  uRefLattice_ = in.referenceVelocity * dt_ / dx_;
}

std::optional<std::string> Units::machProblem() const {
  if (mach() <= kMaxMach) return std::nullopt;
  char buf[256];
  std::snprintf(buf, sizeof buf,
                "gives lattice Mach number %.3g (> %.1f) for the reference velocity: lower dt (or fluid.mach) or "
                "coarsen fluid.dx",
                mach(), kMaxMach);
  return std::string(buf);
}

std::optional<std::string> Units::tauProblem(bool highReynoldsModel) const {
  // BGK/TRT lose stability as tau -> 1/2; the regularized model with LES is
  // built for that limit. Above ~2 the viscous scaling error dominates.
  const double tmin = highReynoldsModel ? 0.5 : 0.5 + 1e-3, tmax = 2.0;
  const double t = tau();
  if (t > tmin && t <= tmax) return std::nullopt;
  char buf[320];
  if (t <= tmin)
    std::snprintf(buf, sizeof buf,
                  "gives relaxation time tau = %.6g (needs > %.4g): refine fluid.dx, raise dt, or use "
                  "fluid.collision: regularized with fluid.les: true",
                  t, tmin);
  else
    std::snprintf(buf, sizeof buf,
                  "gives relaxation time tau = %.4g (> %.1g, inaccurate): lower dt (or fluid.mach) or coarsen fluid.dx",
                  t, tmax);
  return std::string(buf);
}

long Units::stepsFor(double seconds) const { return long(std::llround(seconds / dt_)); }

}  // namespace velarium::lbm
