#pragma once
// The surface the markers are seeded on, as plain arrays: node positions
// and velocities in lattice units (cell i of the fluid spans [i, i+1) on each
// axis, so its centre is at i + 1/2 and the domain box is [0, N]), triangles
// and quads counter-clockwise seen from the +normal side. ibm knows nothing
// else of the membrane; surface_from_mesh.hpp converts a membrane::Mesh.
#include <array>
#include <vector>

namespace velarium::ibm {

struct Surface {
  std::vector<std::array<double, 3>> nodes;
  std::vector<std::array<double, 3>> velocities;  // per node; empty means at rest
  std::vector<std::array<int, 3>> triangles;
  std::vector<std::array<int, 4>> quads;
  // Element e < triangles.size() is triangle e, otherwise quad e - triangles.size().
  int elements() const { return int(triangles.size() + quads.size()); }
};

}  // namespace velarium::ibm
