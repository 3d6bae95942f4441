#pragma once
// A structured nu × nv grid of cells over the unit parameter square, mapped to
// 3D by a user function. The rectangle, the four-point sail and the annulus
// are all this grid with a different map, so the connectivity and its
// orientation are written once.
#include "membrane/mesh/mesh.hpp"

#include <functional>

namespace velarium::membrane {

enum class CellShape { triangles, quads };

// How each quad cell is split into two triangles.
//  forward:     along (i,j)-(i+1,j+1)
//  backward:    along (i+1,j)-(i,j+1)
//  alternating: forward and backward in a checkerboard, which removes the
//               directional bias of a one-way split (a sheet in shear or a
//               hypar would otherwise respond differently to ±45° loads)
enum class Diagonal { forward, backward, alternating };

struct GridOptions {
  int nu = 1;  // cells along u
  int nv = 1;  // cells along v
  CellShape shape = CellShape::triangles;
  Diagonal diagonal = Diagonal::alternating;
  // Closed in u (a ring): node nu is node 0, no seam.
  bool periodicU = false;
  // Shift every odd row of nodes by half a cell in u. With triangles and
  // periodicU this turns right triangles into near-equilateral ones on a
  // cylinder; the split then follows the short diagonal, `diagonal` is unused.
  bool staggerU = false;
};

// map(u, v) with u, v in [0, 1] gives the node position. The cells are
// counter-clockwise in (u, v), so the element normal is ∂x/∂u × ∂x/∂v.
// Node (i, j) has index j * (nu + (periodicU ? 0 : 1)) + i.
Mesh structuredGrid(const GridOptions& options,
                    const std::function<Eigen::Vector3d(double u, double v)>& map);

// Index of grid node (i, j) as laid out by structuredGrid.
int gridNode(const GridOptions& options, int i, int j);

}  // namespace velarium::membrane
