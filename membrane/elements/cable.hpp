#pragma once
// 2-node cable/truss, total Lagrangian: Green–Lagrange strain
// E = (l² − L²)/(2L²), PK2 axial force N = EA·E + N0, so f = N·(x2 − x1)/L
// on node 2 and K = EA/L³·d⊗d + N/L·I (d = x2 − x1) in the ±block pattern.
// A tension-only cable with N <= 0 is slack: no force, no stiffness.
#include "membrane/elements/section.hpp"

#include <Eigen/Core>

namespace velarium::membrane {

using CableVector = Eigen::Matrix<double, 6, 1>;
using CableMatrix = Eigen::Matrix<double, 6, 6>;

// Axial PK2 force (N) at current end positions, reference length L.
double cableForce(const CableSection& s, double L, const Eigen::Vector3d& x1, const Eigen::Vector3d& x2);

void cableInternal(const CableSection& s, double L, const Eigen::Vector3d& x1, const Eigen::Vector3d& x2,
                   CableVector& f, CableMatrix* K);

}  // namespace velarium::membrane
