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
// time a multiple of 4) with the rate times 4, to each plane just before the
// kernel sweeps it (Fluid::step's plane hook): the layer's lines are then
// fetched once for both. (As a separate pass after the step it took 3.8 %
// of the wind tunnel's time, mostly waiting for those lines.) Usage per step:
// sponge.prepare(fluid); fluid.step(hook calling sponge.applyPlane).
#include "lbm/fluid.hpp"
#include "lbm/for_each_fluid_cell.hpp"
#include "lbm/lattice.hpp"
#include "lbm/plane_ranges.hpp"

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
  SpongeLayer(const Fluid<L, Real>& fluid, const std::vector<SpongeFace>& faces, double targetRho,
              InletValue inletValue, bool timeDependent, int uniformAxis = -1);

  bool empty() const { return cells_.empty(); }
  std::size_t size() const { return cells_.size(); }
  // Before each step: a time-dependent target for this step, evaluated once.
  void prepare(const Fluid<L, Real>& fluid);
  // The runs of plane z of local block lb; from the plane hook of an even step.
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
  };
  // Consecutive cells of one row (at most kRun), relaxed together so the
  // per-cell arithmetic runs across SIMD lanes.
  static constexpr int kRun = 8;
  struct Run {
    std::int32_t block;
    std::int64_t index;  // first cell
    std::size_t first;   // in cells_
    int count;
  };
  void refreshTargets(long t);
  std::vector<Cell> cells_;
  struct Target {
    std::array<long, 3> at;  // a cell of this transverse position
    bool has;
    std::array<float, 3> u;
  };
  std::vector<Target> targets_;
  std::vector<Run> runs_;
  PlaneRanges planes_;  // of runs_
  long refreshed_ = 0;  // time of the targets
  double rho_;
  InletValue inlet_;
  bool timeDependent_;
};

template <class L, class Real>
SpongeLayer<L, Real>::SpongeLayer(const Fluid<L, Real>& fluid, const std::vector<SpongeFace>& faces, double targetRho,
                                  InletValue inletValue, bool timeDependent, int uniformAxis)
    : rho_(targetRho), inlet_(std::move(inletValue)), timeDependent_(timeDependent) {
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
          if (sigma > 0) cells_.push_back({int(lb), idx, float(sigma), false, g, {0, 0, 0}, 0});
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
  for (std::size_t k = 0; k < cells_.size(); ++k) {
    const Cell& c = cells_[k];
    if (!runs_.empty()) {
      Run& r = runs_.back();
      if (r.block == c.block && r.index + r.count == c.index && r.count < kRun) {
        ++r.count;
        continue;
      }
    }
    runs_.push_back({c.block, c.index, k, 1});
  }
  planes_ = PlaneRanges(s, fluid.blocks().size(), runs_.size(), [&](std::size_t k) { return runs_[k].block; },
                        [&](std::size_t k) { return runs_[k].index; });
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
void SpongeLayer<L, Real>::applyPlane(Fluid<L, Real>& fluid, int lb, int z) const {
  const std::size_t first = planes_.begin(lb, z), last = planes_.end(lb, z);
  if (first == last || fluid.time() % 4 != 0) return;
  const std::size_t n = fluid.shape().cells;
  Real* pops = fluid.blocks()[std::size_t(lb)].f.data();
  // Per cell: the moments, the target, then each population relaxed toward
  // its equilibrium, lane by lane over a run (the arithmetic of one cell
  // alone is the same). The lanes always span kRun cells from the run's
  // first, so the loops have a fixed trip count and vectorize (with a
  // run-dependent count they compiled to scalar code, 3.8 % of the wind
  // tunnel's time); lanes past the run load whatever is there (inside the
  // block's arrays: the ghost layer and the next row follow) and store it
  // back unchanged, in this thread, before the kernel sweeps the plane. The
  // run two ahead is prefetched (its Q lines are on Q pages).
  constexpr std::size_t ahead = 2;
  for (std::size_t q = first; q < last; ++q) {
    if (q + ahead < last) {
      const Real* g = pops + runs_[q + ahead].index;
      for (int i = 0; i < L::Q; ++i) __builtin_prefetch(g + std::size_t(i) * n, 1);
    }
    const Run& r = runs_[q];
    Real* f = pops + r.index;
    const Cell* c = cells_.data() + r.first;
    const int m = r.count;
    alignas(64) double v[L::Q][kRun];
    alignas(64) double drho[kRun] = {}, j[3][kRun] = {}, u[3][kRun], usq[kRun], rate[kRun];
    for (int i = 0; i < L::Q; ++i)
#pragma GCC ivdep
      for (int l = 0; l < kRun; ++l) v[i][l] = double(f[std::size_t(i) * n + l]);
    for (int i = 0; i < L::Q; ++i)
      for (int l = 0; l < kRun; ++l) {
        drho[l] += v[i][l];
        for (int a = 0; a < 3; ++a) j[a][l] += L::c[i][a] * v[i][l];
      }
    for (int l = 0; l < kRun; ++l) {
      const bool in = l < m;
      const double rho = 1 + drho[l];
      for (int a = 0; a < 3; ++a) u[a][l] = in && c[l].hasTarget ? double(c[l].u[a]) : in ? j[a][l] / rho : 0.0;
      usq[l] = u[0][l] * u[0][l] + u[1][l] * u[1][l] + u[2][l] * u[2][l];
      rate[l] = in ? std::min(1.0, 4.0 * double(c[l].sigma)) : 0.0;  // every fourth step
    }
    for (int i = 0; i < L::Q; ++i)
      for (int l = 0; l < kRun; ++l) {
        const double cu = L::c[i][0] * u[0][l] + L::c[i][1] * u[1][l] + L::c[i][2] * u[2][l];
        const double feq = L::w[i] * (rho_ - 1 + rho_ * (3 * cu + 4.5 * cu * cu - 1.5 * usq[l]));
        const double relaxed = v[i][l] - rate[l] * (v[i][l] - feq);
        v[i][l] = l < m ? relaxed : v[i][l];
      }
    for (int i = 0; i < L::Q; ++i)
#pragma GCC ivdep
      for (int l = 0; l < kRun; ++l) f[std::size_t(i) * n + l] = Real(v[i][l]);
  }
}

}  // namespace velarium::lbm
