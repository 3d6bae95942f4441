#pragma once
// An integration point of a surface element: parent-domain weight, shape
// function values and their derivatives by the parent coordinates (ξ, η).
#include <Eigen/Core>

namespace velarium::membrane {

template <int N>
struct ShapePoint {
  double weight = 0;
  Eigen::Matrix<double, N, 1> value;
  Eigen::Matrix<double, N, 2> dN;
};

}  // namespace velarium::membrane
