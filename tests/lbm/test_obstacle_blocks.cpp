// Blocks that lie entirely inside an obstacle are not allocated (issue 4):
// a sphere of radius 14 cells in a periodic 48 x 32 x 32 box of 8^3 blocks
// covers the 8 blocks around its centre. The allocated blocks, summed over
// the ranks, must be exactly those with a cell centre outside the sphere
// (counted here from the sphere's equation), and the flow around it (halfway
// walls, so mass is exactly conserved) must keep its mass to round-off:
// the missing blocks take part in nothing. Run on 1 and 2 ranks.
#include "lattice_units_box.hpp"
#include "lbm/lattice.hpp"
#include "lbm/solver/case_fluid.hpp"

#include <gtest/gtest.h>
#include <mpi.h>

#include <cmath>

namespace velarium::lbm {
namespace {

FluidCase sphereInPeriodicBox() {
  FluidCase c = test::latticeUnitsBox({48, 32, 32}, 8, CollisionModel::TRT);
  for (auto& f : c.faces) f.type = FaceType::Periodic;
  c.initialVelocity = {0.05, 0.01, 0};
  Obstacle sphere;
  sphere.name = "sphere";
  sphere.kind = ObstacleKind::Sphere;
  sphere.center = {24, 16, 16};
  sphere.radius = 14;
  sphere.interpolated = false;
  c.obstacles = {sphere};
  return c;
}

// Blocks with at least one cell centre outside the sphere, from its equation.
long blocksWithFluid(const FluidCase& c) {
  const auto& s = c.obstacles[0];
  long count = 0;
  const int n = c.blockSize;
  for (int bz = 0; bz < c.cells[2] / n; ++bz)
    for (int by = 0; by < c.cells[1] / n; ++by)
      for (int bx = 0; bx < c.cells[0] / n; ++bx) {
        bool fluid = false;
        for (int z = 0; z < n && !fluid; ++z)
          for (int y = 0; y < n && !fluid; ++y)
            for (int x = 0; x < n && !fluid; ++x)
              fluid = std::hypot(bx * n + x + 0.5 - s.center[0], by * n + y + 0.5 - s.center[1],
                                 bz * n + z + 0.5 - s.center[2]) >= s.radius;
        count += fluid;
      }
  return count;
}

TEST(ObstacleBlocks, BlocksInsideAnObstacleAreNotAllocated) {
  const FluidCase c = sphereInPeriodicBox();
  CaseFluid<D3Q19, double> solver(c, MPI_COMM_WORLD);
  long local = long(solver.lattice().blocks().size()), total = 0;
  MPI_Allreduce(&local, &total, 1, MPI_LONG, MPI_SUM, MPI_COMM_WORLD);
  const long all = (48 / 8) * (32 / 8) * (32 / 8);
  EXPECT_EQ(total, blocksWithFluid(c));
  EXPECT_EQ(all - total, 8);  // the eight blocks around the centre

  const double m0 = solver.lattice().totals()[0];
  for (int s = 0; s < 200; ++s) solver.step();
  const auto t = solver.lattice().totals();
  EXPECT_NEAR(t[0], m0, 1e-12 * m0);
  EXPECT_TRUE(std::isfinite(t[1]) && t[1] > 0);  // still moving along x
}

}  // namespace
}  // namespace velarium::lbm
