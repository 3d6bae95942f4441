#include "lbm/solver/case_geometry.hpp"

#include <algorithm>

namespace velarium::lbm {

Geometry caseGeometry(const FluidCase& c) {
  Geometry g;
  const auto cells = c.cells;
  const auto faces = c.faces;
  // A ghost cell beyond several faces (an edge or corner) takes the most
  // restrictive of them: wall, then velocity, then pressure.
  auto outsideFaces = [cells](const std::array<long, 3>& x) {
    std::array<int, 3> f{-1, -1, -1};
    for (int a = 0; a < 3; ++a) {
      if (x[a] < 0) f[a] = 2 * a;
      else if (x[a] >= cells[a]) f[a] = 2 * a + 1;
    }
    return f;
  };
  g.cellType = [faces, outsideFaces](const std::array<long, 3>& x) {
    const auto f = outsideFaces(x);
    bool any = false, wall = false, velocity = false;
    for (int a = 0; a < 3; ++a) {
      if (f[a] < 0) continue;
      any = true;
      wall |= faces[f[a]].type == FaceType::Wall || faces[f[a]].type == FaceType::Periodic;
      velocity |= faces[f[a]].type == FaceType::Velocity;
    }
    if (!any) return CellType::Fluid;
    if (wall) return CellType::Wall;
    return velocity ? CellType::Velocity : CellType::Pressure;
  };
  const Units units = c.units();
  const double dx = units.dx();
  for (const auto& f : faces) g.timeDependent |= f.type == FaceType::Velocity && !f.timeFactor.constant();
  g.boundaryValue = [faces, cells, units, dx, outsideFaces](const std::array<long, 3>& x, long step,
                                                             std::array<double, 3>& u, double& rho) {
    const auto f = outsideFaces(x);
    u = {0, 0, 0};
    rho = 1;
    for (int a = 0; a < 3; ++a) {
      if (f[a] < 0) continue;
      const FaceBoundary& b = faces[f[a]];
      if (b.type == FaceType::Pressure) rho = units.pressureToLatticeDensity(b.pressure);
      if (b.type != FaceType::Velocity) continue;
      double shape = 1;
      if (b.profile == Profile::Parabolic) {
        // 4 s (1 - s) across each tangential axis that is bounded by walls.
        for (int t = 0; t < 3; ++t) {
          if (t == a || faces[2 * t].type == FaceType::Periodic) continue;
          const double s = (double(x[t]) + 0.5) / double(cells[t]);
          shape *= (s > 0 && s < 1) ? 4 * s * (1 - s) : 0;
        }
      }
      if (b.profile == Profile::Wind) {
        // Height of the cell centre above the domain's lower face on the vertical axis.
        const long h = std::max<long>(0, std::min<long>(x[b.verticalAxis], cells[b.verticalAxis] - 1));
        shape *= b.wind.factor((double(h) + 0.5) * dx);
      }
      shape *= b.timeFactor(double(step) * units.dt());
      for (int k = 0; k < 3; ++k) u[k] = units.velocityToLattice(b.velocity[k]) * shape;
    }
  };
  return g;
}

}  // namespace velarium::lbm
