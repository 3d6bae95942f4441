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

template <class Real>
struct Block {
  int globalId = -1;
  std::array<int, 3> coord{0, 0, 0};
  AlignedBuffer<Real> f;               // Q arrays of shape.cells, deviations f_i - w_i
  AlignedBuffer<std::uint8_t> type;    // CellType per cell, ghosts included
  AlignedBuffer<Real> force;           // Fx, Fy, Fz arrays (lattice units) or empty
  AlignedBuffer<Real> boundary;        // ux, uy, uz, rho arrays or empty (see kernel)
  std::vector<std::uint8_t> bulkRow;   // per interior row (y,z): row and its 8 neighbour rows all fluid
  std::vector<std::int64_t> boundaryCells;  // cells of type Velocity or Pressure (their values are refreshed)

  Real* pop(int i, std::size_t cells) { return f.data() + std::size_t(i) * cells; }
  const Real* pop(int i, std::size_t cells) const { return f.data() + std::size_t(i) * cells; }
};

}  // namespace velarium::lbm
