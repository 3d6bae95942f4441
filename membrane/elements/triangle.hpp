#pragma once
// 3-node triangle: linear shape functions on the parent triangle
// (0,0),(1,0),(0,1). Strain is constant, so one point integrates the
// stiffness and pressure exactly; the mass N_I·N_J needs the 3-point rule.
#include "membrane/elements/shape.hpp"

#include <array>

namespace velarium::membrane {

struct Triangle {
  static constexpr int points = 1;  // stiffness integration points
  static constexpr int nodes = 3;
  static constexpr const char* name = "triangle";
  static ShapePoint<3> at(double xi, double eta, double weight) {
    ShapePoint<3> p;
    p.weight = weight;
    p.value << 1 - xi - eta, xi, eta;
    p.dN << -1, -1, 1, 0, 0, 1;
    return p;
  }
  static const std::array<ShapePoint<3>, 1>& stiffnessPoints() {
    static const std::array<ShapePoint<3>, 1> p{at(1.0 / 3, 1.0 / 3, 0.5)};
    return p;
  }
  static const std::array<ShapePoint<3>, 3>& massPoints() {
    static const std::array<ShapePoint<3>, 3> p{at(1.0 / 6, 1.0 / 6, 1.0 / 6),
                                                at(2.0 / 3, 1.0 / 6, 1.0 / 6),
                                                at(1.0 / 6, 2.0 / 3, 1.0 / 6)};
    return p;
  }
};

}  // namespace velarium::membrane
