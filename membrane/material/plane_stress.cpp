#include "membrane/material/plane_stress.hpp"

#include <stdexcept>
#include <string>

namespace velarium::membrane {

Eigen::Matrix3d isotropicPlaneStress(double E, double nu) {
  if (!(E > 0))
    throw std::invalid_argument("membrane material: Young's modulus must be positive, got E = " +
                                std::to_string(E) + " Pa");
  if (!(nu >= 0 && nu < 0.5))
    throw std::invalid_argument("membrane material: Poisson's ratio must be in [0, 0.5), got nu = " +
                                std::to_string(nu));
  return orthotropicPlaneStress(E, E, nu, E / (2 * (1 + nu)));
}

Eigen::Matrix3d orthotropicPlaneStress(double eWarp, double eFill, double nu12, double G) {
  if (!(eWarp > 0) || !(eFill > 0) || !(G > 0))
    throw std::invalid_argument("membrane material: moduli must be positive, got E_warp = " +
                                std::to_string(eWarp) + " Pa, E_fill = " + std::to_string(eFill) +
                                " Pa, G = " + std::to_string(G) + " Pa");
  const double nu21 = nu12 * eFill / eWarp;
  const double det = 1 - nu12 * nu21;
  if (!(nu12 >= 0) || !(det > 0))
    throw std::invalid_argument("membrane material: nu = " + std::to_string(nu12) +
                                " makes the fabric law indefinite (need 0 <= nu^2 < E_warp/E_fill)");
  Eigen::Matrix3d C = Eigen::Matrix3d::Zero();
  C(0, 0) = eWarp / det;
  C(1, 1) = eFill / det;
  C(0, 1) = C(1, 0) = nu12 * eFill / det;
  C(2, 2) = G;
  return C;
}

}  // namespace velarium::membrane
