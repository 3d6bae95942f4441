#pragma once
// Surface of revolution between two coaxial rings (axis = z through `axis`):
// a cylinder, a cone frustum or a flat annulus. With equal radii at z = ±H it
// is the initial shape for the catenoid form finding.
//
// Node sets "ring_bottom", "ring_top" (in increasing angle), "boundary"; line
// sets "ring_bottom", "ring_top" (for ring cables). Normals are
// ∂x/∂θ × ∂x/∂s with s running bottom → top: outward on a cylinder.
#include "membrane/mesh/mesh.hpp"
#include "membrane/mesh/structured_grid.hpp"

namespace velarium::membrane {

struct Ring {
  double radius = 1.0;  // m
  double z = 0.0;       // m, height above axis point
};

struct AnnulusOptions {
  Ring bottom{1.0, -0.5};
  Ring top{1.0, 0.5};
  int around = 32;  // cells around the circumference
  int along = 8;    // cells from bottom to top
  CellShape shape = CellShape::triangles;
  // Stagger alternate rows by half a cell: near-equilateral triangles instead
  // of right ones (only for triangles).
  bool stagger = true;
  Eigen::Vector3d axis = Eigen::Vector3d::Zero();
};

Mesh annulus(const AnnulusOptions& options);

}  // namespace velarium::membrane
