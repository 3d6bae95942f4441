#pragma once
// Sets up the per-cell Smagorinsky factor of the wall damping (Mason-Thomson
// or Van Driest, wall_damping_law.hpp) for a case: the distance of every fluid cell centre
// to the nearest wall face of the domain (FaceType::Wall, the halfway plane;
// with the log-law wall function its roughness length is added) and to the
// obstacles (their signed distance; a mesh's level set is a narrow band of
// 3 cells, so beyond it a mesh damps nothing: Mason-Thomson's factor is
// above 0.987 there anyway, Van Driest's only when 3 cells are y+ > 60). Blocks whose every cell would be within 1e-3 of undamped
// keep no field and take the undamped kernel path. Once, at set-up: the
// geometry does not move.
#include "lbm/fluid.hpp"
#include "lbm/for_each_fluid_cell.hpp"
#include "lbm/ground/log_law_wall.hpp"
#include "lbm/les/wall_damping_law.hpp"
#include "lbm/obstacles/obstacle_set.hpp"
#include "lbm/options/fluid_case.hpp"

#include <algorithm>
#include <cmath>
#include <limits>
#include <vector>

namespace velarium::lbm {

// Distance (cells) from the centre of global cell g to the nearest wall
// face or obstacle, plus that wall's roughness length (cells); infinite
// when the case has neither.
inline double dampingWallDistance(const FluidCase& c, const ObstacleSet& obstacles, const std::array<long, 3>& g) {
  const double dx = c.unitsInput.dx;
  double d = std::numeric_limits<double>::infinity();
  for (int f = 0; f < 6; ++f) {
    const FaceBoundary& fb = c.faces[f];
    if (fb.type != FaceType::Wall) continue;
    const int a = f / 2;
    const double toFace = f % 2 ? double(c.cells[a] - g[a]) - 0.5 : double(g[a]) + 0.5;
    d = std::min(d, toFace + (fb.wallFunction ? fb.wind.roughnessLength / dx : 0.0));
  }
  if (!obstacles.empty()) {
    const auto p = obstacles.centre(g);
    for (int k = 0; k < int(obstacles.obstacles().size()); ++k) {
      const double dk = obstacles.distance(k, p) / dx;
      const bool beyondBand = obstacles.obstacles()[k].kind == ObstacleKind::Mesh && dk >= 3.0 - 1e-3;
      if (!beyondBand) d = std::min(d, std::max(0.0, dk));
    }
  }
  return d;
}

template <class L, class Real>
void applyWallDamping(Fluid<L, Real>& fluid, const FluidCase& c, const ObstacleSet& obstacles) {
  const LesWallDamping& w = c.lesWallDamping;
  if (!w.enabled() || !c.collision.les) return;
  const double ls = c.collision.smagorinsky;  // C_s dx in cells
  // y+ per cell of distance: dx u_tau / nu.
  const double wallUnitsPerCell = c.unitsInput.dx * w.frictionVelocity / c.unitsInput.viscosity;
  auto scaleAt = [&](double d) {
    return w.law == LesWallDamping::Law::VanDriest ? vanDriestScale(d * wallUnitsPerCell, w.aPlus)
                                                   : masonThomsonScale(ls, kKarman * d, w.exponent);
  };
  const auto& s = fluid.shape();
  std::vector<std::pair<std::ptrdiff_t, Real>> cells;
  for (std::size_t lb = 0; lb < fluid.blocks().size(); ++lb) {
    cells.clear();
    bool damped = false;
    forEachFluidCell(fluid.blocks()[lb], s, [&](std::ptrdiff_t idx, const std::array<long, 3>& g) {
      const double scale = scaleAt(dampingWallDistance(c, obstacles, g));
      damped |= scale < 1 - 1e-3;
      cells.emplace_back(idx, Real(scale));
    });
    if (!damped) continue;
    Real* field = fluid.lesScale(int(lb));
    for (const auto& [idx, scale] : cells) field[idx] = scale;
  }
}

}  // namespace velarium::lbm
