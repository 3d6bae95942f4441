#pragma once
// Plane-stress St. Venant–Kirchhoff laws as a constant 3×3 matrix C in Voigt
// form: S = C·E with S = [S11, S22, S12] and E = [E11, E22, 2·E12] in the
// element's local frame (axis 1 = warp). The membrane kernels only need C, so
// isotropic and orthotropic fabric share every line of element code.
#include <Eigen/Core>

namespace velarium::membrane {

// Isotropic: E Young's modulus in Pa, nu Poisson's ratio in [0, 0.5).
Eigen::Matrix3d isotropicPlaneStress(double E, double nu);

// Orthotropic fabric: moduli along warp (axis 1) and fill (axis 2) in Pa,
// nuWarpFill the contraction along fill under warp tension (ν12; ν21 follows
// from symmetry, ν21 = ν12·E_fill/E_warp), G the in-plane shear modulus in Pa.
Eigen::Matrix3d orthotropicPlaneStress(double eWarp, double eFill, double nuWarpFill, double G);

}  // namespace velarium::membrane
