#pragma once
// The prescribed surface stress of form finding and the stress the Updated
// Reference Strategy (URS) actually applies for a homotopy parameter λ.
//
// URS (Bletzinger & Ramm 1999; Wüchner & Bletzinger 2005) blends the
// ill-posed equilibrium of the prescribed Cauchy stress σ on the unknown
// surface with the same stress taken as a constant PK2 stress on the
// reference (the previous iterate):
//     S(C) = λ · J F⁻¹ σ F⁻ᵀ + (1 − λ) · σ,        J = √det C.
// With σ given in a frame convected with the surface (its first axis the
// push-forward of the reference warp direction) and C = UᵀU (Cholesky, U
// upper triangular), F⁻¹[a1 a2] = U⁻¹, so the first term is J U⁻¹ Σ U⁻ᵀ: a
// function of C alone. At convergence F = I and S = Σ for every λ, so the
// result is the true equilibrium shape whatever λ.
#include <Eigen/Core>

namespace velarium::membrane {

// Surface (thickness-integrated) Cauchy stress in N/m, components in the
// local frame t1 = warp direction projected onto the surface, t2 = n × t1.
struct SurfaceStress {
  double n11 = 1.0;
  double n22 = 1.0;
  double n12 = 0.0;
  Eigen::Vector3d warp = Eigen::Vector3d::UnitX();

  static SurfaceStress isotropic(double n) { return {n, n, 0.0, Eigen::Vector3d::UnitX()}; }
  bool isIsotropic() const { return n11 == n22 && n12 == 0.0; }
  Eigen::Matrix2d matrix() const { return (Eigen::Matrix2d() << n11, n12, n12, n22).finished(); }
};

// URS PK2 stress in Voigt form [S11, S22, S12] for the right Cauchy-Green
// tensor C (2×2, in the reference local frame). If D != nullptr, also
// D = ∂S/∂E with E in Voigt form [E11, E22, 2E12]. Throws std::domain_error
// if C is not positive definite (a folded element).
Eigen::Vector3d ursStress(const Eigen::Matrix2d& C, const Eigen::Matrix2d& sigma, double lambda,
                          Eigen::Matrix3d* D);

}  // namespace velarium::membrane
