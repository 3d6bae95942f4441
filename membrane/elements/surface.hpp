#pragma once
// Total-Lagrangian membrane kernel shared by the triangle and the quad: the
// element type only supplies shape functions and integration points.
//
// Per integration point the reference geometry gives a local orthonormal
// frame (t1 along the warp direction, t2, normal) and the shape-function
// derivatives by the local Cartesian coordinates y; with F = x·∂N/∂y (3×2),
// E = ½(FᵀF − I) and δE = B·δx, so f = ∫ BᵀS h dA and
// K = ∫ (BᵀCB h + geometric term S:∂N⊗∂N h·I) dA.
//
// The reference is whatever X the caller passes: Model keeps one, and URS
// form finding updates it every iteration by calling surfaceReference again.
#include "membrane/elements/quad.hpp"
#include "membrane/elements/section.hpp"
#include "membrane/elements/triangle.hpp"
#include "membrane/material/tension_field.hpp"

#include <Eigen/Core>

#include <array>

namespace velarium::membrane {

template <class Shape>
using NodeMatrix = Eigen::Matrix<double, 3, Shape::nodes>;  // column I = node I position
template <class Shape>
using ElementVector = Eigen::Matrix<double, 3 * Shape::nodes, 1>;  // [x0 y0 z0 x1 ...]
template <class Shape>
using ElementMatrix = Eigen::Matrix<double, 3 * Shape::nodes, 3 * Shape::nodes>;

// Reference data of one integration point.
template <class Shape>
struct ReferencePoint {
  Eigen::Matrix<double, Shape::nodes, 2> dNdy;  // ∂N_I/∂y_α
  double dA = 0;                                // reference area weight (det J · w), m²
  Eigen::Matrix3d frame;                        // columns t1 (warp), t2, normal
};

template <class Shape>
struct SurfaceReference {
  std::array<ReferencePoint<Shape>, Shape::points> points;
  double area = 0;  // m²
};

// Throws std::invalid_argument for a zero-area or folded element; `what`
// names it (e.g. "triangle 12").
template <class Shape>
SurfaceReference<Shape> surfaceReference(const NodeMatrix<Shape>& X, const Eigen::Vector3d& direction,
                                         const char* what = Shape::name, int id = -1);

// Strain state at one point, for stress output and for custom laws.
template <class Shape>
struct SurfaceStrain {
  Eigen::Matrix<double, 3, 2> F;  // ∂x/∂y
  Eigen::Vector3d E;              // [E11, E22, 2E12]
};
template <class Shape>
SurfaceStrain<Shape> surfaceStrain(const ReferencePoint<Shape>& p, const NodeMatrix<Shape>& x);

// Stress at every integration point, the law the kernel evaluates.
StressPoint sectionStress(const MembraneSection& s, const Eigen::Vector3d& E);

// Internal force and (if K != nullptr) tangent at current positions x. If
// states != nullptr, the wrinkling state of each point is written there.
template <class Shape>
void surfaceInternal(const SurfaceReference<Shape>& ref, const NodeMatrix<Shape>& x,
                     const MembraneSection& s, ElementVector<Shape>& f, ElementMatrix<Shape>* K,
                     WrinkleState* states = nullptr);

// Follower pressure p (Pa) along the current normal g1×g2 (counter-clockwise
// node order): f = ∫ p N (g1×g2) dξdη and its derivative dfdx (non-symmetric).
template <class Shape>
void surfacePressure(const NodeMatrix<Shape>& x, double p, ElementVector<Shape>& f,
                     ElementMatrix<Shape>* dfdx);

// ∫ N_I N_J dA over the reference (scalar, per node pair): consistent mass
// and self weight are ρh times it; `lumped` puts each row sum on the diagonal.
template <class Shape>
Eigen::Matrix<double, Shape::nodes, Shape::nodes> surfaceMass(const NodeMatrix<Shape>& X, bool lumped);

}  // namespace velarium::membrane
