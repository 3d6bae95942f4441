#pragma once
// The stress-only membrane element of URS form finding: internal force and
// tangent of the prescribed surface stress for a given reference (the
// previous iterate) and homotopy parameter λ. Total Lagrangian on that
// reference: F = x·∂N/∂y, C = FᵀF, S = ursStress(C), f_I = ∫ F S ∂N_I/∂y dA.
//
// It has no material: form finding asks for the shape that carries the
// prescribed stress, not for a deformation, so this kernel is kept apart from
// the elastic elements in membrane/elements.
#include <Eigen/Core>

#include <array>

namespace velarium::membrane {

// Linear triangle, one point; bilinear quad, 2 × 2 Gauss points.
struct UrsTriangle {
  static constexpr int nodes = 3;
  static constexpr int points = 1;
  static constexpr const char* name = "triangle";
};
struct UrsQuad {
  static constexpr int nodes = 4;
  static constexpr int points = 4;
  static constexpr const char* name = "quad";
};

template <class Shape>
using UrsNodes = Eigen::Matrix<double, 3, Shape::nodes>;  // column I: node I
template <class Shape>
using UrsVector = Eigen::Matrix<double, 3 * Shape::nodes, 1>;
template <class Shape>
using UrsMatrix = Eigen::Matrix<double, 3 * Shape::nodes, 3 * Shape::nodes>;

template <class Shape>
struct UrsPoint {
  Eigen::Matrix<double, Shape::nodes, 2> dNdy;  // by local Cartesian y (t1, t2)
  double dA = 0;                                // reference area weight, m²
  Eigen::Matrix3d frame;                        // columns t1 (warp), t2, normal
};

template <class Shape>
struct UrsReference {
  std::array<UrsPoint<Shape>, Shape::points> points;
  double area = 0;
};

// Reference geometry at positions X; the warp direction is projected onto the
// surface (if it is normal to it, the first element edge is used instead).
// Throws std::domain_error for a zero-area or folded element.
template <class Shape>
UrsReference<Shape> ursReference(const UrsNodes<Shape>& X, const Eigen::Vector3d& warp);

// Internal force f and, if K != nullptr, its tangent ∂f/∂x (symmetric for
// λ = 0 or isotropic stress) at current positions x. sigma: surface stress
// in N/m in the reference local frame.
template <class Shape>
void ursInternal(const UrsReference<Shape>& ref, const UrsNodes<Shape>& x, const Eigen::Matrix2d& sigma,
                 double lambda, UrsVector<Shape>& f, UrsMatrix<Shape>* K);

}  // namespace velarium::membrane
