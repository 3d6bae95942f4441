#pragma once
// Cable of the URS: a prescribed force N (N) along a 2-node line. Like the
// membrane it blends the true force on the current length l with the same
// force taken on the reference length L:
//     f₂ = −f₁ = (λ N / l + (1 − λ) N / L) (x₂ − x₁),
// the second term being the gradient of ½ N (l²/L − L), stable for any
// movement of the ends; at convergence l = L and both are N along the cable.
#include <Eigen/Core>

namespace velarium::membrane {

using UrsCableVector = Eigen::Matrix<double, 6, 1>;
using UrsCableMatrix = Eigen::Matrix<double, 6, 6>;

// Throws std::domain_error for a zero-length cable.
void ursCable(const Eigen::Vector3d& X1, const Eigen::Vector3d& X2, const Eigen::Vector3d& x1,
              const Eigen::Vector3d& x2, double force, double lambda, UrsCableVector& f, UrsCableMatrix* K);

}  // namespace velarium::membrane
