// The passes that adjust a few cells between steps (inlet layer, wall
// function, sponge) run inside the even step, plane by plane, just before
// the kernel sweeps each plane (Fluid::step's plane hook). That must give
// bitwise the populations of running them as whole passes before the step,
// on any number of threads: in an even step the kernel reads and writes each
// cell's own slots only.
#include "lbm/ground/log_law_wall.hpp"
#include "lbm/inflow/inlet_layer.hpp"
#include "lbm/lattice.hpp"
#include "lbm/outflow/sponge_layer.hpp"
#include "lbm/solver/case_geometry.hpp"

#include <gtest/gtest.h>
#include <omp.h>

#include <cmath>

using namespace velarium::lbm;

namespace {

// A small tunnel: sheared inlet, pressure outlet with a sponge, rough ground
// with the wall function, slip sides and top.
FluidCase tunnel() {
  FluidCase c;
  c.blockSize = 8;
  c.cells = {24, 16, 16};
  c.unitsInput.dx = 1.0;
  c.unitsInput.viscosity = 1.5e-5;
  c.unitsInput.referenceVelocity = 10;
  c.unitsInput.mach = 0.1;
  c.min = {0, 0, 0};
  c.max = {24, 16, 16};
  FaceBoundary& in = c.faces[0];
  in.type = FaceType::Velocity;
  in.velocity = {10, 0, 0};
  in.profile = Profile::Wind;
  in.wind.referenceHeight = 4;
  in.wind.minimumHeight = 1;
  c.faces[1].type = FaceType::Pressure;
  c.faces[2].type = c.faces[3].type = c.faces[5].type = FaceType::Slip;
  c.faces[4].type = FaceType::Slip;  // the wall function's ground is a slip face
  return c;
}

enum class Passes { None, WholeBeforeStep, PlaneHook };

std::vector<double> run(Passes passes, int threads) {
  omp_set_num_threads(threads);
  const FluidCase c = tunnel();
  const ObstacleSet obstacles(c.obstacles, c.min, c.units().dx());
  Domain domain({{3, 2, 2}, 8, {false, false, false}}, MPI_COMM_SELF);
  Fluid<D3Q19, double> fluid(domain, {}, caseGeometry(c, obstacles));
  fluid.initialize([](const std::array<long, 3>& g, double& rho, std::array<double, 3>& u) {
    rho = 1 + 1e-3 * std::sin(0.5 * double(g[0]) + 0.3 * double(g[2]));
    u = {0.03 + 0.002 * std::cos(0.4 * double(g[1])), 0.001 * std::sin(0.6 * double(g[2])), 0};
  });
  const InletLayer<D3Q19, double> inlet(fluid, {0});
  const LogLawWall<D3Q19, double> ground(fluid, 4, 0.05);
  SpongeLayer<D3Q19, double> sponge(fluid, {SpongeFace{1, 6, 0.1}}, 1.0, {}, false);
  EXPECT_FALSE(inlet.empty());
  EXPECT_FALSE(ground.empty());
  EXPECT_FALSE(sponge.empty());
  const int n = fluid.shape().n;
  auto onPlane = [&](int lb, int z) {
    inlet.applyPlane(fluid, lb, z);
    ground.applyPlane(fluid, lb, z);
    sponge.applyPlane(fluid, lb, z);
  };
  for (int t = 0; t < 17; ++t) {
    sponge.prepare(fluid);
    if (passes == Passes::PlaneHook) {
      fluid.step(onPlane);
      continue;
    }
    if (passes == Passes::WholeBeforeStep && fluid.natural())
      for (int lb = 0; lb < int(fluid.blocks().size()); ++lb)
        for (int z = 1; z <= n; ++z) onPlane(lb, z);
    fluid.step();
  }
  std::vector<double> f;
  for (const auto& b : fluid.blocks()) f.insert(f.end(), b.f.data(), b.f.data() + b.f.size());
  return f;
}

}  // namespace

TEST(PlaneHook, PassesInsideTheStepAreBitwiseThePassesBeforeIt) {
  const auto none = run(Passes::None, 1);
  const auto whole = run(Passes::WholeBeforeStep, 1);
  const auto fused = run(Passes::PlaneHook, 1);
  const auto fusedTwoThreads = run(Passes::PlaneHook, 2);
  ASSERT_EQ(whole.size(), fused.size());
  // The passes change the flow (else the comparison below proves nothing).
  double changed = 0;
  for (std::size_t i = 0; i < whole.size(); ++i) changed = std::max(changed, std::abs(whole[i] - none[i]));
  EXPECT_GT(changed, 1e-5);
  for (std::size_t i = 0; i < whole.size(); ++i) {
    ASSERT_EQ(whole[i], fused[i]) << "value " << i;
    ASSERT_EQ(fused[i], fusedTwoThreads[i]) << "value " << i;
  }
}
