#pragma once
// The kernel supports of a set of points (markers or pressure probes) on the
// fluid cells this rank owns, rebuilt whenever the points move (every step):
// each point's p^3 cells are found directly from its position (no search), so
// binning is linear in the number of points.
//
// A support may span several blocks and ranks. Every slot (cell of a
// support) belongs to exactly one rank, the owner of its block; a rank sees
// only its own fluid cells, so each cell contributes exactly once.
#include "ibm/kernels/kernel.hpp"
#include "lbm/domain.hpp"

#include <array>
#include <cstddef>
#include <cstdint>
#include <vector>

namespace velarium::ibm {

struct Support {
  int slots = 0;  // p^3 cells per point, z slowest, x fastest
  // Per point and slot: kernel weight and index into `cells`, or 0 / -1
  // where the slot is not a fluid cell of this rank.
  std::vector<double> weight;
  std::vector<int> cell;
  // A point is split when fluid-holding blocks of more than one rank meet in
  // its support; its slots are then reduced one by one (see reduction.hpp).
  std::vector<std::uint8_t> split;
  std::vector<int> owner;  // the single rank holding the support when not split (-1: none)
  // Layout of the reduction buffer in units of one value per component:
  // offset[p], with 1 unit for a whole point or `slots` units for a split one.
  std::vector<std::size_t> offset;
  std::size_t units = 0;
  // Distinct local fluid cells touched, in order of first touch.
  struct Cell {
    int localBlock;
    std::ptrdiff_t index;
  };
  std::vector<Cell> cells;

  int points() const { return int(owner.size()); }
};

class SupportBuilder {
 public:
  // types[lb] is the cell-type array of local block lb (Fluid::blocks() order).
  SupportBuilder(const lbm::Domain& domain, Kernel kernel);
  const Kernel& kernel() const { return kernel_; }

  // Supports of `points`; `isFluid(lb, index)` tells fluid cells apart.
  // A point outside the domain box on a non-periodic axis throws
  // std::runtime_error when `strict` (markers: checks.hpp catches this at
  // input), else gets an empty support (pressure probes beyond a wall).
  // The result lives in the builder until the next build (its buffers are
  // reused: fresh per-step allocations cost more than the binning).
  const Support& build(const std::vector<std::array<double, 3>>& points,
                       const std::vector<const std::uint8_t*>& types, bool strict = true);

 private:
  const lbm::Domain& domain_;
  Kernel kernel_;
  std::vector<int> localOf_;                // global block id -> local index or -1
  std::vector<std::vector<int>> cellMap_;   // per local block: cell index -> compact id, -1 if none
  Support support_;
};

}  // namespace velarium::ibm
