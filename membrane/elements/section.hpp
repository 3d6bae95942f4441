#pragma once
// What a membrane or cable element is made of. Plain data; Model checks it.
#include <Eigen/Core>

namespace velarium::membrane {

struct MembraneSection {
  Eigen::Matrix3d C = Eigen::Matrix3d::Zero();  // plane-stress law (material/plane_stress.hpp), Pa
  double thickness = 0;                         // m
  double density = 0;                           // kg/m³
  // Prestress [σ11, σ22, σ12] in Pa in the local frame: the Cauchy stress of
  // the (form-found) reference state. There F = I, so it is added to PK2 as is.
  Eigen::Vector3d prestress = Eigen::Vector3d::Zero();
  // Local axis 1 (warp) is this direction projected onto the element's
  // tangent plane; where it is (nearly) normal to the element, the first
  // edge direction G1 is used instead.
  Eigen::Vector3d direction = Eigen::Vector3d::UnitX();
  bool wrinkling = false;  // tension-field model (material/tension_field.hpp)
  // Fraction of the elastic law kept at wrinkled/slack points so that a
  // static tangent stays regular; that fraction of compression is carried.
  double wrinklingResidual = 1e-6;
};

struct CableSection {
  double EA = 0;              // axial stiffness, N
  double prestress = 0;       // axial force in the reference state, N
  double massPerLength = 0;   // kg/m of reference length
  bool tensionOnly = true;    // cables go slack; struts and masts set false
};

}  // namespace velarium::membrane
