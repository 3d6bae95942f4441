#include "membrane/elements/cable.hpp"

namespace velarium::membrane {

double cableForce(const CableSection& s, double L, const Eigen::Vector3d& x1, const Eigen::Vector3d& x2) {
  const double E = ((x2 - x1).squaredNorm() - L * L) / (2 * L * L);
  const double N = s.EA * E + s.prestress;
  return s.tensionOnly && N <= 0 ? 0.0 : N;
}

void cableInternal(const CableSection& s, double L, const Eigen::Vector3d& x1, const Eigen::Vector3d& x2,
                   CableVector& f, CableMatrix* K) {
  const Eigen::Vector3d d = x2 - x1;
  const double E = (d.squaredNorm() - L * L) / (2 * L * L);
  const double N = s.EA * E + s.prestress;
  f.setZero();
  if (K) K->setZero();
  if (s.tensionOnly && N <= 0) return;
  f.head<3>() = -N / L * d;
  f.tail<3>() = N / L * d;
  if (!K) return;
  const Eigen::Matrix3d k = s.EA / (L * L * L) * d * d.transpose() + N / L * Eigen::Matrix3d::Identity();
  K->topLeftCorner<3, 3>() = k;
  K->bottomRightCorner<3, 3>() = k;
  K->topRightCorner<3, 3>() = -k;
  K->bottomLeftCorner<3, 3>() = -k;
}

}  // namespace velarium::membrane
