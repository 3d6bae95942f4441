#include "membrane/formfinding/urs_cable.hpp"

#include <stdexcept>

namespace velarium::membrane {

void ursCable(const Eigen::Vector3d& X1, const Eigen::Vector3d& X2, const Eigen::Vector3d& x1,
              const Eigen::Vector3d& x2, double force, double lambda, UrsCableVector& f, UrsCableMatrix* K) {
  const double L = (X2 - X1).norm();
  const Eigen::Vector3d d = x2 - x1;
  const double l = d.norm();
  if (!(L > 0) || !(l > 0)) throw std::domain_error("zero-length cable");
  const double k = lambda * force / l + (1 - lambda) * force / L;
  f.head<3>() = -k * d;
  f.tail<3>() = k * d;
  if (!K) return;
  const Eigen::Vector3d e = d / l;
  // λN/l (I − e eᵀ): the true force only turns with the cable; (1−λ)N/L I.
  const Eigen::Matrix3d k11 = k * Eigen::Matrix3d::Identity() - lambda * force / l * (e * e.transpose());
  K->topLeftCorner<3, 3>() = k11;
  K->bottomRightCorner<3, 3>() = k11;
  K->topRightCorner<3, 3>() = -k11;
  K->bottomLeftCorner<3, 3>() = -k11;
}

}  // namespace velarium::membrane
