#include "ibm/validation/moving_plate.hpp"

#include "ibm/forcing.hpp"
#include "ibm/validation/plate.hpp"
#include "lbm/lattice.hpp"

#include <cmath>
#include <cstring>
#include <numbers>

namespace velarium::ibm {

namespace {

using L = lbm::D3Q19;

lbm::Geometry allFluid() {
  return {[](const std::array<long, 3>&) { return lbm::CellType::Fluid; }, {}, false, {}};
}

// A plate of 8 x 8 cells tilted by 0.4 rad about z, moved rigidly.
Surface tiltedPlate(const std::array<double, 3>& shift) {
  Surface s = plateX(0, -4, 4, -4, 4);
  const double c = std::cos(0.4), sn = std::sin(0.4);
  for (auto& p : s.nodes) p = {8.3 + c * p[0] - sn * p[1] + shift[0], 8.1 + sn * p[0] + c * p[1] + shift[1],
                               8.2 + p[2] + shift[2]};
  return s;
}

double norm(const std::array<double, 3>& a) { return std::sqrt(a[0] * a[0] + a[1] * a[1] + a[2] * a[2]); }

// Force history of a plate in a periodic 16^3 box (2 x 2 x 2 blocks, so it
// crosses block and rank faces) at rest or in uniform flow u0, moving with
// x(t) = u t + A sin(2 pi t / T) e_x.
std::vector<std::array<double, 3>> history(MPI_Comm comm, const std::array<double, 3>& u0,
                                           const std::array<double, 3>& u, double A, double T, int steps) {
  lbm::Domain domain({{2, 2, 2}, 8, {true, true, true}}, comm);
  lbm::Fluid<L, double> fluid(domain, {}, allFluid());
  fluid.initialize([&](const std::array<long, 3>&, double& rho, std::array<double, 3>& v) {
    rho = 1;
    v = u0;
  });
  Forcing<L, double> forcing(domain, {KernelType::Peskin4, 4});
  Markers markers(tiltedPlate({0, 0, 0}), 0.8);
  std::vector<std::array<double, 3>> f;
  for (int t = 0; t < steps; ++t) {
    const double w = 2 * std::numbers::pi / T;
    Surface s = tiltedPlate({u[0] * t + A * std::sin(w * t), u[1] * t, u[2] * t});
    s.velocities.assign(s.nodes.size(), {u[0] + A * w * std::cos(w * t), u[1], u[2]});
    markers.update(s);
    fluid.clearForces();
    f.push_back(forcing.apply(fluid, markers).lagrangianForce);
    fluid.step();
  }
  return f;
}

}  // namespace

std::vector<io::CheckResult> galileanPlate(const io::ValidationOptions& options) {
  const int steps = options.full ? 400 : 100;
  const std::array<double, 3> u0{0.05, 0.02, -0.01};
  // Reference: the same plate held at rest in that flow.
  const auto rest = history(options.comm, u0, {0, 0, 0}, 0, 1, 1);
  const auto moving = history(options.comm, u0, u0, 0, 1, steps);
  double worst = 0;
  for (const auto& f : moving) worst = std::max(worst, norm(f));
  const double ratio = worst / norm(rest[0]);
  return {{"ibm_galilean", "max |force| moving with the flow / |force| at rest", ratio, 0, ratio, 1e-9,
           ratio <= 1e-9}};
}

std::vector<io::CheckResult> oscillatingPlate(const io::ValidationOptions& options) {
  const double T = 100, A = 1.5;
  const int periods = options.full ? 8 : 4;
  const int steps = int(T) * periods;
  const auto all = history(options.comm, {0, 0, 0}, {0, 0, 0}, A, T, steps);
  const auto one = history(MPI_COMM_SELF, {0, 0, 0}, {0, 0, 0}, A, T, steps);
  bool same = std::memcmp(all.data(), one.data(), all.size() * sizeof(all[0])) == 0;
  // Every rank must agree, and rank 0's single-rank run must match everyone's.
  int ok = same, allOk = 0;
  MPI_Allreduce(&ok, &allOk, 1, MPI_INT, MPI_MIN, options.comm);
  int ranks = 1;
  MPI_Comm_size(options.comm, &ranks);
  io::CheckResult bitwise{"ibm_oscillating_plate",
                          "force history on " + std::to_string(ranks) + " ranks differs from 1 rank (bitwise)",
                          double(!allOk), 0, double(!allOk), 0, allOk == 1};
  // Periodic after the start-up: compare the last period with the one before.
  double diff = 0, peak = 0;
  for (int t = steps - int(T); t < steps; ++t) {
    diff = std::max(diff, std::abs(all[t][0] - all[t - int(T)][0]));
    peak = std::max(peak, std::abs(all[t][0]));
  }
  const double tol = 0.02;
  io::CheckResult periodic{"ibm_oscillating_plate", "max |Fx(t) - Fx(t-T)| / max |Fx| over the last period",
                           diff / peak, 0, diff / peak, tol, diff / peak <= tol};
  return {bitwise, periodic};
}

std::vector<io::CheckResult> forceIdentity(const io::ValidationOptions& options) {
  lbm::Domain domain({{2, 2, 2}, 8, {true, false, true}}, options.comm);
  lbm::Fluid<L, double> fluid(domain, {}, allFluid());
  fluid.initialize([](const std::array<long, 3>& c, double& rho, std::array<double, 3>& u) {
    const double y = c[1] + 0.5;
    rho = 1;
    u = {0.03 * y * (16 - y) / 64, 0.005 * std::cos(0.3 * c[2]), 0};
  });
  Forcing<L, double> forcing(domain, {KernelType::Peskin4, 4});
  // Reaching down to the wall y = 0, where the kernel is renormalized.
  Surface s = tiltedPlate({0, -3.6, 0});
  Markers markers(s, 0.7);
  fluid.clearForces();
  const auto rep = forcing.apply(fluid, markers);
  double diff = 0;
  for (int d = 0; d < 3; ++d) diff = std::max(diff, std::abs(rep.eulerianForce[d] - rep.lagrangianForce[d]));
  const double rel = diff / norm(rep.lagrangianForce);
  return {{"ibm_force_identity", "|sum Eulerian - sum Lagrangian force| / |sum Lagrangian|", rel, 0, rel, 1e-12,
           rel <= 1e-12}};
}

}  // namespace velarium::ibm
