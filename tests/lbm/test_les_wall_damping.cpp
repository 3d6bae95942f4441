// Wall damping of the Smagorinsky model (lbm/les/): for a known uniform
// shear stress, the eddy viscosity the kernel realises in one collision,
// nu_t = (tau_eff - tau)/3, must follow nu_t = l(d)^2 |S| with the
// Mason-Thomson 1/l^2 = 1/(C_s dx)^2 + 1/(kappa d)^2, or Van Driest's
// l = C_s dx (1 - exp(-d u_tau/(nu A+))), near the ground and near an
// obstacle, and be the plain Smagorinsky (C_s dx)^2 |S| far from both.
//
// An even AA step is a collision alone (each cell reads and writes its own
// populations, post-collision f_i lands in slot opp(i)), so a field of pure
// non-equilibrium f_i - w_i = 9 w_i c_ix c_iz P (zero mass and momentum,
// Pi^neq_xz = P) comes back as (1 - omega_eff) times itself with BGK: omega_eff
// per cell, tau_eff = 1/omega_eff, and |S| = 2 |S_xz| = 3 |P| / tau_eff from
// Pi^neq = -2 rho c_s^2 tau_eff S.
#include "lattice_units_box.hpp"
#include "lbm/lattice.hpp"
#include "lbm/les/wall_damping_law.hpp"
#include "lbm/solver/case_fluid.hpp"

#include <gtest/gtest.h>
#include <mpi.h>

#include <cmath>

namespace velarium::lbm {
namespace {

using Law = LesWallDamping::Law;

FluidCase shearBox(Law law, double frictionVelocity = 0) {
  FluidCase c = test::latticeUnitsBox({16, 16, 96}, 16, CollisionModel::BGK);
  c.collision.les = true;
  c.collision.smagorinsky = 0.14;
  c.lesWallDamping.law = law;
  c.lesWallDamping.exponent = 2;
  c.lesWallDamping.frictionVelocity = frictionVelocity;
  c.faces[0].type = c.faces[1].type = FaceType::Periodic;
  c.faces[2].type = c.faces[3].type = FaceType::Periodic;
  c.faces[4].type = FaceType::Wall;  // smooth ground: z0 = 0
  c.faces[5].type = FaceType::Slip;
  Obstacle box;
  box.name = "box";
  box.kind = ObstacleKind::Box;
  box.lower = {4, 4, 40};
  box.upper = {12, 12, 48};
  c.obstacles = {box};
  return c;
}

// Effective relaxation time in every interior cell after one collision of
// the uniform shear stress P; -1 for non-fluid cells. Indexed by global cell.
std::vector<double> effectiveTau(const FluidCase& c, double P) {
  CaseFluid<D3Q19, double> solver(c, MPI_COMM_SELF);
  auto& fluid = solver.lattice();
  const auto& s = fluid.shape();
  using L = D3Q19;
  for (auto& b : fluid.blocks())
    for (int i = 0; i < L::Q; ++i) {
      double* f = b.pop(i, s.cells);
      for (std::size_t k = 0; k < s.cells; ++k) f[k] = 9 * L::w[i] * L::c[i][0] * L::c[i][2] * P;
    }
  fluid.step();  // even: collision only
  std::vector<double> tau(std::size_t(c.cells[0] * c.cells[1] * c.cells[2]), -1.0);
  const int n = s.n;
  for (const auto& b : fluid.blocks())
    for (int z = 1; z <= n; ++z)
      for (int y = 1; y <= n; ++y)
        for (int x = 1; x <= n; ++x) {
          const auto idx = s.index(x, y, z);
          if (CellType(b.type[idx]) != CellType::Fluid) continue;
          // Direction (1, 0, 1): its post-collision value sits in its opposite's slot.
          int i = 0;
          while (!(L::c[i][0] == 1 && L::c[i][1] == 0 && L::c[i][2] == 1)) ++i;
          const double pre = 9 * L::w[i] * P, post = b.pop(L::opposite[i], s.cells)[idx];
          const long gx = long(b.coord[0]) * n + x - 1, gy = long(b.coord[1]) * n + y - 1,
                     gz = long(b.coord[2]) * n + z - 1;
          tau[std::size_t((gz * c.cells[1] + gy) * c.cells[0] + gx)] = 1 / (1 - post / pre);
        }
  return tau;
}

double mixingLength(double d) {  // the law, written out: 1/l^2 = 1/(C_s dx)^2 + 1/(kappa d)^2
  return 1 / std::sqrt(1 / (0.14 * 0.14) + 1 / std::pow(0.41 * d, 2));
}

TEST(LesWallDamping, EddyViscosityFollowsTheMixingLengthBlend) {
  const double P = 0.01;
  const FluidCase c = shearBox(Law::MasonThomson);
  const double tau0 = c.collision.tau;
  const auto tau = effectiveTau(c, P);
  auto at = [&](long x, long y, long z) { return tau[std::size_t((z * 16 + y) * 16 + x)]; };
  // nu_t / (l^2 |S|) for a cell at distance d from the nearest wall (l = C_s without one).
  auto ratio = [&](double t, double l) { return ((t - tau0) / 3) / (l * l * 3 * P / t); };
  // Ground rows (vector path), distance z + 1/2 from the halfway wall plane.
  for (long z : {0L, 1L, 2L, 4L, 8L, 15L}) {
    const double r = ratio(at(3, 2, z), mixingLength(z + 0.5));
    EXPECT_NEAR(r, 1.0, 1e-9) << "ground, z = " << z;
  }
  // The first cell is damped clearly: l^2 / (C_s dx)^2 = 0.682 at d = 1/2.
  EXPECT_LT(at(3, 2, 0) - tau0, 0.75 * (at(1, 1, 85) - tau0));
  // Beside the box, 1.5 cells from a side face (a row through the box: cell by cell).
  EXPECT_NEAR(ratio(at(13, 8, 44), mixingLength(1.5)), 1.0, 1e-9);
  // Above the box, 1.5 cells from its top face (a fluid row: vector path).
  EXPECT_NEAR(ratio(at(8, 8, 49), mixingLength(1.5)), 1.0, 1e-9);
  // Far from both (block without a damping field): plain Smagorinsky.
  EXPECT_NEAR(ratio(at(1, 1, 85), 0.14), 1.0, 1e-12);
  // Off: plain Smagorinsky beside the ground too.
  const auto plain = effectiveTau(shearBox(Law::None), P);
  EXPECT_NEAR(ratio(plain[std::size_t((0 * 16 + 2) * 16 + 3)], 0.14), 1.0, 1e-12);
}

TEST(LesWallDamping, EddyViscosityFollowsVanDriest) {
  const double P = 0.01;
  // u_tau such that one cell is 4 wall units (nu = 1/30 lattice, dx = 1):
  // the first cell at y+ = 2, damped to (1 - exp(-2/26))^2 = 0.0055.
  const double nu = 0.1 / 3, yPlusPerCell = 4;
  const FluidCase c = shearBox(Law::VanDriest, yPlusPerCell * nu);
  const double tau0 = c.collision.tau;
  const auto tau = effectiveTau(c, P);
  auto at = [&](long x, long y, long z) { return tau[std::size_t((z * 16 + y) * 16 + x)]; };
  auto ratio = [&](double t, double l) { return ((t - tau0) / 3) / (l * l * 3 * P / t); };
  auto length = [&](double d) { return 0.14 * (1 - std::exp(-d * yPlusPerCell / 26)); };  // the law, written out
  for (long z : {0L, 1L, 3L, 8L, 15L}) EXPECT_NEAR(ratio(at(3, 2, z), length(z + 0.5)), 1.0, 1e-9) << "ground, z = " << z;
  EXPECT_NEAR(ratio(at(13, 8, 44), length(1.5)), 1.0, 1e-9);  // beside the box
  EXPECT_NEAR(ratio(at(8, 8, 49), length(1.5)), 1.0, 1e-9);   // above it
  // 37.7 cells from the box's top edge (y+ = 151), 85.5 from the ground: (1 - e^-5.8)^2, 0.6 % below plain.
  EXPECT_NEAR(ratio(at(1, 1, 85), length(std::hypot(2.5, 2.5, 37.5))), 1.0, 1e-9);
  // The first cell's eddy viscosity is nearly gone, far less than Mason-Thomson's 0.68.
  EXPECT_LT(at(3, 2, 0) - tau0, 0.01 * (at(1, 1, 85) - tau0));
}

TEST(LesWallDamping, VanDriestScaleGoesToTheLimits) {
  EXPECT_NEAR(vanDriestScale(1e4, 26), 1.0, 1e-15);
  EXPECT_NEAR(vanDriestScale(1e-6, 26), std::pow(1e-6 / 26, 2), 1e-22);  // (y+/A+)^2 at the wall
  EXPECT_NEAR(vanDriestScale(26, 26), std::pow(1 - std::exp(-1.0), 2), 1e-15);
}

TEST(LesWallDamping, ScaleGoesToTheLimits) {
  // Far from walls the Smagorinsky length, at the wall the log-law length kappa d.
  EXPECT_NEAR(masonThomsonScale(0.14, 1e6, 2), 1.0, 1e-10);
  const double d = 1e-3, l = 1 / std::sqrt(1 / (0.14 * 0.14) + 1 / std::pow(0.41 * d, 2));
  EXPECT_NEAR(masonThomsonScale(0.14, 0.41 * d, 2), std::pow(l / 0.14, 2), 1e-15);
  EXPECT_NEAR(std::sqrt(masonThomsonScale(0.14, 0.41 * d, 2)) * 0.14 / (0.41 * d), 1.0, 1e-4);
  // Larger n switches more sharply: at equal lengths l = 2^(-1/n) C_s dx.
  EXPECT_NEAR(masonThomsonScale(1, 1, 2), 0.5, 1e-15);
  EXPECT_NEAR(masonThomsonScale(1, 1, 4), std::pow(2.0, -0.5), 1e-15);
}

}  // namespace
}  // namespace velarium::lbm
