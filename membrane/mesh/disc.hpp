#pragma once
// Circular disc in the plane z = centre.z, meshed in concentric rings: ring k
// (k = 1..rings) has 6k nodes at radius k·R/rings, which gives the hexagonal
// pattern of near-equilateral triangles (the Hencky membrane test needs
// elements of uniform quality, without the degenerate wedges of a polar grid).
//
// Sets: node sets "boundary" (outer ring, counter-clockwise) and "centre";
// line set "boundary" (the outer ring as lines, for an edge cable or ring).
// Normals point to +z. The mesh area is that of the inscribed N-gon,
// N = 6·rings: (N/2)·R²·sin(2π/N) → πR² as O(1/N²).
#include "membrane/mesh/mesh.hpp"

namespace velarium::membrane {

struct DiscOptions {
  double radius = 1.0;  // m
  int rings = 4;        // node rings outside the centre node
  Eigen::Vector3d centre = Eigen::Vector3d::Zero();
};

Mesh disc(const DiscOptions& options);

}  // namespace velarium::membrane
