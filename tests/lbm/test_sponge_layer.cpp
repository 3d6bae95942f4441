// The sponge layer evaluates a time-dependent target once per transverse
// position when the target does not vary along the sponge's axis, and that
// gives bitwise the populations of evaluating it in every layer cell.
#include "lbm/lattice.hpp"
#include "lbm/outflow/sponge_layer.hpp"

#include <gtest/gtest.h>

#include <cmath>

using namespace velarium::lbm;

namespace {

struct SpongeRun {
  std::vector<double> f;
  long calls = 0;  // target evaluations in all
};

SpongeRun run(int uniformAxis) {
  Domain domain({{2, 1, 1}, 8, {true, true, true}}, MPI_COMM_SELF);
  Fluid<D3Q19, double> fluid(domain, {}, {[](const std::array<long, 3>&) { return CellType::Fluid; }, {}, false, {}});
  fluid.initialize([](const std::array<long, 3>& c, double& rho, std::array<double, 3>& u) {
    rho = 1 + 1e-3 * std::sin(0.7 * c[0] + 0.3 * c[1]);
    u = {0.04 + 0.01 * std::cos(0.5 * c[2]), 0.005 * std::sin(0.4 * c[0]), 0};
  });
  SpongeRun r;
  // A gusty sheared inlet: depends on y, z and t only.
  auto inlet = [&r](const std::array<long, 3>& c, long t, std::array<double, 3>& u) {
    ++r.calls;
    u = {0.05 * (1 + 0.01 * double(t)) * (1 + 0.02 * double(c[2])), 0.001 * double(c[1]), 0};
    return true;
  };
  SpongeLayer<D3Q19, double> sponge(fluid, {SpongeFace{1, 6, 0.1}}, 1.0, inlet, true, uniformAxis);
  for (int t = 0; t < 12; ++t) {
    sponge.prepare(fluid);
    fluid.step([&](int lb, std::size_t chunk, double* f, int) {
      sponge.applyChunk(fluid, lb, chunk, f);
    });
  }
  for (const auto& b : fluid.blocks()) r.f.insert(r.f.end(), b.f.data(), b.f.data() + b.f.size());
  return r;
}

}  // namespace

TEST(SpongeLayer, TargetOncePerTransversePositionIsBitwiseTheSame) {
  const SpongeRun perCell = run(-1), perPosition = run(0);
  ASSERT_EQ(perCell.f.size(), perPosition.f.size());
  for (std::size_t i = 0; i < perCell.f.size(); ++i) ASSERT_EQ(perCell.f[i], perPosition.f[i]) << "value " << i;
  // Refreshed at set-up (t = 0) and before the steps at t = 4 and 8 (12
  // steps): 6 x 8 x 8 layer cells, 8 x 8 positions.
  EXPECT_EQ(perCell.calls, 3 * 6 * 8 * 8);
  EXPECT_EQ(perPosition.calls, 3 * 8 * 8);
}
