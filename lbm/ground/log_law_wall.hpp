#pragma once
// Wall function for a rough ground in coarse LES: the face is a free-slip
// plane (no stress from the lattice), and the first fluid layer loses the
// wall shear stress of the log law instead,
//   tau_w = rho u*^2,  u* = kappa |u_t| / ln(z_1 / z0),
// u_t the cell's velocity parallel to the ground, z_1 = dx/2 the height of
// its centre above the halfway wall plane, z0 the roughness length
// (the shear-stress wall model of Schumann 1975, J. Comput. Phys. 18,
// 376-404, with the rough-wall log law; kappa = 0.41). The stress is a
// momentum sink of tau_w / dz on the cell, applied by shifting the
// equilibrium part of its populations (the exact-difference forcing of
// Kupershtokh 2004): f_i += f_i^eq(rho, u - du) - f_i^eq(rho, u).
//
// Applied in steps that read the natural slots (even time), for the two
// steps since the last time, to the chunk of cells the kernel has just
// loaded, before it collides them (Fluid::StepHooks::beforeNaturalChunk), so
// the layer's lines are fetched once.
#include "lbm/cell_populations.hpp"
#include "lbm/fluid.hpp"
#include "lbm/for_each_fluid_cell.hpp"
#include "lbm/lattice.hpp"
#include "lbm/chunk_ranges.hpp"

#include <algorithm>
#include <array>
#include <cmath>
#include <cstdint>
#include <vector>

namespace velarium::lbm {

inline constexpr double kKarman = 0.41;

template <class L, class Real>
class LogLawWall {
 public:
  LogLawWall() = default;
  // face: 0..5 (the ground, its cells beyond must be slip); z0Cells: the
  // roughness length in cells (0 < z0 < 1/2).
  // Marks the layer's chunks in the fluid (Fluid::hookChunk).
  LogLawWall(Fluid<L, Real>& fluid, int face, double z0Cells);

  bool empty() const { return cells_.empty(); }
  std::size_t size() const { return cells_.size(); }
  // The layer's cells of one chunk of local block lb, f as the kernel holds
  // it (Fluid::ChunkHook); from the chunk hook of an even step.
  void applyChunk(int lb, std::size_t chunk, Real* f) const;
  // The same on the cells of plane z in memory, between steps (natural slots).
  void applyPlane(Fluid<L, Real>& fluid, int lb, int z) const;

 private:
  struct Cell {
    std::int32_t block;
    std::int32_t lane;  // in its chunk
    std::int64_t index;
  };
  std::vector<Cell> cells_;
  ChunkLayout layout_;
  ChunkRanges chunks_;
  int axis_ = 2;
  double logRatio_ = 1;  // ln(z_1 / z0)
};

template <class L, class Real>
LogLawWall<L, Real>::LogLawWall(Fluid<L, Real>& fluid, int face, double z0Cells)
    : layout_(fluid.chunkLayout()), axis_(face / 2), logRatio_(std::log(0.5 / z0Cells)) {
  const auto& s = fluid.shape();
  const auto global = fluid.domain().cells();
  const int side = face % 2 ? 1 : -1;
  const int c[3] = {axis_ == 0 ? side : 0, axis_ == 1 ? side : 0, axis_ == 2 ? side : 0};
  for (std::size_t lb = 0; lb < fluid.blocks().size(); ++lb) {
    const auto& b = fluid.blocks()[lb];
    forEachFluidCell(b, s, [&](std::ptrdiff_t idx, const std::array<long, 3>& g) {
      if (g[axis_] != (face % 2 ? global[axis_] - 1 : 0)) return;
      if (!isSlip(b.type[idx + s.offset(c[0], c[1], c[2])])) return;
      cells_.push_back({std::int32_t(lb), layout_.laneOf(idx), idx});
    });
  }
  chunks_ = ChunkRanges(layout_, fluid.blocks().size(), cells_.size(), [&](std::size_t k) { return cells_[k].block; },
                        [&](std::size_t k) { return cells_[k].index; });
  for (const Cell& c : cells_) fluid.hookChunk(c.block, layout_.chunkOf(c.index));
}

template <class L, class Real>
void LogLawWall<L, Real>::applyChunk(int lb, std::size_t chunk, Real* f) const {
  const std::size_t first = chunks_.begin(lb, chunk), last = chunks_.end(lb, chunk);
  if (first == last) return;
  constexpr std::size_t W = simdLanes<Real>();
  const double k2 = (kKarman / logRatio_) * (kKarman / logRatio_);
  for (std::size_t k = first; k < last; ++k) {
    Real* cell = f + cells_[k].lane;
    const CellMoment m = cellMoment<L, Real>(cell, W);
    const double rho = m.rho;
    double u[3] = {m.j[0] / rho, m.j[1] / rho, m.j[2] / rho};
    double ut[3] = {u[0], u[1], u[2]};
    ut[axis_] = 0;
    const double speed = std::sqrt(ut[0] * ut[0] + ut[1] * ut[1] + ut[2] * ut[2]);
    if (!(speed > 0)) continue;
    // Two steps of tau_w / (rho dz) = u*^2 against u_t, never reversing it.
    const double du = std::min(speed, 2 * k2 * speed * speed);
    double un[3];
    for (int a = 0; a < 3; ++a) un[a] = u[a] - du * ut[a] / speed;
    shiftEquilibrium<L, Real>(cell, W, rho, u, un);
  }
}

template <class L, class Real>
void LogLawWall<L, Real>::applyPlane(Fluid<L, Real>& fluid, int lb, int z) const {
  onPlaneChunksInMemory<L::Q>(fluid.blocks()[std::size_t(lb)], fluid.shape(), layout_, chunks_, lb, z,
                              [&](std::size_t c, Real* f) { applyChunk(lb, c, f); });
}

}  // namespace velarium::lbm
