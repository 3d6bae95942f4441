#include "membrane/formfinding/surface_stress.hpp"

#include <Eigen/LU>

#include <cmath>
#include <stdexcept>

namespace velarium::membrane {
namespace {

// J U⁻¹ Σ U⁻ᵀ for C = UᵀU: the prescribed Cauchy stress pulled back.
Eigen::Matrix2d pulledBack(const Eigen::Matrix2d& C, const Eigen::Matrix2d& sigma) {
  const double u11sq = C(0, 0);
  const double det = C.determinant();
  if (!(u11sq > 0) || !(det > 0)) throw std::domain_error("folded element (C not positive definite)");
  const double u11 = std::sqrt(u11sq);
  const double u12 = C(0, 1) / u11;
  const double u22 = std::sqrt(det) / u11;  // det C = (u11 u22)²
  Eigen::Matrix2d Uinv;
  Uinv << 1 / u11, -u12 / (u11 * u22), 0, 1 / u22;
  return std::sqrt(det) * Uinv * sigma * Uinv.transpose();
}

Eigen::Vector3d voigt(const Eigen::Matrix2d& S) { return {S(0, 0), S(1, 1), S(0, 1)}; }

}  // namespace

Eigen::Vector3d ursStress(const Eigen::Matrix2d& C, const Eigen::Matrix2d& sigma, double lambda,
                          Eigen::Matrix3d* D) {
  Eigen::Vector3d S = (1 - lambda) * voigt(sigma);
  if (lambda == 0) {
    if (D) D->setZero();  // constant PK2: a linear problem per reference update
    return S;
  }
  S += lambda * voigt(pulledBack(C, sigma));
  if (D) {
    // Central differences of a smooth closed-form 3 → 3 map: with a step of
    // 1e-6 of |C| the truncation (1e-12) and round-off (1e-10) errors stay
    // far below what Newton needs, and the anisotropic case, whose exact
    // derivative runs through the Cholesky factor, needs no separate code.
    const double h = 1e-6 * C.norm();
    for (int k = 0; k < 3; ++k) {
      // dE11 = h ↔ dC11 = 2h; d(2E12) = h ↔ dC12 = dC21 = h.
      Eigen::Matrix2d dC = Eigen::Matrix2d::Zero();
      if (k == 0) dC(0, 0) = 2 * h;
      if (k == 1) dC(1, 1) = 2 * h;
      if (k == 2) dC(0, 1) = dC(1, 0) = h;
      const Eigen::Vector3d plus = voigt(pulledBack(C + dC, sigma));
      const Eigen::Vector3d minus = voigt(pulledBack(C - dC, sigma));
      D->col(k) = lambda * (plus - minus) / (2 * h);
    }
  }
  return S;
}

}  // namespace velarium::membrane
