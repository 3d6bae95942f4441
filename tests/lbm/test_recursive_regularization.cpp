// Recursive regularization (CollisionParams::recursive): the third-order
// terms change neither mass, momentum nor stress, so a shear wave decays
// at nu k^2 as with the plain regularized model, at rest and carried by a
// uniform flow across it, where it restores the Galilean invariance of
// the viscosity that the plain model loses at O(U^2), on D3Q19 and D3Q27.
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

// Decay rate per step of u_y = A sin(k (x - U t)), fitted over about a
// quarter of its e-folding time after a short start.
template <class L>
double shearWaveDecay(const CollisionParams& cp, double carry) {
  const Domain domain({{kN / 8, 1, 1}, 8, {true, true, true}}, MPI_COMM_WORLD);
  Geometry geometry;
  geometry.cellType = [](const std::array<long, 3>&) { return CellType::Fluid; };
  Fluid<L, double> fluid(domain, cp, geometry);
  const double k = 2 * M_PI / kN, A = 0.005;
  fluid.initialize([&](const std::array<long, 3>& c, double& rho, std::array<double, 3>& u) {
    rho = 1;
    u = {carry, A * std::sin(k * double(c[0])), 0};
  });
  // Amplitude of the mode: |sum u_y e^{i k x}| (the wave travels with U).
  auto amplitude = [&] {
    const auto [s, c] = velarium::lbm::validation::shearWaveSums(velarium::lbm::validation::gather(fluid), k);
    return std::hypot(s, c);
  };
  const double nu = (cp.tau - 0.5) / 3, expected = nu * k * k;
  const long span = long(0.25 / expected), start = 50;
  while (fluid.time() < start) fluid.step();
  const double a0 = amplitude();
  while (fluid.time() < start + span) fluid.step();
  return std::log(a0 / amplitude()) / double(span);
}

template <class L>
double viscosityRatio(bool recursive, double carry) {
  CollisionParams cp;
  cp.model = CollisionModel::Regularized;
  cp.recursive = recursive;
  cp.tau = 0.6;
  const double k = 2 * M_PI / kN, expected = (cp.tau - 0.5) / 3 * k * k;
  return shearWaveDecay<L>(cp, carry) / expected;
}

template <class L>
void expectViscosity(bool recursive, double carry, double tolerance) {
  CollisionParams cp;
  cp.model = CollisionModel::Regularized;
  cp.recursive = recursive;
  cp.tau = 0.6;
  const double k = 2 * M_PI / kN, expected = (cp.tau - 0.5) / 3 * k * k;
  const double rate = shearWaveDecay<L>(cp, carry);
  std::printf("%s %s, carried at %.2f: decay %.6e per step, nu k^2 %.6e, ratio %.4f\n", L::name,
              recursive ? "recursive" : "regularized", carry, rate, expected, rate / expected);
  EXPECT_NEAR(rate / expected, 1.0, tolerance) << L::name << (recursive ? " recursive" : " regularized") << " at U "
                                               << carry;
}

}  // namespace

TEST(RecursiveRegularization, ShearWaveDecaysAtTheViscosityAtRest) {
  expectViscosity<D3Q19>(true, 0, 0.01);
  expectViscosity<D3Q27>(true, 0, 0.01);
  expectViscosity<D3Q19>(false, 0, 0.01);
}

TEST(RecursiveRegularization, ShearWaveDecaysAtTheViscosityWhenCarried) {
  // Carried across its wave vector at lattice Mach 0.17: the plain model's
  // viscosity is off by O(U^2) (measured -3 % on D3Q19), the third-order
  // terms remove that (measured +0.05 %).
  expectViscosity<D3Q19>(true, 0.1, 0.005);
  expectViscosity<D3Q27>(true, 0.1, 0.005);
  const double plain = viscosityRatio<D3Q19>(false, 0.1), recursive = viscosityRatio<D3Q19>(true, 0.1);
  std::printf("D3Q19 carried at 0.10: viscosity ratio plain %.4f, recursive %.4f\n", plain, recursive);
  EXPECT_LT(std::abs(recursive - 1), std::abs(plain - 1) / 10);
}
