#pragma once
// The one place where SI values become lattice units and back. Lattice units:
// dx = dt = 1, reference density 1, c_s^2 = 1/3.
#include <optional>
#include <string>

namespace velarium::lbm {

struct UnitsInput {
  double dx = 0;                 // m
  double referenceVelocity = 0;  // m/s, the largest velocity expected
  double viscosity = 0;          // m^2/s, kinematic
  double density = 1.2;          // kg/m^3
  std::optional<double> dt;      // s; or
  std::optional<double> mach;    // lattice Mach number of referenceVelocity
};

class Units {
 public:
  static constexpr double kMaxMach = 0.2;
  static constexpr double kCs = 0.57735026918962576;  // 1/sqrt(3)

  explicit Units(const UnitsInput& in);

  // Empty when fine, else the reason and what to change (key named).
  std::optional<std::string> machProblem() const;
  std::optional<std::string> tauProblem(bool highReynoldsModel) const;

  double dx() const { return dx_; }
  double dt() const { return dt_; }
  double density() const { return rho_; }
  double tau() const { return 3 * nuLattice_ + 0.5; }
  double latticeViscosity() const { return nuLattice_; }
  double mach() const { return uRefLattice_ / kCs; }

  double velocityToLattice(double u) const { return u * dt_ / dx_; }
  double velocityToSI(double u) const { return u * dx_ / dt_; }
  // Gauge pressure p - p_ref in Pa from lattice density, and back.
  double pressureToSI(double rhoLattice) const { return (rhoLattice - 1) / 3 * rho_ * dx_ * dx_ / (dt_ * dt_); }
  double pressureToLatticeDensity(double p) const { return 1 + 3 * p * dt_ * dt_ / (rho_ * dx_ * dx_); }
  // Force per unit volume N/m^3 -> lattice force density.
  double forceDensityToLattice(double f) const { return f * dt_ * dt_ / (rho_ * dx_); }
  // Force N (a sum of lattice force densities over cells) in SI.
  double forceToSI(double fLattice) const { return fLattice * rho_ * dx_ * dx_ * dx_ * dx_ / (dt_ * dt_); }
  long stepsFor(double seconds) const;

 private:
  double dx_, dt_, rho_, nuLattice_, uRefLattice_;
};

}  // namespace velarium::lbm
