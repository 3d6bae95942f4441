#pragma once
// Stress output per integration point of the surface elements (triangles
// first, 1 point each, then quads, 4 each): PK2 in the local frame, the
// Cauchy principal stresses of the current configuration and the wrinkling
// state; and the cable forces. What HDF5 output and the checks read.
#include "membrane/material/tension_field.hpp"
#include "membrane/model/model.hpp"

#include <Eigen/Core>

#include <vector>

namespace velarium::membrane {

struct PointStress {
  Eigen::Vector3d pk2;        // [S11, S22, S12] in the local (warp) frame, Pa
  Eigen::Vector2d principal;  // Cauchy principal stresses σ1 >= σ2, Pa
  Eigen::Vector3d direction;  // current direction of σ1 (unit)
  WrinkleState state = WrinkleState::taut;
  int element = 0;            // surface element index (triangles, then quads)
};

std::vector<PointStress> surfaceStresses(const Model& model, const Eigen::VectorXd& u);

// Axial force of each cable in the current configuration (Cauchy: the PK2
// force times the stretch l/L), N; 0 for a slack cable.
std::vector<double> cableForces(const Model& model, const Eigen::VectorXd& u);

}  // namespace velarium::membrane
