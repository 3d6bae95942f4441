#pragma once
// A planform polygon meshed in 2D by CGAL (constrained Delaunay triangulation
// with Delaunay refinement: no edge longer than `edgeLength`, angles above
// about 20.6°) and lifted to 3D by z = height(x, y). For roofs whose plan is
// known but whose shape will come from form finding, the height is only a
// start; for measured shapes it is the geometry.
//
// Sets like the four-point sail: node sets "corner_k" (polygon vertex k,
// k = 1..n), "edge_k" (nodes from corner k to corner k+1, in order) and
// "boundary"; line sets "edge_k" and "edge_cable". Triangles are
// counter-clockwise in the plan view, so normals point up (+z).
#include "membrane/mesh/mesh.hpp"

#include <Eigen/Core>
#include <functional>
#include <vector>

namespace velarium::membrane {

struct PlanformOptions {
  std::vector<Eigen::Vector2d> polygon;  // m, simple polygon, either orientation
  double edgeLength = 0.1;               // m, upper bound on element edge length
  std::function<double(double x, double y)> height;  // m; empty: z = 0
};

Mesh planform(const PlanformOptions& options);

}  // namespace velarium::membrane
