// Schäfer & Turek (1996) benchmark 2D-1 (Re = 20, steady): a channel of
// height H = 0.41 m with a cylinder D = 0.1 m centred at (0.2, 0.2) m, a
// parabolic inflow U(y) = 4 U_max y (H - y)/H^2 with U_max = 0.3 m/s,
// nu = 1e-3 m^2/s, mean velocity U = 0.2 m/s, a pressure outlet. Reference
// values (Schäfer, M., Turek, S. (1996): Benchmark computations of laminar
// flow around a cylinder. In: Flow Simulation with High-Performance
// Computers II, Notes Numer. Fluid Mech. 52, Vieweg, 547-566; Table 3 bounds
// c_D 5.57-5.59, c_L 0.0104-0.0110, dp 0.1172-0.1176):
//   c_D = 2 F_x/(rho U^2 D) = 5.5795, c_L = 2 F_y/(rho U^2 D) = 0.0106,
//   dp = p(0.15, 0.2) - p(0.25, 0.2) = 0.1175 Pa (rho = 1 kg/m^3).
// Quasi-2D: one block of 8 cells deep, periodic in z, the cylinder spanning
// it; halfway walls at y = 0 and H, the inlet half a cell before x = 0, the
// outlet after the last whole block beyond 2.2 m (2.214 m at H = 40 cells).
// The cylinder is an obstacle (2D-1: multi-reflection walls; 2D-2 and
// 3D-1Z: Bouzidi; multi-reflection loses accuracy and stability as tau
// nears 1/2, see README), loads by
// momentum exchange.
//
// The same set-up (`CylinderChannel`) runs the benchmark's 3D-1Z (Re = 20,
// a 2.5 m long channel of 0.41 x 0.41 m, walls on all four sides, the
// cylinder at (0.5, 0.2) spanning z, inflow 16 U_m y z (H-y)(H-z)/H^4 with
// U_m = 0.45 m/s, mean 0.2 m/s; Table 5 bounds c_D 6.05-6.25, c_L
// 0.008-0.010, dp 0.165-0.175, reference c_D 6.18533 of Bayraktar, Mierka &
// Turek 2012) and 2D-2 (Re = 100, U_max = 1.5 m/s, periodic shedding; Table 4
// bounds c_D,max 3.22-3.24, c_L,max 0.99-1.01, St 0.295-0.305).
#include "lbm/lattice.hpp"
#include "lbm/obstacles/obstacle_links.hpp"
#include "lbm/obstacles/obstacle_set.hpp"
#include "lbm/outflow/sponge_layer.hpp"
#include "lbm/validation/checks.hpp"
#include "lbm/validation/support.hpp"

#include <algorithm>
#include <cmath>
#include <cstdio>
#include <cstdlib>
#include <string>

namespace velarium::lbm::validation {

namespace {

struct CylinderResult {
  double cD = 0, cL = 0, dp = 0;
  long steps = 0;
  bool steady = false;   // steady: converged; shedding: periodic
  double cDMax = 0, cLMax = 0, strouhal = 0;  // shedding only
  GlobalField field;  // the steady state, to start the next finer grid from
};

// Which of the benchmark's channels: 2D-1 (the defaults), 2D-2, 3D-1Z.
struct CylinderChannel {
  double length = 2.2, centreX = 0.2;  // m
  double reynolds = 20, uMaxSI = 0.3;  // U_max in m/s (sets dp's and time's scale)
  bool threeD = false;                 // walls at z = 0 and H, the inflow parabolic in z too
  bool shedding = false;               // run to a periodic state, measure St and the maxima
  double maxTime = 30;                 // s of physical time at most
  bool centralWalls = false;           // the cylinder's wall rule: central linear interpolation, else Bouzidi
  bool multireflectionWalls = false;   // or multi-reflection (MR1)
};

// A study override from the environment (VELARIUM_ST_*), else the default.
double envOr(const char* name, double fallback) {
  const char* v = std::getenv(name);
  return v ? std::atof(v) : fallback;
}

// Cycles of c_L in a series sampled at a fixed interval: upward zero
// crossings (interpolated linearly) delimit them. Periodic when the last
// three cycles agree in length and c_L maximum to 1e-3; then r gets the
// last cycle's c_D and c_L maxima and its length in samples (in strouhal).
bool sheddingCycles(const std::vector<double>& cD, const std::vector<double>& cL, CylinderResult& r) {
  std::vector<double> crossings;
  for (std::size_t i = 1; i < cL.size(); ++i)
    if (cL[i - 1] < 0 && cL[i] >= 0) crossings.push_back(double(i - 1) + cL[i - 1] / (cL[i - 1] - cL[i]));
  if (crossings.size() < 5) return false;
  const std::size_t n = crossings.size();
  double period[3], liftMax[3];
  for (int k = 0; k < 3; ++k) {
    const std::size_t a = std::size_t(std::ceil(crossings[n - 4 + k])), b = std::size_t(crossings[n - 3 + k]);
    period[k] = crossings[n - 3 + k] - crossings[n - 4 + k];
    liftMax[k] = *std::max_element(cL.begin() + long(a), cL.begin() + long(b) + 1);
    if (k == 2) {
      r.cLMax = liftMax[k];
      r.cDMax = *std::max_element(cD.begin() + long(a), cD.begin() + long(b) + 1);
    }
  }
  r.strouhal = period[2];
  for (int k = 0; k < 2; ++k)
    if (std::abs(period[k] - period[2]) > 1e-3 * period[2] || std::abs(liftMax[k] - liftMax[2]) > 1e-3 * liftMax[2])
      return false;
  return true;
}

// H cells across the channel; uMax the lattice inflow maximum. A coarser
// steady state (same uMax), when given, is interpolated as the initial
// field, which saves most of the slow viscous start (D^2/nu = 10 s).
CylinderResult cylinderInChannel(const CylinderChannel& cc, int H, double uMax, MPI_Comm comm,
                                 const CylinderResult* coarse = nullptr) {
  constexpr int kBlock = 8;
  const double height = 0.41, dx = height / H;
  const int Lx = int(std::ceil(cc.length / dx / kBlock)) * kBlock;
  const int Nz = cc.threeD ? H : kBlock;
  const DomainSpec spec{{Lx / kBlock, H / kBlock, Nz / kBlock}, kBlock, {false, false, !cc.threeD}};
  Obstacle cylinder;
  cylinder.name = "cylinder";
  cylinder.kind = ObstacleKind::Cylinder;
  // Studies of the lattice's placement error move the cylinder (m):
  // VELARIUM_ST_XC, VELARIUM_ST_YC (see README).
  const double xc = envOr("VELARIUM_ST_XC", cc.centreX), yc = envOr("VELARIUM_ST_YC", 0.2);
  cylinder.center = {xc, yc, cc.threeD ? 0.5 * height : 0};
  cylinder.central = cc.centralWalls;
  cylinder.multireflection = cc.multireflectionWalls;
  // Study override of the wall rule: VELARIUM_ST_WALL = central, bouzidi, multireflection or halfway.
  if (const char* w = std::getenv("VELARIUM_ST_WALL")) {
    cylinder.central = std::string(w) == "central";
    cylinder.multireflection = std::string(w) == "multireflection";
    cylinder.interpolated = std::string(w) != "halfway";
  }
  // 3D: from wall to wall; unbounded, it would also claim the links into the
  // z walls' ghost cells that lie inside its circle.
  if (cc.threeD) cylinder.length = height;
  cylinder.radius = 0.05;
  cylinder.axis = 2;
  cylinder.momentAbout = cylinder.center;
  const ObstacleSet obstacles({cylinder}, {0, 0, 0}, dx);
  const Domain domain(spec, comm);

  // Mean of the parabola: 2/3 of its maximum per wall-bounded axis.
  const double uMean = (cc.threeD ? 4.0 / 9.0 : 2.0 / 3.0) * uMax, D = 0.1 / dx;
  const double nu = uMean * D / cc.reynolds;
  CollisionParams cp;
  cp.model = CollisionModel::TRT;
  cp.tau = 3 * nu + 0.5;
  auto parabola = [&](long i) {
    const double s = (double(i) + 0.5) / H;
    return 4 * s * (1 - s);
  };
  auto inflowYZ = [&](long y, long z) { return uMax * parabola(y) * (cc.threeD ? parabola(z) : 1.0); };
  Geometry geometry;
  geometry.cellType = [&](const std::array<long, 3>& c) {
    if (c[1] < 0 || c[1] >= H) return CellType::Wall;
    if (cc.threeD && (c[2] < 0 || c[2] >= Nz)) return CellType::Wall;
    if (c[0] < 0) return CellType::Velocity;
    if (c[0] >= Lx) return CellType::Pressure;
    return obstacles.insideAt(obstacles.centre(c)) >= 0 ? CellType::Wall : CellType::Fluid;
  };
  geometry.boundaryValue = [&](const std::array<long, 3>& c, long, std::array<double, 3>& u, double& rho) {
    u = {c[0] < 0 ? inflowYZ(c[1], c[2]) : 0.0, 0, 0};
    rho = 1;
  };
  Fluid<D3Q19, double> fluid(domain, cp, geometry);
  fluid.initialize([&](const std::array<long, 3>& c, double& rho, std::array<double, 3>& u) {
    rho = 1;
    u = {inflowYZ(c[1], c[2]), 0, 0};
    // Shedding grows from the small asymmetry of the cylinder's position;
    // a transverse kick behind it starts it sooner (it leaves with the flow).
    const double x = (double(c[0]) + 0.5) * dx;
    if (cc.shedding && x > cc.centreX + 0.05 && x < cc.centreX + 0.3)
      u[1] = 0.1 * uMax * parabola(c[1]) * std::sin(M_PI * (x - cc.centreX - 0.05) / 0.25);
    if (!coarse) return;
    // Linear in x, y (and z in 3D) from the coarse cell centres (a
    // quasi-2D flow does not depend on z).
    const GlobalField& g = coarse->field;
    const double ratio = double(g.cells[1]) / H;
    auto at = [&](int a, long& i0, double& s) {
      const double f = (double(c[a]) + 0.5) * ratio - 0.5;
      i0 = std::clamp(long(std::floor(f)), 0L, g.cells[a] - 2);
      s = std::clamp(f - double(i0), 0.0, 1.0);
    };
    long x0, y0, z0 = 0;
    double sx, sy, sz = 0;
    at(0, x0, sx);
    at(1, y0, sy);
    if (cc.threeD) at(2, z0, sz);
    auto lerp = [&](const std::vector<double>& v) {
      double sum = 0;
      for (int k = 0; k < 8; ++k) {
        const int i = k & 1, j = (k >> 1) & 1, l = k >> 2;
        if (!cc.threeD && l) continue;
        sum += (i ? sx : 1 - sx) * (j ? sy : 1 - sy) * (l ? sz : 1 - sz) * v[g.index(x0 + i, y0 + j, z0 + l)];
      }
      return sum;
    };
    // Cells inside the coarse cylinder hold rest values; they only meet the
    // fine wall layer, which relaxes in a few steps.
    rho = lerp(g.rho);
    u = {lerp(g.ux), lerp(g.uy), lerp(g.uz)};
  });
  ObstacleLinks<D3Q19, double> links(fluid, obstacles);
  // Acoustic waves from the start would bounce between the velocity inlet
  // and the pressure outlet for thousands of steps: a sponge over the last
  // 0.3 m (fully developed Poiseuille flow there) absorbs them.
  const double spongeStrength = 0.02;
  SpongeLayer<D3Q19, double> sponge(fluid, {SpongeFace{1, int(std::lround(0.3 / dx)), spongeStrength}}, 1.0,
                                    [&](const std::array<long, 3>& c, long, std::array<double, 3>& u) {
                                      u = {inflowYZ(c[1], c[2]), 0, 0};
                                      return true;
                                    },
                                    false);

  // Per unit span (quasi-2D) or over the whole span H (3D-1Z: c = 2F/(rho U^2 D H)).
  auto coefficients = [&](double& cD, double& cL) {
    const auto load = links.meanLoads(comm)[0];
    cD = 2 * load.force[0] / (uMean * uMean * D * double(Nz));
    cL = 2 * load.force[1] / (uMean * uMean * D * double(Nz));
  };
  // Pressure waves from the start decay slowly between the reflecting
  // inlet and the cylinder, so the coefficients are averaged over windows of
  // one acoustic round trip through the channel (2 L / c_s); steady when two
  // successive window means differ by less than 1e-4 (c_D relative, c_L
  // absolute). At most 30 s of physical time (dt = dx uMax / 0.3 m/s).
  const long window = 2 * long(std::ceil(2 * Lx * std::sqrt(3.0) / 2));
  const long maxSteps = long(cc.maxTime * cc.uMaxSI / uMax / dx);  // dt = dx uMax / U_max
  CylinderResult r;
  double cD0 = 0, cL0 = 0;
  bool first = true;
  std::vector<double> seriesD, seriesL;  // shedding: every second step
  while (r.steps < maxSteps) {
    double sumD = 0, sumL = 0;
    for (long s = 0; s < window; s += 2) {
      for (int k = 0; k < 2; ++k) {
        sponge.prepare(fluid);
        fluid.step([&](int lb, std::size_t chunk, double* f, int) {
          sponge.applyChunk(fluid, lb, chunk, f);
        });
        links.apply(fluid);
      }
      double cD, cL;
      coefficients(cD, cL);
      sumD += cD;
      sumL += cL;
      if (cc.shedding) {
        seriesD.push_back(cD);
        seriesL.push_back(cL);
      }
    }
    r.steps += window;
    r.cD = sumD / double(window / 2);
    r.cL = sumL / double(window / 2);
    if (!std::isfinite(r.cD)) break;  // unstable: reported as not steady
    if (cc.shedding) {
      if (sheddingCycles(seriesD, seriesL, r)) {
        r.strouhal = D / (2 * r.strouhal * uMean);  // sheddingCycles left the period in samples there
        r.steady = true;
        break;
      }
      if (std::getenv("VELARIUM_ST_TRACE"))
        std::printf("step %ld cD %.6f cL %.6f cDmax %.5f cLmax %.5f St %.5f\n", r.steps, r.cD, r.cL, r.cDMax,
                    r.cLMax, D / (2 * r.strouhal * uMean));
      std::fflush(stdout);
      continue;
    }
    if (std::getenv("VELARIUM_ST_TRACE")) {
      std::printf("step %ld cD %.6f cL %.6f\n", r.steps, r.cD, r.cL);
      std::fflush(stdout);
    }
    if (!first && std::abs(r.cD - cD0) < 1e-4 * std::abs(r.cD) && std::abs(r.cL - cL0) < 1e-4) {
      r.steady = true;
      break;
    }
    first = false;
    cD0 = r.cD;
    cL0 = r.cL;
  }
  // Pressure difference between the front and back points of the cylinder
  // (they lie on its surface): along the row pair around y = 0.2, the three
  // nearest fluid cells outside the cylinder are extrapolated to the
  // point, then the rows are interpolated linearly in y; averaged over z.
  r.field = gather(fluid);
  const GlobalField& g = r.field;
  // Quasi-2D: the mean over z; 3D-1Z: at z = H/2, between the two middle layers.
  const long zFirst = cc.threeD ? Nz / 2 - 1 : 0, zEnd = cc.threeD ? Nz / 2 + 1 : Nz;
  auto rhoAt = [&](double X, double Y, int outward) {
    const double fy = Y / dx - 0.5;
    const long y0 = long(std::floor(fy));
    const double sy = fy - double(y0);
    double value = 0;
    for (int row = 0; row < 2; ++row) {
      const long y = y0 + row;
      long x1 = long(std::floor(X / dx - 0.5)) + (outward > 0 ? 1 : 0);
      while (obstacles.insideAt(obstacles.centre({x1, y, 0})) >= 0) x1 += outward;
      // Quadratic through the three nearest fluid cells (the pressure is
      // curved at the stagnation point), in units of cells from x1.
      double r[3] = {0, 0, 0};
      for (int k = 0; k < 3; ++k)
        for (long z = zFirst; z < zEnd; ++z) r[k] += g.rho[g.index(x1 + k * outward, y, z)] / double(zEnd - zFirst);
      const double s = (X - (double(x1) + 0.5) * dx) / (outward * dx);  // <= 0: toward the wall
      const double atPoint = r[0] * (s - 1) * (s - 2) / 2 - r[1] * s * (s - 2) + r[2] * s * (s - 1) / 2;
      value += (row == 0 ? 1 - sy : sy) * atPoint;
    }
    return value;
  };
  const double velocityScale = cc.uMaxSI / uMax;  // m/s per lattice velocity
  r.dp = (rhoAt(cc.centreX - 0.05, 0.2, -1) - rhoAt(cc.centreX + 0.05, 0.2, +1)) / 3.0 * velocityScale * velocityScale;
  return r;
}

// Channel heights in cells, or those of VELARIUM_ST_HEIGHTS (e.g. "40,80,160", for studies).
std::vector<int> heightsOr(std::vector<int> heights) {
  if (const char* list = std::getenv("VELARIUM_ST_HEIGHTS")) {
    heights.clear();
    for (const char* p = list; *p;) {
      heights.push_back(std::atoi(p));
      while (*p && *p != ',') ++p;
      if (*p == ',') ++p;
    }
  }
  return heights;
}

std::string cellsTag(int H) {
  char tag[64];
  std::snprintf(tag, sizeof tag, "H=%d (D=%.1f cells) ", H, 0.1 * H / 0.41);
  return tag;
}

// The benchmark's long cases run only with --full.
std::vector<io::CheckResult> onlyFull(const std::string& name) {
  return {boundCheck(name, "long case: run with --full (not run; 0 = nothing checked)", 0.0, 0.0)};
}

}  // namespace

std::vector<io::CheckResult> schaeferTurek(const io::ValidationOptions& options) {
  const std::string name = "schaefer-turek-2d1";
  std::vector<io::CheckResult> out;
  // Each grid starts from the steady state of the previous one. D = 9.8
  // cells is only a start (and reported with wider bounds); at D = 29.3
  // (H = 120, 2 min on the 2-core machine) all three coefficients are within
  // the benchmark's tolerances; --full adds the convergence 40, 80, 160.
  const auto heights = heightsOr(options.full ? std::vector<int>{40, 80, 160} : std::vector<int>{40, 120});
  // Lattice, Ma = 0.17 (0.05 changed c_D by +0.3 % and c_L by -2.4 % at D = 9.8).
  const double uMax = envOr("VELARIUM_ST_UMAX", 0.1);
  // Multi-reflection walls on the cylinder: exact for a parabolic profile at
  // any wall fraction, they take c_L from -15 % (central) / -22 % (Bouzidi)
  // to -8 % at D = 19.5 and -1.1 % at 39 (see README: the linear rules'
  // lift depends on single cells near the surface).
  CylinderChannel cc;
  cc.multireflectionWalls = true;
  CylinderResult previous;
  bool havePrevious = false;
  for (int H : heights) {
    CylinderResult r = cylinderInChannel(cc, H, uMax, options.comm, havePrevious ? &previous : nullptr);
    const bool coarse = H < 80;
    const std::string t = cellsTag(H);
    if (std::getenv("VELARIUM_ST_TRACE")) std::printf("%s cD %.5f cL %.5f dp %.5f\n", t.c_str(), r.cD, r.cL, r.dp);
    out.push_back(boundCheck(name, t + "steady (steps " + std::to_string(r.steps) + "; 0 = yes)", r.steady ? 0.0 : 1.0, 0.0));
    out.push_back(io::relativeCheck(name, t + "c_D vs Schaefer & Turek (1996)", r.cD, 5.5795, coarse ? 0.05 : 0.015));
    // dp is extrapolated to the surface points and converges at first order
    // (-2.3 % at D = 19.5, -1.3 % at 29.3, -1.1 % at 39): 3 % at 19.5, the
    // benchmark's 2 % from 29.3 on.
    out.push_back(io::relativeCheck(name, t + "dp (Pa) vs Schaefer & Turek (1996)", r.dp, 0.1175,
                                    coarse ? 0.10 : H < 120 ? 0.03 : 0.02));
    // The benchmark's 10 % on c_L (0.00975 at D = 19.5, 0.01096 at 29.3, 0.01048 at 39).
    if (!coarse) out.push_back(io::relativeCheck(name, t + "c_L vs Schaefer & Turek (1996)", r.cL, 0.0106, 0.10));
    else out.push_back(boundCheck(name, t + "c_L (coarse: only its magnitude, < 0.05)", r.cL, 0.05));
    previous = std::move(r);
    havePrevious = true;
  }
  return out;
}

std::vector<io::CheckResult> schaeferTurek3D1Z(const io::ValidationOptions& options) {
  const std::string name = "schaefer-turek-3d1z";
  if (!options.full) return onlyFull(name);
  CylinderChannel cc;
  cc.length = 2.5;
  cc.centreX = 0.5;
  cc.uMaxSI = 0.45;
  cc.threeD = true;
  cc.maxTime = 40;
  std::vector<io::CheckResult> out;
  const auto heights = heightsOr({40, 56});
  const double uMax = 0.1;  // lattice, as in 2D-1
  CylinderResult previous;
  bool havePrevious = false;
  for (int H : heights) {
    CylinderResult r = cylinderInChannel(cc, H, uMax, options.comm, havePrevious ? &previous : nullptr);
    const bool finest = H == heights.back();
    const std::string t = cellsTag(H);
    if (std::getenv("VELARIUM_ST_TRACE")) std::printf("%s cD %.5f cL %.5f dp %.5f\n", t.c_str(), r.cD, r.cL, r.dp);
    out.push_back(boundCheck(name, t + "steady (steps " + std::to_string(r.steps) + "; 0 = yes)", r.steady ? 0.0 : 1.0, 0.0));
    // c_D 6.18533 (Bayraktar, Mierka & Turek 2012, within Schaefer & Turek's 6.05-6.25): the 2 % on the finest grid.
    out.push_back(io::relativeCheck(name, t + "c_D vs 6.18533", r.cD, 6.18533, finest ? 0.02 : 0.05));
    out.push_back(io::relativeCheck(name, t + "dp (Pa) vs 0.1704", r.dp, 0.1704, 0.10));
    out.push_back(boundCheck(name, t + "c_L (ref 0.0094; only its magnitude, < 0.05)", r.cL, 0.05));
    previous = std::move(r);
    havePrevious = true;
  }
  return out;
}

std::vector<io::CheckResult> schaeferTurek2D2(const io::ValidationOptions& options) {
  const std::string name = "schaefer-turek-2d2";
  if (!options.full) return onlyFull(name);
  CylinderChannel cc;
  cc.reynolds = 100;
  cc.uMaxSI = 1.5;
  cc.shedding = true;
  cc.maxTime = 20;
  std::vector<io::CheckResult> out;
  // D = 9.8 cells (H = 40) diverges at tau = 0.52; D = 15.6 (H = 64) is a
  // start (c_D,max +2.2 %, checked to 5 %); D = 31.2 (H = 128, tau = 0.562)
  // meets the benchmark (14 min for both on 2 threads; see README).
  const auto heights = heightsOr({64, 128});
  const double uMax = envOr("VELARIUM_ST_UMAX", 0.1);
  CylinderResult previous;
  bool havePrevious = false;
  for (int H : heights) {
    // The finer grid starts from the coarser one's periodic state.
    CylinderResult r = cylinderInChannel(cc, H, uMax, options.comm, havePrevious ? &previous : nullptr);
    const bool finest = H == heights.back();
    const std::string t = cellsTag(H);
    if (std::getenv("VELARIUM_ST_TRACE"))
      std::printf("%s St %.5f cDmax %.5f cLmax %.5f\n", t.c_str(), r.strouhal, r.cDMax, r.cLMax);
    out.push_back(boundCheck(name, t + "periodic (steps " + std::to_string(r.steps) + "; 0 = yes)", r.steady ? 0.0 : 1.0, 0.0));
    // Schaefer & Turek (1996) Table 4: St 0.295-0.305, c_D,max 3.22-3.24 (the issue: 3.23 within 2 %).
    out.push_back(io::relativeCheck(name, t + "St vs 0.300 (0.295-0.305)", r.strouhal, 0.300, finest ? 0.005 / 0.3 : 0.05));
    out.push_back(io::relativeCheck(name, t + "c_D,max vs 3.23", r.cDMax, 3.23, finest ? 0.02 : 0.05));
    out.push_back(io::relativeCheck(name, t + "c_L,max vs 1.00 (0.99-1.01)", r.cLMax, 1.00, 0.10));
    previous = std::move(r);
    havePrevious = true;
  }
  return out;
}

}  // namespace velarium::lbm::validation
