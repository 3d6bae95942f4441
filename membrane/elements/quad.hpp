#pragma once
// 4-node bilinear quadrilateral on the parent square [-1,1]². The 2×2 Gauss
// rule is exact for the mass and the follower pressure and gives the full
// rank stiffness (no hourglass modes once the membrane is stressed).
#include "membrane/elements/shape.hpp"

#include <array>
#include <cmath>

namespace velarium::membrane {

struct Quad {
  static constexpr int points = 4;  // stiffness integration points
  static constexpr int nodes = 4;
  static constexpr const char* name = "quad";
  static ShapePoint<4> at(double xi, double eta, double weight) {
    ShapePoint<4> p;
    p.weight = weight;
    p.value << (1 - xi) * (1 - eta) / 4, (1 + xi) * (1 - eta) / 4, (1 + xi) * (1 + eta) / 4,
        (1 - xi) * (1 + eta) / 4;
    p.dN << -(1 - eta) / 4, -(1 - xi) / 4,  //
        (1 - eta) / 4, -(1 + xi) / 4,       //
        (1 + eta) / 4, (1 + xi) / 4,        //
        -(1 + eta) / 4, (1 - xi) / 4;
    return p;
  }
  static const std::array<ShapePoint<4>, 4>& stiffnessPoints() {
    static const double g = 1 / std::sqrt(3.0);
    static const std::array<ShapePoint<4>, 4> p{at(-g, -g, 1), at(g, -g, 1), at(g, g, 1),
                                                at(-g, g, 1)};
    return p;
  }
  static const std::array<ShapePoint<4>, 4>& massPoints() { return stiffnessPoints(); }
};

}  // namespace velarium::membrane
