#pragma once
// Four-point sail: the hyperbolic paraboloid (bilinear patch) spanned by four
// corner points, given counter-clockwise seen from the +normal side. Its
// edges become line elements for edge cables.
//
// Sets: node sets "corner_1".."corner_4" (the given points), "edge_1".."edge_4"
// (edge k runs from corner k to corner k+1) and "boundary"; line sets
// "edge_1".."edge_4" and "edge_cable" (all four), lines directed along the
// boundary counter-clockwise.
#include "membrane/mesh/mesh.hpp"
#include "membrane/mesh/structured_grid.hpp"

#include <array>

namespace velarium::membrane {

struct SailOptions {
  std::array<Eigen::Vector3d, 4> corners{
      Eigen::Vector3d(0, 0, 0), Eigen::Vector3d(1, 0, 1), Eigen::Vector3d(1, 1, 0),
      Eigen::Vector3d(0, 1, 1)};
  int n12 = 8;  // cells along edge 1 (corner 1 → 2) and edge 3
  int n23 = 8;  // cells along edge 2 (corner 2 → 3) and edge 4
  CellShape shape = CellShape::triangles;
  Diagonal diagonal = Diagonal::alternating;
};

Mesh fourPointSail(const SailOptions& options);

}  // namespace velarium::membrane
