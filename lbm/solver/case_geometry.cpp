#include "lbm/solver/case_geometry.hpp"

#include <algorithm>
#include <cmath>
#include <memory>
#include <vector>

namespace velarium::lbm {

Geometry caseGeometry(const FluidCase& c) {
  Geometry g;
  const auto cells = c.cells;
  const auto faces = c.faces;
  // A ghost cell beyond several faces (an edge or corner) takes the most
  // restrictive of them: wall, then velocity, then slip (mirroring the axes
  // of all its slip faces), then pressure.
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
    int slipMask = 0;
    for (int a = 0; a < 3; ++a) {
      if (f[a] < 0) continue;
      any = true;
      // A wall with the log-law wall function is a slip plane; its stress
      // is applied to the first fluid layer (ground/log_law_wall.hpp).
      const bool modelled = faces[f[a]].type == FaceType::Wall && faces[f[a]].wallFunction;
      wall |= (faces[f[a]].type == FaceType::Wall && !modelled) || faces[f[a]].type == FaceType::Periodic;
      velocity |= faces[f[a]].type == FaceType::Velocity;
      if (faces[f[a]].type == FaceType::Slip || modelled) slipMask |= 1 << a;
    }
    if (!any) return CellType::Fluid;
    if (wall) return CellType::Wall;
    if (velocity) return CellType::Velocity;
    return slipMask ? CellType(slipType(slipMask)) : CellType::Pressure;
  };
  const Units units = c.units();
  const double dx = units.dx();
  for (const auto& f : faces) g.timeDependent |= f.type == FaceType::Velocity && !f.timeFactor.constant();
  g.steadyPressure = true;  // a pressure face's value is a constant (FaceBoundary::pressure)
  // Synthetic turbulence per velocity face, over the face's two transverse axes.
  std::array<std::shared_ptr<const SyntheticTurbulence>, 6> turbulence;
  for (int i = 0; i < 6; ++i) {
    const FaceBoundary& f = faces[i];
    if (f.type != FaceType::Velocity || !f.turbulence.enabled()) continue;
    const int a = i / 2;
    const double speed = std::hypot(f.velocity[0], f.velocity[1], f.velocity[2]);
    turbulence[i] = std::make_shared<const SyntheticTurbulence>(f.turbulence, cells[(a + 1) % 3], cells[(a + 2) % 3],
                                                                dx, speed);
    g.timeDependent = true;
  }
  // A boundary value is a time-independent part (which face, its profile
  // factor, the pressure) and the gust factor and turbulence at the time;
  // boundaryValue evaluates both per cell, prepareBoundary the first once
  // per cell and the second once per step (the same arithmetic, so the same
  // numbers).
  struct Steady {
    int face = -1;      // the velocity face the cell takes its value from (the last one), or -1
    double shape = 1;   // its profile factor
    double rho = 1;     // pressure faces
    long i1 = 0, i2 = 0;  // transverse cell on the face
  };
  auto steady = [faces, cells, dx, units, outsideFaces](const std::array<long, 3>& x) {
    const auto f = outsideFaces(x);
    Steady s;
    for (int a = 0; a < 3; ++a) {
      if (f[a] < 0) continue;
      const FaceBoundary& b = faces[f[a]];
      if (b.type == FaceType::Pressure) s.rho = units.pressureToLatticeDensity(b.pressure);
      if (b.type != FaceType::Velocity) continue;
      double shape = 1;
      if (b.profile == Profile::Parabolic) {
        // 4 s (1 - s) across each tangential axis that is bounded by walls.
        for (int t = 0; t < 3; ++t) {
          if (t == a || faces[2 * t].type == FaceType::Periodic || faces[2 * t].type == FaceType::Slip) continue;
          const double r = (double(x[t]) + 0.5) / double(cells[t]);
          shape *= (r > 0 && r < 1) ? 4 * r * (1 - r) : 0;
        }
      }
      if (b.profile == Profile::Wind) {
        // Height of the cell centre above the domain's lower face on the vertical axis.
        const long h = std::max<long>(0, std::min<long>(x[b.verticalAxis], cells[b.verticalAxis] - 1));
        shape *= b.wind.factor((double(h) + 0.5) * dx);
      }
      s.face = f[a];
      s.shape = shape;
      // Components: along the face normal, then the other two axes in order.
      s.i1 = x[(a + 1) % 3];
      s.i2 = x[(a + 2) % 3];
    }
    return s;
  };
  // The velocity of a cell on velocity face s.face at time factor `factor`;
  // fluctuation(c) is component c of the face's turbulence (m/s).
  auto velocity = [faces, units, turbulence](const Steady& s, double factor, auto&& fluctuation,
                                             std::array<double, 3>& u) {
    const FaceBoundary& b = faces[s.face];
    const int a = s.face / 2;
    const double shape = s.shape * factor;
    for (int k = 0; k < 3; ++k) u[k] = units.velocityToLattice(b.velocity[k]) * shape;
    if (turbulence[s.face])
      for (int c = 0; c < 3; ++c) u[(a + c) % 3] += units.velocityToLattice(fluctuation(c)) * factor;
  };
  g.boundaryValue = [faces, units, turbulence, steady, velocity](const std::array<long, 3>& x, long step,
                                                                 std::array<double, 3>& u, double& rho) {
    const Steady s = steady(x);
    u = {0, 0, 0};
    rho = s.rho;
    if (s.face < 0) return;
    const double t = double(step) * units.dt();
    const auto& tu = turbulence[s.face];
    velocity(s, faces[s.face].timeFactor(t), [&](int c) { return tu->fluctuation(c, s.i1, s.i2, t); }, u);
  };
  g.prepareBoundary = [faces, units, turbulence, steady, velocity](const std::vector<std::array<long, 3>>& xs) {
    struct Cell {
      Steady s;
      std::size_t transverse;
    };
    std::vector<Cell> list;
    list.reserve(xs.size());
    for (const auto& x : xs) {
      const Steady s = steady(x);
      const auto& tu = turbulence[std::max(0, s.face)];
      list.push_back({s, s.face >= 0 && tu ? tu->transverse(s.i1, s.i2) : 0});
    }
    return BoundarySampler([faces, units, turbulence, velocity, list = std::move(list)](long step, double* u,
                                                                                      double* rho) {
      const std::size_t n = list.size();
      const double t = double(step) * units.dt();
      std::array<double, 6> factor{};
      std::array<SyntheticTurbulence::Frame, 6> frame{};
      for (int f = 0; f < 6; ++f) {
        if (faces[f].type != FaceType::Velocity) continue;
        factor[f] = faces[f].timeFactor(t);
        if (turbulence[f]) frame[f] = turbulence[f]->frame(t);
      }
      for (std::size_t i = 0; i < n; ++i) {
        const Cell& c = list[i];
        std::array<double, 3> v{0, 0, 0};
        if (c.s.face >= 0) {
          const auto& tu = turbulence[c.s.face];
          const auto& fr = frame[c.s.face];
          velocity(c.s, factor[c.s.face], [&](int k) { return tu->sample(k, fr, c.transverse); }, v);
        }
        u[i] = v[0];
        u[n + i] = v[1];
        u[2 * n + i] = v[2];
        rho[i] = c.s.rho;
      }
    });
  };
  return g;
}

Geometry caseGeometry(const FluidCase& c, const ObstacleSet& obstacles) {
  Geometry g = caseGeometry(c);
  if (obstacles.empty()) return g;
  const auto cells = c.cells;
  g.cellType = [faces = std::move(g.cellType), cells, &obstacles](const std::array<long, 3>& x) {
    const CellType t = faces(x);
    bool inside = true;
    for (int a = 0; a < 3; ++a) inside &= x[a] >= 0 && x[a] < cells[a];
    if (inside && obstacles.insideAt(obstacles.centre(x)) >= 0) return CellType::Wall;
    return t;
  };
  return g;
}

bool blockHasFluid(const FluidCase& c, const ObstacleSet& obstacles, const std::array<int, 3>& block) {
  if (obstacles.empty()) return true;
  const long n = c.blockSize;
  const std::array<long, 3> lo{block[0] * n, block[1] * n, block[2] * n};
  return !obstacles.coversCells(lo, {lo[0] + n - 1, lo[1] + n - 1, lo[2] + n - 1});
}

}  // namespace velarium::lbm
