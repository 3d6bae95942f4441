#pragma once
// The lattice-Boltzmann fluid on the blocks this rank owns: populations,
// cell types, optional force fields, boundary values, and the time step
// (kernel + ghost exchange). Lattice units throughout (see lbm/units.hpp).
#include "lbm/block.hpp"
#include "lbm/chunk_ranges.hpp"
#include "lbm/domain.hpp"
#include "lbm/ghost_exchange.hpp"
#include "lbm/kernel/collision_model.hpp"

#include <array>
#include <cstdint>
#include <functional>
#include <memory>
#include <utility>
#include <vector>

namespace velarium::lbm {

// Boundary values of a fixed list of cells at time step t: u as three
// arrays of the list's length (x, y, z components), then rho.
using BoundarySampler = std::function<void(long t, double* u, double* rho)>;

// What the fluid needs to know about the geometry, in global cell
// coordinates; cells one beyond a non-periodic domain face are asked too.
struct Geometry {
  std::function<CellType(const std::array<long, 3>&)> cellType;
  // Lattice velocity of Velocity cells and lattice density of Pressure cells
  // at time step t (called at set-up and by refreshBoundaries).
  std::function<void(const std::array<long, 3>&, long t, std::array<double, 3>& u, double& rho)> boundaryValue;
  // Boundary values change in time (gusts): refreshed before every step.
  bool timeDependent = false;
  // Optional: the values boundaryValue gives, for the list of cells the
  // fluid refreshes, with what does not change in time (profiles,
  // pressures) evaluated once here rather than in every step.
  std::function<BoundarySampler(const std::vector<std::array<long, 3>>&)> prepareBoundary;
  // The density of Pressure cells does not change in time (the rules read
  // only that of them): refreshed at set-up only, so a step refreshes just
  // the Velocity cells (half the cells of a wind tunnel's two faces).
  bool steadyPressure = false;
};

struct Macroscopic {
  std::vector<double> rho, ux, uy, uz;  // n^3 interior cells of one block, x fastest
};

template <class L, class Real>
class Fluid {
 public:
  Fluid(const Domain& domain, const CollisionParams& collision, Geometry geometry);

  // Called in steps that read the populations from their natural slots
  // (even time) for each local block's interior plane z (1..n), just before
  // the kernel sweeps that plane, by the thread that sweeps it. It may change
  // the populations of that plane's cells and nothing else (in such a step
  // the kernel reads and writes each cell's own slots only, so this is the
  // same as changing them before the step). A pass over a plane's cells
  // runs here while their lines are about to be read anyway (as separate
  // passes after the step, the wind tunnel's layers fetched 19 lines of
  // each cell a second time, 3-4 % of a step each; they now use ChunkHook).
  using PlaneHook = std::function<void(int localBlock, int z)>;

  // Called in steps that read the natural slots (even time) for each SIMD
  // chunk marked by hookChunk, just before the kernel collides it, by the
  // thread that sweeps it: (local block, chunk (ChunkLayout), f, cells)
  // with f[i * W + lane] the chunk's populations in their natural slots,
  // W = simdLanes<Real>(), lanes 0..cells-1 inside the row. It may change
  // them and nothing else; that is the same as changing those cells before
  // the step. The passes that adjust a few scattered cells (inlet layer,
  // wall function, sponge) run here on the values the kernel has loaded: as
  // plane passes just before the kernel they fetched each cell's 19 lines
  // out of order (inlet layer and sponge 5.7 % of the wind tunnel's time,
  // now 2.7 %, lbm/README.md).
  using ChunkHook = ChunkPass<Real>;

  // Called in every step for a local block's plane z (2..n-1) once the
  // kernel has swept planes z - 1, z and z + 1 of that block, by the thread
  // that swept all three (not for a plane whose neighbour plane another
  // thread sweeps: with OpenMP, the planes next to the ends of a thread's
  // share; the caller takes those after the step). Then the populations the
  // next step reads for a cell of plane z at least one cell from the block's
  // x and y faces (2 <= x, y <= n - 1) are final: the rest of the step (the
  // other planes' kernels and edge links, the ghost exchange) does not change
  // them. It may read them and nothing in the fluid may be changed. A pass
  // that reads a few cells right after the step (the immersed boundary's
  // moments) runs here while the plane is still in cache.
  using SweptHook = std::function<void(int localBlock, int z)>;

  // What a step calls around its planes (any may be empty).
  struct StepHooks {
    PlaneHook beforeNaturalPlane;  // even steps, see PlaneHook
    ChunkHook beforeNaturalChunk;  // even steps, marked chunks, see ChunkHook
    // Every step, just before the kernel sweeps plane z (after
    // beforeNaturalPlane), by the thread that sweeps it: may write the force
    // entries of that plane's cells and nothing else (the kernel reads a
    // cell's force when it collides that cell only). A force written here
    // is read from cache by the kernel (the immersed boundary's write-back).
    PlaneHook beforePlane;
    SweptHook afterSwept;
  };

  // Advance one time step (kernel on every local block, then ghost exchange).
  void step() { step(StepHooks{}); }
  void step(const ChunkHook& beforeNaturalChunk) {
    StepHooks hooks;
    hooks.beforeNaturalChunk = beforeNaturalChunk;
    step(hooks);
  }
  void step(const StepHooks& hooks);
  long time() const { return time_; }
  // Populations sit in their natural slots after an odd step (even time).
  bool natural() const { return time_ % 2 == 0; }

  // Equilibrium at (rho, u) in every fluid cell, from a function of the
  // global cell coordinate. Requires natural().
  void initialize(const std::function<void(const std::array<long, 3>&, double& rho, std::array<double, 3>& u)>& init);
  // Re-evaluates boundary values of Velocity and Pressure cells at time().
  void refreshBoundaries();

  // Density and velocity of one local block's interior, at either parity.
  Macroscopic macroscopic(int localBlock) const;

  // Per-cell body force (lattice units), allocated on demand for one block.
  Real* force(int localBlock);
  void clearForces();
  // Per-cell factor of the Smagorinsky C_s^2 (wall damping, les/wall_damping.hpp),
  // allocated on demand for one block, filled with 1 (undamped).
  Real* lesScale(int localBlock);

  const Domain& domain() const { return domain_; }
  const BlockShape& shape() const { return shape_; }
  std::vector<Block<Real>>& blocks() { return blocks_; }
  const std::vector<Block<Real>>& blocks() const { return blocks_; }
  const CollisionParams& collision() const { return collision_; }
  void setCollision(const CollisionParams& p) { collision_ = p; }
  // Marks a chunk of a local block for StepHooks::beforeNaturalChunk.
  void hookChunk(int localBlock, std::size_t chunk);
  ChunkLayout chunkLayout() const { return ChunkLayout(shape_, simdLanes<Real>()); }
  // Rebuilds per-row bulk flags after cell types changed (e.g. obstacles).
  void classifyRows();
  // For checkpoints and rollback: the whole population state and clock.
  void setTime(long t) { time_ = t; }

  // Total mass (sum of rho over fluid cells) and momentum, all ranks.
  std::array<double, 4> totals() const;

 private:
  void runKernels(bool odd, const StepHooks& hooks);
  void pushVelocityToBoundary();

  const Domain& domain_;
  BlockShape shape_;
  CollisionParams collision_;
  Geometry geometry_;
  std::vector<Block<Real>> blocks_;
  std::vector<int> localIndex_;  // global id -> local index or -1
  std::unique_ptr<GhostExchange<L, Real>> exchange_;
  // The boundary cells refreshed in a step (all blocks' boundaryCells in
  // order, without the Pressure cells once set if geometry_.steadyPressure),
  // as (local block, cell index); the sampler over them and its output.
  std::vector<std::pair<std::uint32_t, std::int64_t>> refreshed_;
  int listed_ = -1;  // refreshed_ holds: -1 nothing yet, 1 all boundary cells, 0 all but Pressure cells
  BoundarySampler sampler_;
  std::vector<double> sampled_;
  long time_ = 0;
};

}  // namespace velarium::lbm
