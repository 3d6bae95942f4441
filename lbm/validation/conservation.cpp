// Conservation to round-off and a Galilean-invariance sanity check:
//  - mass in a closed 16^3 box of halfway bounce-back walls, from a swirling,
//    compressed start, with a Guo body force (walls take the momentum);
//  - momentum in a periodic 16^3 box: constant without force, and growing by
//    exactly N F per step with a uniform Guo force;
//  - a shear wave u_y = A sin(kx) carried by a uniform U0 in x decays at the
//    rate of the resting wave and travels at U0.
#include "lbm/lattice.hpp"
#include "lbm/validation/checks.hpp"
#include "lbm/validation/support.hpp"

#include <cmath>
#include <string>

namespace velarium::lbm::validation {

namespace {

constexpr int kBlock = 8;

void swirl(const std::array<long, 3>& c, double& rho, std::array<double, 3>& u) {
  const double x = double(c[0]), y = double(c[1]), z = double(c[2]);
  u = {0.05 * std::sin(0.4 * y + 0.1 * z), 0.04 * std::cos(0.3 * x), 0.03 * std::sin(0.5 * x + 0.2 * y)};
  rho = 1 + 0.02 * std::cos(0.35 * x + 0.25 * y - 0.15 * z);
}

double massDrift(long steps, MPI_Comm comm) {
  const DomainSpec spec{{2, 2, 2}, kBlock, {false, false, false}};
  const Domain domain(spec, comm);
  Geometry geometry;
  geometry.cellType = [](const std::array<long, 3>& c) {
    for (int a = 0; a < 3; ++a)
      if (c[a] < 0 || c[a] >= 2 * kBlock) return CellType::Wall;
    return CellType::Fluid;
  };
  CollisionParams cp;
  cp.model = CollisionModel::TRT;
  cp.tau = 0.6;
  Fluid<D3Q19, double> fluid(domain, cp, geometry);
  setUniformForce(fluid, {1e-5, -2e-5, 3e-5});
  fluid.initialize(swirl);
  const double m0 = fluid.totals()[0];
  double drift = 0;
  for (long s = 1; s <= steps; ++s) {
    fluid.step();
    if (s % 50 == 0 || s == steps) drift = std::max(drift, std::abs(fluid.totals()[0] - m0) / m0);
  }
  return drift;
}

// Returns the worst deviation of the momentum from P0 + t N F, relative to
// |P0| + t N |F|.
template <class L>
double momentumDrift(long steps, const std::array<double, 3>& F, MPI_Comm comm) {
  const DomainSpec spec{{2, 2, 2}, kBlock, {true, true, true}};
  const Domain domain(spec, comm);
  Geometry geometry;
  geometry.cellType = [](const std::array<long, 3>&) { return CellType::Fluid; };
  CollisionParams cp;
  cp.model = CollisionModel::TRT;
  cp.tau = 0.6;
  Fluid<L, double> fluid(domain, cp, geometry);
  if (F[0] != 0 || F[1] != 0 || F[2] != 0) setUniformForce(fluid, F);
  fluid.initialize(swirl);
  const auto t0 = fluid.totals();
  const double cells = double(domain.allocatedCells());
  double drift = 0;
  for (long s = 1; s <= steps; ++s) {
    fluid.step();
    if (s % 50 != 0 && s != steps) continue;
    const auto t = fluid.totals();
    double dev = 0, scale = 0;
    for (int a = 0; a < 3; ++a) {
      const double expected = t0[a + 1] + double(s) * cells * F[a];
      dev = std::max(dev, std::abs(t[a + 1] - expected));
      scale = std::max(scale, std::abs(t0[a + 1]) + double(s) * cells * std::abs(F[a]));
    }
    drift = std::max(drift, dev / scale);
  }
  return drift;
}

struct Wave {
  double rate = 0;   // decay rate of |A| per step
  double speed = 0;  // phase speed, cells per step
};

Wave shearWave(double U0, MPI_Comm comm) {
  constexpr int N = 32;
  const DomainSpec spec{{N / kBlock, 1, 1}, kBlock, {true, true, true}};
  const Domain domain(spec, comm);
  Geometry geometry;
  geometry.cellType = [](const std::array<long, 3>&) { return CellType::Fluid; };
  CollisionParams cp;
  cp.model = CollisionModel::TRT;
  cp.tau = 0.6;
  Fluid<D3Q19, double> fluid(domain, cp, geometry);
  const double k = 2 * M_PI / N, A = 0.01;
  fluid.initialize([&](const std::array<long, 3>& c, double& rho, std::array<double, 3>& u) {
    rho = 1;
    u = {U0, A * std::sin(k * double(c[0])), 0};
  });
  auto mode = [&](double& amp, double& phase) {
    const auto g = gather(fluid);
    const auto [s, c] = shearWaveSums(g, k);
    const double norm = 2.0 / double(g.uy.size());
    amp = std::hypot(s, c) * norm;
    phase = std::atan2(-c, s);
  };
  const double nu = (cp.tau - 0.5) / 3;
  const long steps = long(1.0 / (nu * k * k)) / 2 * 2;
  double a0 = 0, p0 = 0, a1 = 0, p1 = 0;
  mode(a0, p0);
  // Follow the phase in small steps so it can be unwrapped.
  double travelled = 0, previous = p0;
  const long chunk = 10;
  long done = 0;
  while (done < steps) {
    for (long s = 0; s < chunk; ++s) fluid.step();
    done += chunk;
    mode(a1, p1);
    double d = p1 - previous;
    if (d > M_PI) d -= 2 * M_PI;
    if (d < -M_PI) d += 2 * M_PI;
    travelled += d;
    previous = p1;
  }
  Wave w;
  w.rate = std::log(a0 / a1) / double(done);
  w.speed = travelled / k / double(done);
  return w;
}

}  // namespace

std::vector<io::CheckResult> conservation(const io::ValidationOptions& options) {
  const std::string name = "conservation";
  const long steps = options.full ? 5000 : 1000;
  std::vector<io::CheckResult> out;
  out.push_back(boundCheck(name, "D3Q19 closed box with force: max |M(t)-M(0)|/M(0)", massDrift(steps, options.comm),
                           1e-12));
  out.push_back(boundCheck(name, "D3Q19 periodic box: max |P(t)-P(0)|/|P(0)|",
                           momentumDrift<D3Q19>(steps, {0, 0, 0}, options.comm), 1e-12));
  out.push_back(boundCheck(name, "D3Q27 periodic box: max |P(t)-P(0)|/|P(0)|",
                           momentumDrift<D3Q27>(steps, {0, 0, 0}, options.comm), 1e-12));
  out.push_back(boundCheck(name, "D3Q19 periodic box, Guo force: max |P(t)-P(0)-tNF|/(|P(0)|+tN|F|)",
                           momentumDrift<D3Q19>(steps, {2e-6, -1e-6, 3e-6}, options.comm), 1e-12));

  const Wave rest = shearWave(0.0, options.comm);
  const double U0 = 0.05;
  const Wave moving = shearWave(U0, options.comm);
  const double k = 2 * M_PI / 32, nu = 0.1 / 3;
  out.push_back(io::relativeCheck(name, "shear wave at rest: decay rate vs nu k^2 (rel.)", rest.rate, nu * k * k, 0.01));
  out.push_back(io::relativeCheck(name, "shear wave carried at U0=0.05: decay rate vs resting wave (rel.)",
                                  moving.rate, rest.rate, 0.01));
  out.push_back(io::relativeCheck(name, "shear wave carried at U0=0.05: phase speed vs U0 (rel.)", moving.speed, U0,
                                  0.01));
  return out;
}

}  // namespace velarium::lbm::validation
