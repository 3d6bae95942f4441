#pragma once
// Flat rectangle (or strip) in a plane z = const, structured nx × ny cells.
// Node sets: "edge_xmin", "edge_xmax", "edge_ymin", "edge_ymax", "boundary",
// and the corners "corner_xmin_ymin", "corner_xmax_ymin", "corner_xmax_ymax",
// "corner_xmin_ymax". Normals point to +z.
#include "membrane/mesh/mesh.hpp"
#include "membrane/mesh/structured_grid.hpp"

namespace velarium::membrane {

struct RectangleOptions {
  double lx = 1.0;  // m, along x
  double ly = 1.0;  // m, along y
  int nx = 1;       // cells along x
  int ny = 1;       // cells along y
  CellShape shape = CellShape::triangles;
  Diagonal diagonal = Diagonal::alternating;
  Eigen::Vector3d origin = Eigen::Vector3d::Zero();  // the (xmin, ymin) corner
};

Mesh rectangle(const RectangleOptions& options);

// A strip of length × width with n cells along its length and one across:
// the mesh for cable-like membrane tests and the quasi-2D hanging roof.
Mesh strip(double length, double width, int n, CellShape shape = CellShape::quads);

}  // namespace velarium::membrane
