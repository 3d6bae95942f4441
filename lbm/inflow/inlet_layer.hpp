#pragma once
// The inlet velocity imposed on the first fluid layer behind a velocity
// face, by replacing the equilibrium part of its populations and keeping
// their non-equilibrium part (the non-equilibrium idea of Guo, Zheng & Shi
// 2002, Chinese Physics 11(4), 366-374, applied at the first fluid node):
//   f_i <- f_i + f_i^eq(rho, u_inlet) - f_i^eq(rho, u),  rho, u of the cell.
// The density floats (mass is not imposed), the stress is kept.
//
// Why: the link-wise velocity inlet (bounce-back with the wall velocity,
// kernel/stream_collide.hpp) takes the velocity of each link's source ghost
// cell, so a diagonal link carries its transverse neighbour's value: the
// face acts as a 1/3 + (cos k_y + cos k_z)/3 filter on what enters, and
// synthetic turbulence lost 16 % of sigma_u in the first cell (measured,
// lbm/README.md). This pass restores the prescribed value cell by cell.
//
// Applied in steps that read the natural slots (even time), to the chunk
// of cells the kernel has just loaded, before it collides them
// (Fluid::StepHooks::beforeNaturalChunk), so the pass costs no memory
// traffic of its own. (As a pass after the step it cost 3.6 % of the wind
// tunnel's time for its one cell per x row, 19 lines each; as a pass over
// each plane just before the kernel, it and the sponge took 5.7 %, now 2.7 %,
// lbm/README.md.) The target is the value the fluid stored for the velocity
// cell across the face in this step (profile, gust and turbulence already
// evaluated by refreshBoundaries at its start), so the pass costs one read
// of it per cell. Between steps the layer therefore shows the state before
// its shift.
// (The frozen field reaches the cell centre half a cell later; delaying the
// target by that, through the boundary-value function, cost 6-8 % of the
// wind tunnel's time and gave no better statistics: sigma_u oscillates by
// about +-5 % over the first six cells either way, lbm/validation/README.md.)
#include "lbm/cell_populations.hpp"
#include "lbm/fluid.hpp"
#include "lbm/for_each_fluid_cell.hpp"
#include "lbm/lattice.hpp"
#include "lbm/chunk_ranges.hpp"

#include <array>
#include <cmath>
#include <cstdint>
#include <vector>

namespace velarium::lbm {

template <class L, class Real>
class InletLayer {
 public:
  // faces: 0..5, velocity faces whose first fluid layer takes the value;
  // marks the layer's chunks in the fluid (Fluid::hookChunk).
  InletLayer(Fluid<L, Real>& fluid, const std::vector<int>& faces);

  bool empty() const { return cells_.empty(); }
  std::size_t size() const { return cells_.size(); }
  // The layer's cells of one chunk of local block lb, f as the kernel holds
  // it (Fluid::ChunkHook); from the chunk hook of an even step.
  void applyChunk(const Fluid<L, Real>& fluid, int lb, std::size_t chunk, Real* f) const;
  // The same on the cells of plane z in memory, between steps (natural slots).
  void applyPlane(Fluid<L, Real>& fluid, int lb, int z) const;

 private:
  struct Cell {
    std::int32_t block;
    std::int32_t lane;   // in its chunk
    std::int64_t index;
    std::int64_t ghost;  // the velocity cell across the face, same block
  };
  std::vector<Cell> cells_;
  ChunkLayout layout_;
  ChunkRanges chunks_;
};

template <class L, class Real>
InletLayer<L, Real>::InletLayer(Fluid<L, Real>& fluid, const std::vector<int>& faces) : layout_(fluid.chunkLayout()) {
  const auto& s = fluid.shape();
  const auto global = fluid.domain().cells();
  for (std::size_t lb = 0; lb < fluid.blocks().size(); ++lb) {
    const auto& b = fluid.blocks()[lb];
    forEachFluidCell(b, s, [&](std::ptrdiff_t idx, const std::array<long, 3>& g) {
      for (int face : faces) {
        const int a = face / 2, side = face % 2 ? 1 : -1;
        if (g[a] != (face % 2 ? global[a] - 1 : 0)) continue;
        const int c[3] = {a == 0 ? side : 0, a == 1 ? side : 0, a == 2 ? side : 0};
        const std::ptrdiff_t ghost = idx + s.offset(c[0], c[1], c[2]);
        if (CellType(b.type[ghost]) != CellType::Velocity || b.boundary.empty()) continue;
        cells_.push_back({std::int32_t(lb), layout_.laneOf(idx), idx, ghost});
        break;
      }
    });
  }
  chunks_ = ChunkRanges(layout_, fluid.blocks().size(), cells_.size(), [&](std::size_t k) { return cells_[k].block; },
                        [&](std::size_t k) { return cells_[k].index; });
  for (const Cell& c : cells_) fluid.hookChunk(c.block, layout_.chunkOf(c.index));
}

template <class L, class Real>
void InletLayer<L, Real>::applyChunk(const Fluid<L, Real>& fluid, int lb, std::size_t chunk, Real* f) const {
  const std::size_t first = chunks_.begin(lb, chunk), last = chunks_.end(lb, chunk);
  if (first == last) return;
  constexpr std::size_t W = simdLanes<Real>();
  const std::size_t n = fluid.shape().cells;
  const Real* boundary = fluid.blocks()[std::size_t(lb)].boundary.data();
  // The targets sit on three lines per cell that nothing else of the even
  // step reads: those of the cell a few chunks on are fetched ahead.
  constexpr std::size_t ahead = 4;
  if (last + ahead < cells_.size() && cells_[last + ahead].block == lb) {
    const Real* next = boundary + cells_[last + ahead].ghost;
    for (int a = 0; a < 3; ++a) __builtin_prefetch(next + std::size_t(a) * n, 0);
  }
  for (std::size_t k = first; k < last; ++k) {
    const Cell& c = cells_[k];
    const Real* bnd = boundary + c.ghost;
    const double ub[3] = {double(bnd[0]), double(bnd[n]), double(bnd[2 * n])};
    Real* cell = f + c.lane;
    const CellMoment m = cellMoment<L, Real>(cell, W);
    const double u[3] = {m.j[0] / m.rho, m.j[1] / m.rho, m.j[2] / m.rho};
    shiftEquilibrium<L, Real>(cell, W, m.rho, u, ub);
  }
}

template <class L, class Real>
void InletLayer<L, Real>::applyPlane(Fluid<L, Real>& fluid, int lb, int z) const {
  onPlaneChunksInMemory<L::Q>(fluid.blocks()[std::size_t(lb)], fluid.shape(), layout_, chunks_, lb, z,
                              [&](std::size_t c, Real* f) { applyChunk(fluid, lb, c, f); });
}

}  // namespace velarium::lbm
