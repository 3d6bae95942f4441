// The passes that adjust a few cells between steps (inlet layer, wall
// function, sponge) run inside the even step, on each chunk the kernel has
// loaded, just before it collides it (Fluid::StepHooks::beforeNaturalChunk).
// That must give bitwise the populations of running them as whole passes
// before the step, on any number of threads, on the vector path (double,
// chunks of 8 in blocks of 8) and on the scalar path (float: chunks of 16
// cut to the row's 8): in an even step the kernel reads and writes each
// cell's own slots only.
#include "lbm/ground/log_law_wall.hpp"
#include "lbm/inflow/inlet_layer.hpp"
#include "lbm/kernel/stream_collide.hpp"
#include "lbm/lattice.hpp"
#include "lbm/outflow/sponge_layer.hpp"
#include "lbm/solver/case_geometry.hpp"

#include <gtest/gtest.h>
#include <omp.h>

#include <cmath>
#include <cstring>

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

// The tunnel's fluid on 3 x 2 x 2 blocks of 8^3, started from a smooth
// non-uniform state (sheared along y unless `uniformX`).
template <class Real = double>
struct TunnelFluid {
  explicit TunnelFluid(bool uniformX = false) {
    fluid.initialize([uniformX](const std::array<long, 3>& g, double& rho, std::array<double, 3>& u) {
      rho = 1 + 1e-3 * std::sin(0.5 * double(g[0]) + 0.3 * double(g[2]));
      u = {uniformX ? 0.03 : 0.03 + 0.002 * std::cos(0.4 * double(g[1])), 0.001 * std::sin(0.6 * double(g[2])), 0};
    });
  }
  FluidCase c = tunnel();
  ObstacleSet obstacles{c.obstacles, c.min, c.units().dx()};
  Domain domain{{{3, 2, 2}, 8, {false, false, false}}, MPI_COMM_SELF};
  Fluid<D3Q19, Real> fluid{domain, {}, caseGeometry(c, obstacles)};
};

enum class Passes { None, WholeBeforeStep, ChunkHook };

template <class Real>
std::vector<double> run(Passes passes, int threads) {
  omp_set_num_threads(threads);
  TunnelFluid<Real> tunnelFluid;
  auto& fluid = tunnelFluid.fluid;
  const InletLayer<D3Q19, Real> inlet(fluid, {0});
  const LogLawWall<D3Q19, Real> ground(fluid, 4, 0.05);
  SpongeLayer<D3Q19, Real> sponge(fluid, {SpongeFace{1, 6, 0.1}}, 1.0, {}, false);
  EXPECT_FALSE(inlet.empty());
  EXPECT_FALSE(ground.empty());
  EXPECT_FALSE(sponge.empty());
  const int n = fluid.shape().n;
  auto onPlane = [&](int lb, int z) {
    inlet.applyPlane(fluid, lb, z);
    ground.applyPlane(fluid, lb, z);
    sponge.applyPlane(fluid, lb, z);
  };
  const typename Fluid<D3Q19, Real>::ChunkHook onChunk = [&](int lb, std::size_t chunk, Real* f, int) {
    inlet.applyChunk(fluid, lb, chunk, f);
    ground.applyChunk(lb, chunk, f);
    sponge.applyChunk(fluid, lb, chunk, f);
  };
  for (int t = 0; t < 17; ++t) {
    sponge.prepare(fluid);
    if (passes == Passes::ChunkHook) {
      fluid.step(onChunk);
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

template <class Real>
void expectChunkPassesAreThePassesBeforeTheStep() {
  const auto none = run<Real>(Passes::None, 1);
  const auto whole = run<Real>(Passes::WholeBeforeStep, 1);
  const auto fused = run<Real>(Passes::ChunkHook, 1);
  const auto fusedTwoThreads = run<Real>(Passes::ChunkHook, 2);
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

TEST(PlaneHook, ChunkPassesInsideTheStepAreBitwiseThePassesBeforeItOnTheVectorPath) {
  expectChunkPassesAreThePassesBeforeTheStep<double>();
}

TEST(PlaneHook, ChunkPassesInsideTheStepAreBitwiseThePassesBeforeItOnTheScalarPath) {
  expectChunkPassesAreThePassesBeforeTheStep<float>();
}

namespace {

// What the next step's kernel reads for cell idx (its 19 populations), at the
// parity the fluid will have after the current step (oddNext: after an even
// step the populations sit in the neighbours' opposite slots).
std::vector<double> nextRead(const Block<double>& b, const BlockShape& s, std::ptrdiff_t idx, bool oddNext) {
  std::vector<double> f(D3Q19::Q);
  for (int i = 0; i < D3Q19::Q; ++i)
    f[i] = oddNext ? b.pop(D3Q19::opposite[i], s.cells)[idx - linkOffset<D3Q19>(s, i)] : b.pop(i, s.cells)[idx];
  return f;
}

}  // namespace

// The hook after swept planes (Fluid::SweptHook) sees, for the cells of plane
// z away from the block's x and y faces, exactly what the step leaves there,
// on both parities and with 1 or 2 threads: the immersed boundary reads its
// moments there, while the plane is in cache.
TEST(PlaneHook, SweptPlanesHoldTheirFinalPopulations) {
  // 5 threads split the 96 (block, plane) items inside blocks (2 would split between blocks).
  for (int threads : {1, 2, 5}) {
    omp_set_num_threads(threads);
    TunnelFluid<> tunnelFluid;
    auto& fluid = tunnelFluid.fluid;
    SpongeLayer<D3Q19, double> sponge(fluid, {SpongeFace{1, 6, 0.1}}, 1.0, {}, false);
    const auto& s = fluid.shape();
    const int n = s.n, nb = int(fluid.blocks().size());
    // Per (block, plane): what the hook saw, cell by cell (x, y in 2..n-1).
    std::vector<std::vector<double>> seen(std::size_t(nb) * (n + 1));
    long calls = 0, compared = 0;
    for (int t = 0; t < 6; ++t) {
      for (auto& v : seen) v.clear();
      const bool oddNext = fluid.natural();  // an even step leaves them in the neighbours
      sponge.prepare(fluid);
      Fluid<D3Q19, double>::StepHooks hooks;
      hooks.beforeNaturalChunk = [&](int lb, std::size_t chunk, double* f, int) {
        sponge.applyChunk(fluid, lb, chunk, f);
      };
      hooks.afterSwept = [&](int lb, int z) {
        ASSERT_GE(z, 2);
        ASSERT_LE(z, n - 1);
        auto& v = seen[std::size_t(lb) * (n + 1) + z];
        ASSERT_TRUE(v.empty()) << "plane called twice";
        for (int y = 2; y < n; ++y)
          for (int x = 2; x < n; ++x) {
            const auto f = nextRead(fluid.blocks()[lb], s, s.index(x, y, z), oddNext);
            v.insert(v.end(), f.begin(), f.end());
          }
      };
      fluid.step(hooks);
      for (int lb = 0; lb < nb; ++lb)
        for (int z = 2; z < n; ++z) {
          const auto& v = seen[std::size_t(lb) * (n + 1) + z];
          if (v.empty()) continue;
          ++calls;
          std::size_t k = 0;
          for (int y = 2; y < n; ++y)
            for (int x = 2; x < n; ++x) {
              const auto f = nextRead(fluid.blocks()[lb], s, s.index(x, y, z), oddNext);
              for (int i = 0; i < D3Q19::Q; ++i, ++k) {
                ASSERT_EQ(v[k], f[i]) << "block " << lb << " cell " << x << " " << y << " " << z << " i " << i;
                ++compared;
              }
            }
        }
    }
    // One thread: every plane 2..n-1 of every block; more: all but the
    // planes next to the ends of a thread's share (at most 2 per end).
    const long all = 6L * nb * (n - 2);
    if (threads == 1) {
      EXPECT_EQ(calls, all);
    } else {
      EXPECT_GE(calls, all - 6L * 2 * (threads - 1));
    }
    if (threads == 5) {
      EXPECT_LT(calls, all);  // the split inside blocks happened
    }
    EXPECT_GT(compared, 0);
  }
}

// Forces written plane by plane just before the kernel sweeps each plane
// (StepHooks::beforePlane, both parities) give bitwise the flow of forces
// written before the step, on 1, 2 and 5 threads.
TEST(PlaneHook, ForcesWrittenBeforeEachPlaneAreForcesBeforeTheStep) {
  auto run = [](bool perPlane, int threads) {
    omp_set_num_threads(threads);
    TunnelFluid<> tunnelFluid(true);
    auto& fluid = tunnelFluid.fluid;
    const auto& s = fluid.shape();
    const int n = s.n;
    for (int lb = 0; lb < int(fluid.blocks().size()); ++lb) fluid.force(lb);
    // A force that changes in time and space, written on one plane.
    long t = 0;
    auto writePlane = [&](int lb, int z) {
      double* F = fluid.force(lb);
      for (int y = 1; y <= n; ++y)
        for (int x = 1; x <= n; ++x) {
          const auto i = s.index(x, y, z);
          F[i] = 1e-5 * std::sin(0.3 * double(x + 2 * y + 3 * z + lb) + 0.7 * double(t));
          F[s.cells + i] = 1e-5 * std::cos(0.2 * double(x * y + z + t));
          F[2 * s.cells + i] = -2e-6 * double((x + z + t) % 3);
        }
    };
    for (t = 0; t < 6; ++t) {
      if (perPlane) {
        Fluid<D3Q19, double>::StepHooks hooks;
        hooks.beforePlane = writePlane;
        fluid.step(hooks);
      } else {
        for (int lb = 0; lb < int(fluid.blocks().size()); ++lb)
          for (int z = 1; z <= n; ++z) writePlane(lb, z);
        fluid.step();
      }
    }
    std::vector<double> f;
    for (const auto& b : fluid.blocks()) f.insert(f.end(), b.f.data(), b.f.data() + b.f.size());
    return f;
  };
  const auto before = run(false, 1);
  for (int threads : {1, 2, 5}) {
    const auto planes = run(true, threads);
    ASSERT_EQ(before.size(), planes.size());
    EXPECT_EQ(0, std::memcmp(before.data(), planes.data(), before.size() * sizeof(double))) << threads << " threads";
  }
}
