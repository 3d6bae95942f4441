#pragma once
// An absorbing (sponge) layer in front of an outlet: populations are relaxed
// toward the equilibrium of a target state with a rate that grows from 0 at
// the layer's inner edge to sigma_max at the face, sigma(d) = sigma_max (1 -
// d/thickness)^2 (d: distance from the face). Pressure waves and eddies
// fade before they reach the outlet, so its reflections stay small (the
// "relaxation" absorbing layer, e.g. Xu & Sagaut 2013, J. Comput. Phys. 245,
// 14-42, in its simplest form). Target: the outlet's density and the
// velocity the opposite inlet prescribes at the same transverse position
// (the local velocity when the opposite face is not an inlet).
//
// Applied in every other even step (populations in their natural slots,
// time a multiple of 4) with the rate times 4, to the chunk of cells the
// kernel has just loaded, before it collides them
// (Fluid::StepHooks::beforeNaturalChunk): the layer costs its arithmetic
// only. (As a separate pass after the step it took 3.8 % of the wind
// tunnel's time, mostly waiting for its lines.) Usage per step:
// sponge.prepare(fluid); fluid.step(chunk hook calling sponge.applyChunk).
#include "lbm/fluid.hpp"
#include "lbm/for_each_fluid_cell.hpp"
#include "lbm/lattice.hpp"
#include "lbm/chunk_ranges.hpp"

#include <algorithm>
#include <array>
#include <cmath>
#include <cstdint>
#include <functional>
#include <map>
#include <vector>

namespace velarium::lbm {

struct SpongeFace {
  int face = 1;            // 0..5: x_min, x_max, y_min, ...
  int thickness = 0;       // cells
  double strength = 0.05;  // sigma_max per step (at most 0.25: applied every 4th step)
};

template <class L, class Real>
class SpongeLayer {
 public:
  // inletValue(c, t, u): the inlet velocity for the transverse position of
  // cell c at step t, false when there is no inlet opposite. With
  // uniformAxis (0..2) it depends only on the two other coordinates, so a
  // time-dependent target is evaluated once per transverse position, not
  // once per layer cell (a gusty inlet's profile costs ~100 ns a call).
  using InletValue = std::function<bool(const std::array<long, 3>&, long, std::array<double, 3>&)>;
  // Marks the layer's chunks in the fluid (Fluid::hookChunk).
  SpongeLayer(Fluid<L, Real>& fluid, const std::vector<SpongeFace>& faces, double targetRho,
              InletValue inletValue, bool timeDependent, int uniformAxis = -1);

  bool empty() const { return cells_.empty(); }
  std::size_t size() const { return cells_.size(); }
  // Before each step: a time-dependent target for this step, evaluated once.
  void prepare(const Fluid<L, Real>& fluid);
  // The layer's cells of one chunk of local block lb, f as the kernel holds
  // it (Fluid::ChunkHook); from the chunk hook of an even step.
  void applyChunk(const Fluid<L, Real>& fluid, int lb, std::size_t chunk, Real* f) const;
  // The same on the cells of plane z in memory, between steps (natural slots).
  void applyPlane(Fluid<L, Real>& fluid, int lb, int z) const;

 private:
  struct Cell {
    std::int32_t block;
    std::int64_t index;
    float sigma;
    bool hasTarget;
    std::array<long, 3> global;
    std::array<float, 3> u;
    std::int32_t target;  // its transverse position in targets_
    std::int32_t lane;    // in its chunk
  };
  void refreshTargets(long t);
  std::vector<Cell> cells_;
  struct Target {
    std::array<long, 3> at;  // a cell of this transverse position
    bool has;
    std::array<float, 3> u;
  };
  std::vector<Target> targets_;
  ChunkLayout layout_;
  ChunkRanges chunks_;  // of cells_
  long refreshed_ = 0;  // time of the targets
  double rho_;
  InletValue inlet_;
  bool timeDependent_;
};

template <class L, class Real>
SpongeLayer<L, Real>::SpongeLayer(Fluid<L, Real>& fluid, const std::vector<SpongeFace>& faces, double targetRho,
                                  InletValue inletValue, bool timeDependent, int uniformAxis)
    : layout_(fluid.chunkLayout()), rho_(targetRho), inlet_(std::move(inletValue)), timeDependent_(timeDependent) {
  if (faces.empty()) return;
  const auto& s = fluid.shape();
  const auto global = fluid.domain().cells();
  for (std::size_t lb = 0; lb < fluid.blocks().size(); ++lb) {
    const auto& b = fluid.blocks()[lb];
    forEachFluidCell(b, s, [&](std::ptrdiff_t idx, const std::array<long, 3>& g) {
          double sigma = 0;
          for (const SpongeFace& f : faces) {
            const int a = f.face / 2;
            // Distance (cells) of the cell centre from the face.
            const double d = f.face % 2 ? double(global[a] - g[a]) - 0.5 : double(g[a]) + 0.5;
            if (d < f.thickness) sigma = std::max(sigma, f.strength * std::pow(1 - d / f.thickness, 2));
          }
          if (sigma > 0) cells_.push_back({int(lb), idx, float(sigma), false, g, {0, 0, 0}, 0, layout_.laneOf(idx)});
        });
  }
  // One target per transverse position (per cell without a uniform axis).
  std::map<std::array<long, 3>, std::int32_t> position;
  for (Cell& c : cells_) {
    std::array<long, 3> key = c.global;
    if (uniformAxis >= 0 && uniformAxis < 3) key[uniformAxis] = 0;
    const auto [it, added] = position.try_emplace(key, std::int32_t(targets_.size()));
    if (added) targets_.push_back({c.global, false, {0, 0, 0}});
    c.target = it->second;
  }
  chunks_ = ChunkRanges(layout_, fluid.blocks().size(), cells_.size(), [&](std::size_t k) { return cells_[k].block; },
                        [&](std::size_t k) { return cells_[k].index; });
  for (const Cell& c : cells_) fluid.hookChunk(c.block, layout_.chunkOf(c.index));
  refreshTargets(0);
}

template <class L, class Real>
void SpongeLayer<L, Real>::refreshTargets(long t) {
  refreshed_ = t;
  for (Target& p : targets_) {
    std::array<double, 3> u{0, 0, 0};
    p.has = inlet_ && inlet_(p.at, t, u);
    p.u = {float(u[0]), float(u[1]), float(u[2])};
  }
  for (Cell& c : cells_) {
    c.hasTarget = targets_[std::size_t(c.target)].has;
    c.u = targets_[std::size_t(c.target)].u;
  }
}

template <class L, class Real>
void SpongeLayer<L, Real>::prepare(const Fluid<L, Real>& fluid) {
  const long t = fluid.time();
  if (timeDependent_ && !cells_.empty() && t % 4 == 0 && t != refreshed_) refreshTargets(t);
}

template <class L, class Real>
void SpongeLayer<L, Real>::applyChunk(const Fluid<L, Real>& fluid, int lb, std::size_t chunk, Real* f) const {
  const std::size_t first = chunks_.begin(lb, chunk), last = chunks_.end(lb, chunk);
  if (first == last || fluid.time() % 4 != 0) return;
  // Per lane: the moments, the target, then each population relaxed toward
  // its equilibrium. All lanes are computed (fixed trip counts vectorize;
  // with a cell-dependent count they compiled to scalar code, 3.8 % of the
  // wind tunnel's time) and the lanes that are not layer cells (rate 0)
  // keep their values.
  constexpr int W = simdLanes<Real>();
  alignas(64) double drho[W] = {}, j[3][W] = {}, u[3][W], usq[W], rate[W] = {}, target[3][W] = {}, has[W] = {};
  for (std::size_t k = first; k < last; ++k) {
    const Cell& c = cells_[k];
    const int l = c.lane;
    rate[l] = std::min(1.0, 4.0 * double(c.sigma));  // every fourth step
    has[l] = c.hasTarget ? 1.0 : 0.0;
    for (int a = 0; a < 3; ++a) target[a][l] = double(c.u[a]);
  }
  // Directions unrolled at compile time (lattice constants, no zero terms).
  staticFor<L::Q>([&]<int i>() {
    constexpr double cx = L::c[i][0], cy = L::c[i][1], cz = L::c[i][2];
#pragma GCC ivdep
    for (int l = 0; l < W; ++l) {
      const double v = double(f[i * W + l]);
      drho[l] += v;
      if constexpr (cx != 0) j[0][l] += cx * v;
      if constexpr (cy != 0) j[1][l] += cy * v;
      if constexpr (cz != 0) j[2][l] += cz * v;
    }
  });
  for (int l = 0; l < W; ++l) {
    const double rho = 1 + drho[l];
    for (int a = 0; a < 3; ++a) u[a][l] = has[l] != 0 ? target[a][l] : j[a][l] / rho;
    usq[l] = u[0][l] * u[0][l] + u[1][l] * u[1][l] + u[2][l] * u[2][l];
  }
  const double rho0 = rho_;
  staticFor<L::Q>([&]<int i>() {
    constexpr double cx = L::c[i][0], cy = L::c[i][1], cz = L::c[i][2], w = L::w[i];
#pragma GCC ivdep
    for (int l = 0; l < W; ++l) {
      double cu = 0;
      if constexpr (cx != 0) cu += cx * u[0][l];
      if constexpr (cy != 0) cu += cy * u[1][l];
      if constexpr (cz != 0) cu += cz * u[2][l];
      const double feq = w * (rho0 - 1 + rho0 * (3 * cu + 4.5 * cu * cu - 1.5 * usq[l]));
      const double v = double(f[i * W + l]);
      const double relaxed = v - rate[l] * (v - feq);
      f[i * W + l] = rate[l] > 0 ? Real(relaxed) : f[i * W + l];
    }
  });
}

template <class L, class Real>
void SpongeLayer<L, Real>::applyPlane(Fluid<L, Real>& fluid, int lb, int z) const {
  onPlaneChunksInMemory<L::Q>(fluid.blocks()[std::size_t(lb)], fluid.shape(), layout_, chunks_, lb, z,
                              [&](std::size_t c, Real* f) { applyChunk(fluid, lb, c, f); });
}

}  // namespace velarium::lbm
