// The regularized model's own bulk relaxation (CollisionParams::bulkTau):
// a standing sound wave in a periodic box loses its acoustic energy at the
// rate of linearized Navier-Stokes, k^2 ((4/3) nu + nu_b), with
// nu = (tau - 1/2)/3 and nu_b = (2/9)(tauBulk - 1/2) (or (2/3) nu, the
// lattice's own, when bulkTau = 0), and a shear wave is left alone (its
// stress has a trace only at second order in its amplitude).
#include "lbm/fluid.hpp"
#include "lbm/lattice.hpp"
#include "lbm/validation/support.hpp"

#include <gtest/gtest.h>
#include <mpi.h>

#include <cmath>
#include <cstdio>

using namespace velarium::lbm;

namespace {

constexpr int kN = 64;

template <class L>
Fluid<L, double> standingSoundWave(const Domain& domain, const CollisionParams& cp, double amplitude) {
  Geometry geometry;
  geometry.cellType = [](const std::array<long, 3>&) { return CellType::Fluid; };
  Fluid<L, double> fluid(domain, cp, geometry);
  const double k = 2 * M_PI / kN;
  fluid.initialize([&](const std::array<long, 3>& c, double& rho, std::array<double, 3>& u) {
    rho = 1 + amplitude * std::sin(k * double(c[0]));
    u = {0, 0, 0};
  });
  return fluid;
}

// Acoustic energy of the wave: c_s^2 rho'^2 + u^2 summed over the box.
template <class L>
double acousticEnergy(const Fluid<L, double>& fluid) {
  const auto g = velarium::lbm::validation::gather(fluid);
  double e = 0;
  for (std::size_t i = 0; i < g.rho.size(); ++i)
    e += (g.rho[i] - 1) * (g.rho[i] - 1) / 3 + g.ux[i] * g.ux[i] + g.uy[i] * g.uy[i] + g.uz[i] * g.uz[i];
  return e;
}

// Fitted decay rate of the energy per step, over about one e-folding time
// after a tenth of one (the start has no non-equilibrium stress).
template <class L>
double energyDecayRate(const CollisionParams& cp, double expected) {
  const Domain domain({{kN / 8, 1, 1}, 8, {true, true, true}}, MPI_COMM_WORLD);
  auto fluid = standingSoundWave<L>(domain, cp, 1e-4);
  const long eFold = long(1.0 / expected), every = 4;
  while (fluid.time() < eFold / 10) fluid.step();
  double st = 0, sa = 0, stt = 0, sta = 0;
  int n = 0;
  for (long t = 0; t <= eFold; t += every) {
    if (t > 0)
      for (int s = 0; s < every; ++s) fluid.step();
    const double a = std::log(acousticEnergy(fluid)), tt = double(fluid.time());
    st += tt;
    sa += a;
    stt += tt * tt;
    sta += tt * a;
    ++n;
  }
  return -(n * sta - st * sa) / (n * stt - st * st);
}

template <class L>
void expectSoundAttenuation(double tau, double bulkTau) {
  CollisionParams cp;
  cp.model = CollisionModel::Regularized;
  cp.tau = tau;
  cp.bulkTau = bulkTau;
  const double k = 2 * M_PI / kN, nu = (tau - 0.5) / 3;
  const double nuBulk = bulkTau > 0 ? 2.0 / 9 * (bulkTau - 0.5) : 2.0 / 3 * nu;
  const double expected = k * k * (4.0 / 3 * nu + nuBulk);
  const double rate = energyDecayRate<L>(cp, expected);
  std::printf("%s tau %.7g bulkTau %g: energy decay %.6e per step, Navier-Stokes %.6e, ratio %.4f\n", L::name, tau,
              bulkTau, rate, expected, rate / expected);
  // The lattice's dispersion at 64 cells per wavelength and the energy's
  // small oscillation at twice the sound frequency: measured within 0.5 %.
  EXPECT_NEAR(rate / expected, 1.0, 0.01) << L::name << " tau " << tau << " bulkTau " << bulkTau << ": rate " << rate
                                          << " per step, Navier-Stokes " << expected;
}

}  // namespace

TEST(BulkViscosity, StandardRegularizedModelHasTwoThirdsOfTheShearViscosity) {
  expectSoundAttenuation<D3Q19>(0.6, 0);
  expectSoundAttenuation<D3Q27>(0.6, 0);
}

TEST(BulkViscosity, OwnBulkRelaxationDampsSoundAsNavierStokes) {
  for (double bulkTau : {0.8, 1.0, 1.5}) {
    expectSoundAttenuation<D3Q19>(0.55, bulkTau);
    expectSoundAttenuation<D3Q27>(0.55, bulkTau);
  }
  // Near tau = 1/2 (the wind cases): sound is damped by the bulk part alone.
  expectSoundAttenuation<D3Q19>(0.5 + 1e-6, 1.0);
}

TEST(BulkViscosity, LeavesAShearWaveAlone) {
  // A shear wave u_y(x) has no trace in its stress to first order in its
  // amplitude U = 0.01: its decay is the same with and without the bulk
  // rate to about U^2 (measured: 2e-8 of the wave after 500 steps).
  auto run = [](double bulkTau) {
    CollisionParams cp;
    cp.model = CollisionModel::Regularized;
    cp.tau = 0.6;
    cp.bulkTau = bulkTau;
    const Domain domain({{kN / 8, 1, 1}, 8, {true, true, true}}, MPI_COMM_WORLD);
    Geometry geometry;
    geometry.cellType = [](const std::array<long, 3>&) { return CellType::Fluid; };
    Fluid<D3Q19, double> fluid(domain, cp, geometry);
    const double k = 2 * M_PI / kN;
    fluid.initialize([&](const std::array<long, 3>& c, double& rho, std::array<double, 3>& u) {
      rho = 1;
      u = {0, 0.01 * std::sin(k * double(c[0])), 0};
    });
    for (int s = 0; s < 500; ++s) fluid.step();
    return velarium::lbm::validation::gather(fluid);
  };
  const auto a = run(0), b = run(1.0);
  double largest = 0, diff = 0;
  for (std::size_t i = 0; i < a.uy.size(); ++i) {
    largest = std::max(largest, std::abs(a.uy[i]));
    diff = std::max(diff, std::abs(a.uy[i] - b.uy[i]));
  }
  EXPECT_GT(largest, 1e-3);  // the wave is still there
  EXPECT_LT(diff, 1e-6 * largest);
}
