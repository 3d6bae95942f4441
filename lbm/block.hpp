#pragma once
// One fluid block's storage: Q population arrays (structure of arrays), the
// cell types, and the optional force and boundary-value fields that only
// blocks touched by the immersed boundary or a boundary condition allocate.
#include "lbm/aligned_buffer.hpp"
#include "lbm/block_shape.hpp"
#include "lbm/cell_type.hpp"

#include <array>
#include <cstdint>
#include <vector>

namespace velarium::lbm {

// Links of cells on the vector path (chunks of fluid cells) to non-fluid
// neighbours: the rule of the neighbour's type is applied by the passes
// around the odd kernel (see kernel/boundary_links.hpp). One entry is a run
// of `length` links of consecutive cells x, x + 1, ... with the same
// direction and rule (a row along a side, top or ground face), so those
// passes run as vector loops; pressure links stay one per entry, in cell
// order (their rule needs each cell's velocity once).
struct EdgeLink {
  std::int64_t cell;   // x of the first link
  std::int64_t far;    // x + c_dir, not fluid
  std::uint8_t dir;
  std::uint8_t type;     // CellType of far (the same for the whole run)
  std::uint8_t paired;   // slip rule: bit 0 the fill's mirror partner, bit 1 the redirect's, is of that type;
                         // bit 2, bit 3: it is a velocity cell (an inlet edge: bounce back with its velocity)
  std::uint16_t length;  // links in the run
};

template <class Real>
struct Block {
  int globalId = -1;
  std::array<int, 3> coord{0, 0, 0};
  AlignedBuffer<Real> f;               // Q arrays of shape.cells, deviations f_i - w_i
  AlignedBuffer<std::uint8_t> type;    // CellType per cell, ghosts included
  AlignedBuffer<Real> force;           // Fx, Fy, Fz arrays (lattice units) or empty
  AlignedBuffer<Real> boundary;        // ux, uy, uz, rho arrays or empty (see kernel)
  AlignedBuffer<Real> lesScale;        // wall-damped LES: (l / C_s dx)^2 per cell, or empty (undamped)
  // Per SIMD chunk of each interior row (y,z): 1 all its cells fluid, 2 some
  // (both on the vector path, 2 storing only its fluid lanes), 0 none.
  std::vector<std::uint8_t> bulkChunk;
  std::vector<std::uint8_t> hookedChunk;  // per chunk (ChunkLayout, last one of a row may be short): a pass
                                          // changes it in the even step (Fluid::hookChunk), or empty
  std::vector<EdgeLink> edgeLinks;     // links of vector-path cells to non-fluid cells, plane by plane
  std::vector<std::size_t> edgeLinkPlane;  // edgeLinks of plane z: [edgeLinkPlane[z - 1], edgeLinkPlane[z])
  std::vector<std::int64_t> boundaryCells;  // cells of type Velocity or Pressure (their values are refreshed)

  Real* pop(int i, std::size_t cells) { return f.data() + std::size_t(i) * cells; }
  const Real* pop(int i, std::size_t cells) const { return f.data() + std::size_t(i) * cells; }
};

}  // namespace velarium::lbm
