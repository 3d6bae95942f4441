// The same small case on the ranks of options.comm and on one rank
// (MPI_COMM_SELF, inside the same process), and on one and on two OpenMP
// threads, must give the same field (bitwise in practice; 1e-12 relative is
// the stated tolerance). The case touches every kind of exchange and
// boundary: 4 x 2 x 2 blocks of 8^3 with one block left out, walls in y, a
// parabolic velocity inlet with a transverse part at x = -1, a pressure
// outlet at x = 32, periodic in z, a wall obstacle, a Guo force on some
// blocks only, run for an odd number of steps so the populations sit in the
// swapped (odd) slots when compared.
#include "lbm/lattice.hpp"
#include "lbm/validation/checks.hpp"
#include "lbm/validation/support.hpp"

#include <omp.h>

#include <cmath>
#include <cstdio>
#include <string>

namespace velarium::lbm::validation {

namespace {

constexpr int kBlock = 8;
constexpr long kNx = 32, kNy = 16, kNz = 16;

bool omittedBlock(const std::array<int, 3>& b) { return b[0] == 3 && b[1] == 1 && b[2] == 1; }

CellType caseCellType(const std::array<long, 3>& c) {
  const bool channel = c[1] >= 0 && c[1] < kNy;
  if (c[0] < 0) return channel ? CellType::Velocity : CellType::Wall;
  if (c[0] >= kNx) return channel ? CellType::Pressure : CellType::Wall;
  if (!channel) return CellType::Wall;
  if (c[0] >= 8 && c[0] < 12 && c[1] >= 5 && c[1] < 10 && c[2] >= 4 && c[2] < 9) return CellType::Wall;
  if (omittedBlock({int(c[0] / kBlock), int(c[1] / kBlock), int(c[2] / kBlock)})) return CellType::Wall;
  return CellType::Fluid;
}

template <class L>
GlobalField runCase(MPI_Comm comm, const CollisionParams& cp, long steps) {
  const DomainSpec spec{{4, 2, 2}, kBlock, {false, false, true}};
  const Domain domain(spec, comm, [](const std::array<int, 3>& b) { return !omittedBlock(b); });
  Geometry geometry;
  geometry.cellType = caseCellType;
  geometry.boundaryValue = [](const std::array<long, 3>& c, long, std::array<double, 3>& u, double& rho) {
    const double s = double(c[1]) + 0.5;
    u = {0.2 * s * (kNy - s) / (kNy * kNy), 0, 0.01 * std::sin(2 * M_PI * double(c[2]) / kNz)};
    rho = 1.0;
  };
  Fluid<L, double> fluid(domain, cp, geometry);
  const int n = fluid.shape().n;
  for (std::size_t lb = 0; lb < fluid.blocks().size(); ++lb) {
    if (fluid.blocks()[lb].coord[0] != 1) continue;
    double* F = fluid.force(int(lb));
    const std::size_t cells = fluid.shape().cells;
    for (int z = 1; z <= n; ++z)
      for (int y = 1; y <= n; ++y)
        for (int x = 1; x <= n; ++x) {
          const auto i = fluid.shape().index(x, y, z);
          F[cells + i] = 2e-5 * std::cos(0.3 * (x + 2 * y + 3 * z));
          F[2 * cells + i] = 1e-5;
        }
  }
  fluid.initialize([](const std::array<long, 3>& c, double& rho, std::array<double, 3>& u) {
    rho = 1 + 1e-3 * std::sin(0.5 * double(c[0] + c[1]));
    u = {0.01, 0, 0};
  });
  for (long s = 0; s < steps; ++s) fluid.step();
  return gather(fluid);
}

std::vector<double> concat(const GlobalField& g) {
  std::vector<double> v;
  for (const auto* a : {&g.rho, &g.ux, &g.uy, &g.uz}) v.insert(v.end(), a->begin(), a->end());
  return v;
}

double maxSpeed(const GlobalField& g) {
  double m = 0;
  for (std::size_t i = 0; i < g.ux.size(); ++i)
    m = std::max(m, std::sqrt(g.ux[i] * g.ux[i] + g.uy[i] * g.uy[i] + g.uz[i] * g.uz[i]));
  return m;
}

template <class L>
void compare(const std::string& tag, const CollisionParams& cp, long steps, MPI_Comm comm,
             std::vector<io::CheckResult>& out) {
  const std::string name = "parallel-identity";
  int ranks = 1;
  MPI_Comm_size(comm, &ranks);
  const int threads = omp_get_max_threads();

  // On the given ranks with the current threads, then alone.
  const auto many = runCase<L>(comm, cp, steps);
  omp_set_num_threads(1);
  const auto one = runCase<L>(MPI_COMM_SELF, cp, steps);
  omp_set_num_threads(2);
  const auto two = runCase<L>(MPI_COMM_SELF, cp, steps);
  omp_set_num_threads(threads);

  char speed[32];
  std::snprintf(speed, sizeof speed, "%.3g", maxSpeed(one));
  double rankDiff = maxRelativeDifference(concat(many), concat(one));
  double threadDiff = maxRelativeDifference(concat(two), concat(one));
  // Every rank compared its own copy; report the worst.
  MPI_Allreduce(MPI_IN_PLACE, &rankDiff, 1, MPI_DOUBLE, MPI_MAX, comm);
  MPI_Allreduce(MPI_IN_PLACE, &threadDiff, 1, MPI_DOUBLE, MPI_MAX, comm);
  out.push_back(boundCheck(name,
                           tag + " " + std::to_string(ranks) + " rank(s) vs 1 rank, rho,u max rel. diff (max |u| " +
                               speed + ")",
                           rankDiff, 1e-12));
  out.push_back(boundCheck(name, tag + " 2 threads vs 1 thread, rho,u max rel. diff", threadDiff, 1e-12));
}

}  // namespace

std::vector<io::CheckResult> parallelIdentity(const io::ValidationOptions& options) {
  std::vector<io::CheckResult> out;
  const long steps = options.full ? 1001 : 301;
  CollisionParams trt;
  trt.model = CollisionModel::TRT;
  trt.tau = 0.6;
  compare<D3Q19>("D3Q19 TRT", trt, steps, options.comm, out);
  CollisionParams reg;
  reg.model = CollisionModel::Regularized;
  reg.tau = 0.55;
  reg.les = true;
  compare<D3Q27>("D3Q27 regularized+LES", reg, steps, options.comm, out);
  return out;
}

}  // namespace velarium::lbm::validation
