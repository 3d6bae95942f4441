// Multi-direct forcing on a tilted plate that crosses block (and, on two
// ranks, rank) boundaries and touches a wall: the spread Eulerian force
// equals the Lagrangian force to round-off, the slip drops with the
// iterations, and one and two ranks give bitwise the same result.
#include "ibm/forcing.hpp"
#include "lbm/lattice.hpp"

#include <gtest/gtest.h>
#include <mpi.h>
#include <omp.h>

#include <cmath>
#include <cstring>
#include <map>
#include <string>
#include <utility>

using namespace velarium;
using L = lbm::D3Q19;

namespace {

const lbm::DomainSpec kSpec{{2, 2, 2}, 8, {true, false, true}};

lbm::Geometry channel() {
  return {[](const std::array<long, 3>&) { return lbm::CellType::Fluid; }, {}, false, {}};
}

// A plate tilted in x-y and x-z, reaching from near the wall y = 0 across
// the block faces at 8 in every axis.
ibm::Surface tiltedPlate() {
  ibm::Surface s;
  s.nodes = {{6.3, 0.4, 3.1}, {9.7, 0.9, 4.2}, {10.4, 13.1, 12.7}, {6.9, 12.2, 11.9}};
  s.quads = {{0, 1, 2, 3}};
  s.velocities.assign(4, {0.01, -0.005, 0.002});
  return s;
}

// The tilted plate and a second plate, normal to x at x, moving along y.
ibm::Surface tiltedPlateAndCrossPlate(double x) {
  ibm::Surface s = tiltedPlate();
  const int n0 = int(s.nodes.size());
  for (const auto& p : std::vector<std::array<double, 3>>{{x, 1.2, 3.4}, {x, 6.3, 3.4}, {x, 6.3, 7.9}, {x, 1.2, 7.9}}) {
    s.nodes.push_back(p);
    s.velocities.push_back({0, 0.003, 0});
  }
  s.quads.push_back({n0, n0 + 1, n0 + 2, n0 + 3});
  return s;
}

void initFlow(lbm::Fluid<L, double>& fluid) {
  fluid.initialize([](const std::array<long, 3>& c, double& rho, std::array<double, 3>& u) {
    const double y = c[1] + 0.5;
    rho = 1 + 0.001 * std::sin(0.4 * c[0]);
    u = {0.03 * y * (16 - y) / 64, 0.005 * std::cos(0.3 * c[2]), 0.004 * std::sin(0.5 * c[0])};
  });
}

struct Result {
  ibm::ForcingReport report;
  std::vector<std::array<double, 3>> markerForce;
  std::map<std::pair<int, long>, std::array<double, 3>> cellForce;  // (global block, index) on this rank
};

Result run(MPI_Comm comm, int iterations, int steps = 1, ibm::KernelType kernel = ibm::KernelType::Peskin4,
           ibm::Tangential tangential = ibm::Tangential::NoSlip) {
  lbm::Domain domain(kSpec, comm);
  lbm::Fluid<L, double> fluid(domain, {}, channel());
  initFlow(fluid);
  ibm::Forcing<L, double> forcing(domain, {kernel, iterations, tangential});
  ibm::Surface surface = tiltedPlate();
  ibm::Markers markers(surface, 0.7);
  Result r;
  for (int t = 0; t < steps; ++t) {
    fluid.clearForces();
    r.report = forcing.apply(fluid, markers);
    if (t + 1 < steps) fluid.step();
  }
  r.markerForce = markers.force;
  for (std::size_t lb = 0; lb < fluid.blocks().size(); ++lb) {
    const auto& b = fluid.blocks()[lb];
    if (b.force.empty()) continue;
    const std::size_t cells = fluid.shape().cells;
    for (std::size_t i = 0; i < cells; ++i)
      if (b.force[i] != 0 || b.force[cells + i] != 0 || b.force[2 * cells + i] != 0)
        r.cellForce[{b.globalId, long(i)}] = {b.force[i], b.force[cells + i], b.force[2 * cells + i]};
  }
  return r;
}

}  // namespace

TEST(Forcing, EulerianEqualsLagrangian) {
  const Result r = run(MPI_COMM_WORLD, 4);
  const auto& rep = r.report;
  const double scale = std::hypot(rep.lagrangianForce[0], rep.lagrangianForce[1], rep.lagrangianForce[2]);
  ASSERT_GT(scale, 0);
  for (int d = 0; d < 3; ++d) EXPECT_LE(std::abs(rep.eulerianForce[d] - rep.lagrangianForce[d]) / scale, 1e-12);
}

TEST(Forcing, SlipFallsWithIterations) {
  double previous = 1e9, rms = 0;
  for (int k : {1, 2, 4, 8, 16}) {
    const auto rep = run(MPI_COMM_WORLD, k).report;
    EXPECT_LT(rep.slipMax, previous) << k << " iterations";
    previous = rep.slipMax;
    rms = rep.slipRms;
    int rank = 0;
    MPI_Comm_rank(MPI_COMM_WORLD, &rank);
    if (rank == 0)
      std::printf("k = %2d: slip before %.3e, after max %.3e rms %.3e\n", k, rep.slipBefore, rep.slipMax, rep.slipRms);
  }
  // The slip is smooth away from the plate's rim; there the sheet of
  // markers denser than the grid converges slowest, so ask the rms.
  EXPECT_LT(rms, 0.1 * run(MPI_COMM_WORLD, 1).report.slipBefore);
}

// Free slip imposes only the normal velocity: every marker's force lies
// along its normal, the normal slip still falls with the iterations, and
// the spread force still equals the Lagrangian one.
TEST(Forcing, FreeSlipForcesAreNormal) {
  const auto free = [](int k) {
    return run(MPI_COMM_WORLD, k, 1, ibm::KernelType::Peskin4, ibm::Tangential::FreeSlip);
  };
  const Result r = free(16);
  ibm::Markers markers(tiltedPlate(), 0.7);
  ASSERT_EQ(markers.size(), int(r.markerForce.size()));
  double normal = 0, tangential = 0;
  for (int p = 0; p < markers.size(); ++p) {
    const auto& f = r.markerForce[p];
    const auto& n = markers.normal[p];
    const double fn = f[0] * n[0] + f[1] * n[1] + f[2] * n[2];
    normal = std::max(normal, std::abs(fn));
    for (int d = 0; d < 3; ++d) tangential = std::max(tangential, std::abs(f[d] - fn * n[d]));
  }
  ASSERT_GT(normal, 0);
  EXPECT_LE(tangential, 1e-12 * normal);
  EXPECT_LT(r.report.slipRms, 0.1 * free(1).report.slipBefore);
  const auto& rep = r.report;
  const double scale = std::hypot(rep.lagrangianForce[0], rep.lagrangianForce[1], rep.lagrangianForce[2]);
  for (int d = 0; d < 3; ++d) EXPECT_LE(std::abs(rep.eulerianForce[d] - rep.lagrangianForce[d]) / scale, 1e-12);
  // The same plate with no slip also holds the tangential flow back.
  const Result noSlip = run(MPI_COMM_WORLD, 16);
  double noSlipTangential = 0;
  for (int p = 0; p < markers.size(); ++p) {
    const auto& f = noSlip.markerForce[p];
    const auto& n = markers.normal[p];
    const double fn = f[0] * n[0] + f[1] * n[1] + f[2] * n[2];
    for (int d = 0; d < 3; ++d) noSlipTangential = std::max(noSlipTangential, std::abs(f[d] - fn * n[d]));
  }
  EXPECT_GT(noSlipTangential, 0.1 * normal);
}

// Several steps so the fluid carries the forcing into later steps too.
TEST(Forcing, OneAndTwoRanksBitwiseIdentical) {
  const Result world = run(MPI_COMM_WORLD, 3, 4);
  const Result self = run(MPI_COMM_SELF, 3, 4);
  ASSERT_EQ(world.markerForce.size(), self.markerForce.size());
  EXPECT_EQ(0, std::memcmp(world.markerForce.data(), self.markerForce.data(),
                           world.markerForce.size() * sizeof(world.markerForce[0])));
  // The report too (the slip before travels as one maximum per rank).
  EXPECT_EQ(0, std::memcmp(&world.report.slipMax, &self.report.slipMax, sizeof(double)));
  EXPECT_EQ(0, std::memcmp(&world.report.slipRms, &self.report.slipRms, sizeof(double)));
  EXPECT_EQ(0, std::memcmp(&world.report.slipBefore, &self.report.slipBefore, sizeof(double)));
  EXPECT_GT(world.report.slipBefore, world.report.slipMax);
  EXPECT_EQ(0, std::memcmp(world.report.lagrangianForce.data(), self.report.lagrangianForce.data(), 3 * sizeof(double)));
  // Every cell force this rank owns in the distributed run matches the
  // single-rank run exactly.
  for (const auto& [key, f] : world.cellForce) {
    const auto it = self.cellForce.find(key);
    ASSERT_NE(it, self.cellForce.end());
    EXPECT_EQ(0, std::memcmp(f.data(), it->second.data(), sizeof(f)));
  }
}

// A rank face across each axis in turn (two blocks along it, so the two
// halves of the Morton curve meet there and at the periodic wrap): the
// split markers' sums travel as the tree nodes one rank holds whole (x
// face: the x lanes; y or z face: the columns along the other axis) or,
// where a box also crosses the block face across the other axis (the
// periodic one, the plate being tilted), slot by slot; each gives bitwise
// the forces of one rank.
TEST(Forcing, RankFaceAcrossEachAxisBitwiseIdentical) {
  for (int axis = 0; axis < 3; ++axis)
    for (auto kernel : {ibm::KernelType::Peskin4, ibm::KernelType::Roma3}) {
      SCOPED_TRACE("rank face normal to axis " + std::to_string(axis) + ", " + ibm::toString(kernel));
      lbm::DomainSpec spec{{1, 1, 1}, 8, {true, true, true}};
      spec.blocks[std::size_t(axis)] = 2;
      // A quad along the axis (u) and the next one (v), tilted in the third
      // (w), its edge at v < 0 across the periodic block face in v.
      const int b = (axis + 1) % 3, c = (axis + 2) % 3;
      ibm::Surface s;
      for (const auto& [u, v] : std::vector<std::pair<double, double>>{{4.3, -0.6}, {11.6, -0.6}, {11.6, 6.7}, {4.3, 6.7}}) {
        std::array<double, 3> x{};
        x[std::size_t(axis)] = u;
        x[std::size_t(b)] = v;
        x[std::size_t(c)] = 2.3 + 0.3 * u + 0.1 * v;
        s.nodes.push_back(x);
        s.velocities.push_back({0.004, -0.002, 0.003});
      }
      s.quads = {{0, 1, 2, 3}};
      auto forces = [&](MPI_Comm comm, std::size_t& splitCount) {
        lbm::Domain domain(spec, comm);
        lbm::Fluid<L, double> fluid(domain, {}, channel());
        initFlow(fluid);
        ibm::Forcing<L, double> forcing(domain, {kernel, 3});
        ibm::Markers markers(s, 0.7);
        std::vector<std::array<double, 3>> out;
        for (int t = 0; t < 2; ++t) {
          fluid.clearForces();
          forcing.apply(fluid, markers);
          out.insert(out.end(), markers.force.begin(), markers.force.end());
          fluid.step();
        }
        splitCount = forcing.stencils().splitMarkers().size();
        return out;
      };
      std::size_t splitWorld = 0, splitSelf = 0;
      const auto world = forces(MPI_COMM_WORLD, splitWorld);
      const auto self = forces(MPI_COMM_SELF, splitSelf);
      int ranks = 1;
      MPI_Comm_size(MPI_COMM_WORLD, &ranks);
      if (ranks > 1) {
        EXPECT_GT(splitWorld, 0u) << "no marker straddles the rank face";
      }
      ASSERT_EQ(world.size(), self.size());
      EXPECT_EQ(0, std::memcmp(world.data(), self.data(), world.size() * sizeof(world[0])));
    }
}

// Split markers beside walls and solid cells, through the coupled runs'
// deferred path: a y rank face (blocks along y on two ranks) cut by boxes
// that reach beyond the wall z = 0 (slots outside the domain) and
// boxes whose cells on one rank are all solid (a slab of wall cells at
// y = 8 above z = 3: that rank sends zeros and computes nothing), markers
// at rest, moving within their cells and entering new ones; marker forces
// and cell forces bitwise those of one rank.
TEST(Forcing, SplitBesideWallsAndSolidsBitwiseIdentical) {
  const lbm::DomainSpec spec{{1, 2, 1}, 8, {true, true, false}};
  const lbm::Geometry slab{[](const std::array<long, 3>& c) {
                             return c[1] == 8 && c[2] >= 3 ? lbm::CellType::Wall : lbm::CellType::Fluid;
                           },
                           {},
                           false,
                           {}};
  // In x-y, across both rank faces (y = 8 and the periodic y = 0), rising
  // in z from 1.2 (boxes past the wall) to 5.4 (boxes in z 3..6 only).
  ibm::Surface s;
  for (const auto& [x, y] : std::vector<std::pair<double, double>>{{1.3, -0.6}, {6.6, -0.6}, {6.6, 14.4}, {1.3, 14.4}}) {
    s.nodes.push_back({x, y, 1.2 + 0.8 * (x - 1.3)});
    s.velocities.push_back({0.004, -0.002, 0.003});
  }
  s.quads = {{0, 1, 2, 3}};
  for (auto kernel : {ibm::KernelType::Peskin4, ibm::KernelType::Roma3}) {
    SCOPED_TRACE(ibm::toString(kernel));
    struct Run {
      std::vector<std::array<double, 3>> markerForce;
      std::map<std::pair<int, long>, std::array<double, 3>> cellForce;
      long solidOnly = 0;  // split markers this rank shares but does not compute
    };
    auto history = [&](MPI_Comm comm) {
      lbm::Domain domain(spec, comm);
      lbm::Fluid<L, double> fluid(domain, {}, slab);
      initFlow(fluid);
      ibm::Forcing<L, double> forcing(domain, {kernel, 3});
      ibm::Markers markers(s, 0.7);
      Run r;
      fluid.clearForces();
      for (int t = 0; t < 6; ++t) {
        if (t == 2 || t == 3)
          for (auto& x : markers.position) x[1] += 1e-6;
        if (t == 4)
          for (auto& x : markers.position) x[1] += 0.6;
        forcing.reapplyDeferred(fluid, markers);
        r.markerForce.insert(r.markerForce.end(), markers.force.begin(), markers.force.end());
        const auto& st = forcing.stencils();
        for (std::size_t i = 0; i < st.splitMarkers().size(); ++i)
          if (st.splitInBox(i) && !st.computes(st.splitMarkers()[i])) ++r.solidOnly;
        fluid.step(forcing.stepHooks(fluid));
      }
      forcing.flush(fluid);
      for (std::size_t lb = 0; lb < fluid.blocks().size(); ++lb) {
        const double* F = fluid.force(int(lb));
        const std::size_t cells = fluid.shape().cells;
        for (std::size_t i = 0; i < cells; ++i)
          r.cellForce[{fluid.blocks()[lb].globalId, long(i)}] = {F[i], F[cells + i], F[2 * cells + i]};
      }
      return r;
    };
    const Run world = history(MPI_COMM_WORLD), self = history(MPI_COMM_SELF);
    int ranks = 1;
    MPI_Comm_size(MPI_COMM_WORLD, &ranks);
    long solidOnly = world.solidOnly;
    MPI_Allreduce(MPI_IN_PLACE, &solidOnly, 1, MPI_LONG, MPI_SUM, MPI_COMM_WORLD);
    if (ranks == 2) {
      EXPECT_GT(solidOnly, 0) << "no rank holds only solid cells of a split marker's box";
    }
    ASSERT_EQ(world.markerForce.size(), self.markerForce.size());
    EXPECT_EQ(0, std::memcmp(world.markerForce.data(), self.markerForce.data(),
                             world.markerForce.size() * sizeof(world.markerForce[0])));
    long differ = 0;
    for (const auto& [key, f] : world.cellForce)
      if (std::memcmp(f.data(), self.cellForce.at(key).data(), sizeof(f)) != 0) ++differ;
    EXPECT_EQ(differ, 0) << "cells whose force differs from one rank's";
  }
}

// OpenMP over markers and cells: each marker's sums run in one thread in a
// fixed order, and each thread spreads into its own cells in marker order,
// so thread counts agree (3 threads: range ends in other places; Roma 3:
// padded strips, which no range end may cut).
TEST(Forcing, OneAndTwoThreadsBitwiseIdentical) {
  const int saved = omp_get_max_threads();
  for (auto k : {ibm::KernelType::Peskin4, ibm::KernelType::Roma3})
    for (int threads : {2, 3}) {
      omp_set_num_threads(1);
      const Result one = run(MPI_COMM_WORLD, 3, 4, k);
      omp_set_num_threads(threads);
      const Result two = run(MPI_COMM_WORLD, 3, 4, k);
      omp_set_num_threads(saved);
      ASSERT_EQ(one.markerForce.size(), two.markerForce.size());
      EXPECT_EQ(0, std::memcmp(one.markerForce.data(), two.markerForce.data(),
                               one.markerForce.size() * sizeof(one.markerForce[0])))
          << ibm::toString(k) << ", " << threads << " threads";
      ASSERT_EQ(one.cellForce.size(), two.cellForce.size());
      for (const auto& [key, f] : one.cellForce)
        EXPECT_EQ(0, std::memcmp(f.data(), two.cellForce.at(key).data(), sizeof(f)))
            << ibm::toString(k) << ", " << threads << " threads";
    }
}

// Narrow kernels fill the 4-wide stencil with zero weights: the padding must
// change nothing (force identity, and 1 vs 2 ranks still bitwise equal,
// which compares padded fast stencils against slot-by-slot general ones).
TEST(Forcing, NarrowKernelsPadded) {
  for (auto k : {ibm::KernelType::Roma3, ibm::KernelType::Linear2, ibm::KernelType::Cosine4}) {
    const Result world = run(MPI_COMM_WORLD, 3, 3, k);
    const Result self = run(MPI_COMM_SELF, 3, 3, k);
    const auto& rep = world.report;
    const double scale = std::hypot(rep.lagrangianForce[0], rep.lagrangianForce[1], rep.lagrangianForce[2]);
    ASSERT_GT(scale, 0) << ibm::toString(k);
    for (int d = 0; d < 3; ++d)
      EXPECT_LE(std::abs(rep.eulerianForce[d] - rep.lagrangianForce[d]) / scale, 1e-12) << ibm::toString(k);
    ASSERT_EQ(world.markerForce.size(), self.markerForce.size());
    EXPECT_EQ(0, std::memcmp(world.markerForce.data(), self.markerForce.data(),
                             world.markerForce.size() * sizeof(world.markerForce[0])))
        << ibm::toString(k);
  }
}

// Markers moved within their kernel boxes keep the stencil layout and only
// get new weights: the result equals a forcing built afresh at the new place.
TEST(Forcing, SmallMoveEqualsFreshBuild) {
  lbm::Domain domain(kSpec, MPI_COMM_WORLD);
  auto force = [&](ibm::Forcing<L, double>& forcing, ibm::Markers& markers) {
    lbm::Fluid<L, double> fluid(domain, {}, channel());
    initFlow(fluid);
    fluid.clearForces();
    forcing.apply(fluid, markers);
    return markers.force;
  };
  ibm::Markers markers(tiltedPlate(), 0.7);
  ibm::Forcing<L, double> reused(domain, {ibm::KernelType::Peskin4, 3});
  force(reused, markers);
  // Small enough that no marker crosses a cell centre (which would rebuild).
  for (auto& x : markers.position) x = {x[0] + 1e-6, x[1] - 2e-6, x[2] + 5e-7};
  ibm::Forcing<L, double> fresh(domain, {ibm::KernelType::Peskin4, 3});
  const auto a = force(reused, markers);
  const auto b = force(fresh, markers);
  ASSERT_EQ(a.size(), b.size());
  EXPECT_EQ(0, std::memcmp(a.data(), b.data(), a.size() * sizeof(a[0])));
}

// Markers crossing into other cells: the first crossing rebuilds the layout
// with a margin of one cell around every box, later ones only restencil the
// markers that crossed. Each step equals a forcing built afresh at the new
// place, bitwise (the sums do not depend on the layout), on 1 and 2 ranks;
// Roma 3 has padded strips. The first sheet crosses the rank face of two
// ranks (z = 8): its markers change kind, so there the layout is rebuilt;
// the second one straddles the rank face and touches the wall y = 0 and
// keeps the layout on 1 and 2 ranks: its split and wall (general) markers
// cross cells in x and y and restencil too.
TEST(Forcing, CrossingMarkersEqualFreshBuild) {
  ibm::Surface changing;
  changing.nodes = {{11.4, 5.2, 9.6}, {11.4, 10.7, 9.6}, {11.4, 10.7, 12.1}, {11.4, 5.2, 12.1}};
  changing.quads = {{0, 1, 2, 3}};
  changing.velocities.assign(4, {0.004, 0.001, 0});
  ibm::Surface straddling;
  straddling.nodes = {{11.4, 5.2, 6.6}, {11.4, 10.7, 6.6}, {11.4, 10.7, 9.1}, {11.4, 5.2, 9.1},
                      {11.4, 0.1, 2.1}, {11.4, 0.6, 2.1}, {11.4, 0.6, 5.6}, {11.4, 0.1, 5.6}};
  straddling.quads = {{0, 1, 2, 3}, {4, 5, 6, 7}};
  straddling.velocities.assign(8, {0.004, 0.001, 0});
  struct Case {
    const ibm::Surface* surface;
    std::array<double, 3> step;
    bool layoutStaysOnAllRanks;
  };
  for (const Case& c : {Case{&changing, {0.6, 0.45, -0.35}, false}, Case{&straddling, {0.6, 0.3, 0}, true}})
    for (auto k : {ibm::KernelType::Peskin4, ibm::KernelType::Roma3})
      for (MPI_Comm comm : {MPI_COMM_WORLD, MPI_COMM_SELF}) {
        lbm::Domain domain(kSpec, comm);
        // One fluid (a new one has new cell-type arrays, which rebuilds),
        // the same state for both forcings.
        lbm::Fluid<L, double> fluid(domain, {}, channel());
        auto force = [&](ibm::Forcing<L, double>& forcing, ibm::Markers& markers) {
          initFlow(fluid);
          fluid.clearForces();
          forcing.apply(fluid, markers);
          return markers.force;
        };
        const ibm::Surface& s = *c.surface;
        ibm::Markers markers(s, 0.7);
        ibm::Forcing<L, double> reused(domain, {k, 3});
        force(reused, markers);
        // reapply() (withdraw and apply fused, the coupled runs' path) on a
        // fluid of its own whose force arrays keep its last force.
        lbm::Fluid<L, double> fluidFused(domain, {}, channel());
        ibm::Forcing<L, double> fused(domain, {k, 3});
        ibm::Markers markersFused(s, 0.7);
        initFlow(fluidFused);
        fluidFused.clearForces();
        fused.apply(fluidFused, markersFused);
        std::vector<std::uint64_t> layouts;
        for (int move = 0; move < 4; ++move) {
          const double sign = move < 2 ? 1 : -1;  // there and back, as a fluttering sheet
          for (auto& x : markers.position)
            for (int d = 0; d < 3; ++d) x[d] += sign * c.step[d];
          ibm::Forcing<L, double> fresh(domain, {k, 3});
          const auto a = force(reused, markers);
          const auto b = force(fresh, markers);
          markersFused.position = markers.position;
          initFlow(fluidFused);
          fused.reapply(fluidFused, markersFused);
          EXPECT_EQ(0, std::memcmp(markersFused.force.data(), b.data(), b.size() * sizeof(b[0])))
              << ibm::toString(k) << ", reapply, move " << move;
          layouts.push_back(reused.stencils().layout());
          ASSERT_EQ(a.size(), b.size());
          EXPECT_EQ(0, std::memcmp(a.data(), b.data(), a.size() * sizeof(a[0])))
              << ibm::toString(k) << ", move " << move;
        }
        // Move 0 crossed first (full rebuild, margin from then on); the later
        // moves cross again but stay within one cell of it. (The second
        // sheet is laid out for the rank face of two ranks; on more ranks
        // its markers may change kind, which rebuilds: still bitwise above.)
        if (comm == MPI_COMM_SELF || (c.layoutStaysOnAllRanks && domain.ranks() <= 2)) {
          for (int move = 1; move < 4; ++move) EXPECT_EQ(layouts[0], layouts[std::size_t(move)]) << ibm::toString(k);
        }
        // The second sheet has general (wall) markers, and split ones on two ranks.
        if (c.layoutStaysOnAllRanks) {
          int general = 0;
          for (int p = 0; p < reused.stencils().points(); ++p) general += !reused.stencils().fast(p);
          EXPECT_GT(general, 0);
          if (domain.ranks() > 1) {
            EXPECT_GT(reused.stencils().splitMarkers().size(), 0u);
          }
        }
      }
}

// withdraw() restores the force arrays exactly, so with a constant body
// force "withdraw, apply" equals "clear, add the body force, apply" bitwise,
// and so does reapply() (the two fused) with markers at rest, moving within
// their cells and entering new ones; so do the force arrays. Every kernel;
// a second plate, normal to x, leaves gaps in the x rows it shares with the
// tilted one. With no body force too (the write-back then copies the IB force).
TEST(Forcing, WithdrawEqualsClearAndReAdd) {
  lbm::Domain domain(kSpec, MPI_COMM_WORLD);
  enum Mode { Clear, Withdraw, Reapply };
  const ibm::Surface surface = tiltedPlateAndCrossPlate(13.6);
  std::vector<std::vector<double>> cellForces;
  ibm::KernelType kernel = ibm::KernelType::Peskin4;
  double g = 1e-5;
  auto history = [&](Mode mode) {
    lbm::Fluid<L, double> fluid(domain, {}, channel());
    initFlow(fluid);
    ibm::Forcing<L, double> forcing(domain, {kernel, 3});
    ibm::Markers markers(surface, 0.7);
    auto addBody = [&] {
      for (std::size_t lb = 0; lb < fluid.blocks().size(); ++lb) {
        double* F = fluid.force(int(lb));
        for (std::size_t i = 0; i < fluid.shape().cells; ++i) F[i] += g;
      }
    };
    fluid.clearForces();
    addBody();
    std::vector<std::array<double, 3>> out;
    for (int t = 0; t < 8; ++t) {
      // Steps 0-2 at rest, 3-4 within the cells, 5 into new cells, then at rest.
      if (t == 3 || t == 4)
        for (auto& x : markers.position) x[1] += 1e-6;
      if (t == 5)
        for (auto& x : markers.position) x[1] += 0.6;
      if (mode == Clear) {
        fluid.clearForces();
        addBody();
      }
      if (mode == Reapply) {
        forcing.reapply(fluid, markers);
      } else {
        if (mode == Withdraw) forcing.withdraw(fluid);
        forcing.apply(fluid, markers);
      }
      fluid.step();
      out.insert(out.end(), markers.force.begin(), markers.force.end());
    }
    std::vector<double> F;
    for (std::size_t lb = 0; lb < fluid.blocks().size(); ++lb)
      F.insert(F.end(), fluid.force(int(lb)), fluid.force(int(lb)) + 3 * fluid.shape().cells);
    cellForces.push_back(F);
    return out;
  };
  for (auto [k, body] : {std::pair{ibm::KernelType::Peskin4, 1e-5}, {ibm::KernelType::Roma3, 1e-5},
                         {ibm::KernelType::Linear2, 1e-5}, {ibm::KernelType::Cosine4, 1e-5},
                         {ibm::KernelType::Peskin4, 0.0}}) {
    SCOPED_TRACE(std::string(ibm::toString(k)) + ", body force " + std::to_string(body));
    kernel = k;
    g = body;
    cellForces.clear();
    const auto a = history(Withdraw), b = history(Clear), c = history(Reapply);
    ASSERT_EQ(a.size(), b.size());
    ASSERT_EQ(a.size(), c.size());
    EXPECT_EQ(0, std::memcmp(a.data(), b.data(), a.size() * sizeof(a[0])));
    EXPECT_EQ(0, std::memcmp(a.data(), c.data(), a.size() * sizeof(a[0])));
    EXPECT_EQ(0, std::memcmp(cellForces[0].data(), cellForces[1].data(), cellForces[0].size() * sizeof(double)));
    EXPECT_EQ(0, std::memcmp(cellForces[0].data(), cellForces[2].data(), cellForces[0].size() * sizeof(double)));
  }
}

// The forcing's step hooks (Forcing::stepHooks in fluid.step) take the
// moments of the touched cells while the fluid steps, and write the force of
// reapplyDeferred() plane by plane; the forcing after such a step is
// bitwise the forcing after a plain step, with markers at rest, moving
// within their cells and entering new ones, on 1 and 2 threads (and ranks,
// when run on two), for a wide and a narrow kernel; so are the flow and the
// force arrays, also after flush(); with a body force and without one.
TEST(Forcing, MomentsHookChangesNothing) {
  lbm::Domain domain(kSpec, MPI_COMM_WORLD);
  const int saved = omp_get_max_threads();
  ibm::KernelType kernel = ibm::KernelType::Peskin4;
  long taken = 0;
  double g = 1e-5;
  // The tilted plate's rows all touch block faces (read after the step); a
  // second plate, normal to x, has rows inside block 1 (x cells 10-13).
  const ibm::Surface surface = tiltedPlateAndCrossPlate(12.0);
  auto history = [&](bool hooked, int threads, std::vector<double>& pops, bool flushLast = false) {
    omp_set_num_threads(threads);
    lbm::Fluid<L, double> fluid(domain, {}, channel());
    initFlow(fluid);
    ibm::Forcing<L, double> forcing(domain, {kernel, 3});
    ibm::Markers markers(surface, 0.7);
    fluid.clearForces();
    for (std::size_t lb = 0; lb < fluid.blocks().size(); ++lb) {
      double* F = fluid.force(int(lb));
      for (std::size_t i = 0; i < fluid.shape().cells; ++i) F[i] += g;
    }
    std::vector<std::array<double, 3>> out;
    for (int t = 0; t < 8; ++t) {
      if (t == 3 || t == 4)
        for (auto& x : markers.position) x[1] += 1e-6;
      if (t == 5)
        for (auto& x : markers.position) x[1] += 0.6;
      if (hooked) forcing.reapplyDeferred(fluid, markers);
      else forcing.reapply(fluid, markers);
      if (hooked) taken += forcing.momentsTaken();
      else EXPECT_EQ(forcing.momentsTaken(), 0);
      out.insert(out.end(), markers.force.begin(), markers.force.end());
      if (flushLast && t == 7) break;  // the force arrays right after the forcing
      if (hooked) fluid.step(forcing.stepHooks(fluid));
      else fluid.step();
    }
    if (flushLast) forcing.flush(fluid);
    pops.clear();
    for (const auto& b : fluid.blocks()) pops.insert(pops.end(), b.f.data(), b.f.data() + b.f.size());
    for (std::size_t lb = 0; lb < fluid.blocks().size(); ++lb)
      pops.insert(pops.end(), fluid.force(int(lb)), fluid.force(int(lb)) + 3 * fluid.shape().cells);
    return out;
  };
  for (auto [k, body] : {std::pair{ibm::KernelType::Peskin4, 1e-5}, {ibm::KernelType::Roma3, 1e-5},
                         {ibm::KernelType::Peskin4, 0.0}}) {
    SCOPED_TRACE(std::string(ibm::toString(k)) + ", body force " + std::to_string(body));
    kernel = k;
    g = body;
    taken = 0;
    std::vector<double> pPlain, pOne, pTwo;
    const auto plain = history(false, 1, pPlain);
    const auto one = history(true, 1, pOne);
    const auto two = history(true, 2, pTwo);
    // Rows were taken during the steps (else nothing was compared), on some rank.
    MPI_Allreduce(MPI_IN_PLACE, &taken, 1, MPI_LONG, MPI_SUM, MPI_COMM_WORLD);
    EXPECT_GT(taken, 0);
    ASSERT_EQ(plain.size(), one.size());
    ASSERT_EQ(plain.size(), two.size());
    EXPECT_EQ(0, std::memcmp(plain.data(), one.data(), plain.size() * sizeof(plain[0])));
    EXPECT_EQ(0, std::memcmp(plain.data(), two.data(), plain.size() * sizeof(plain[0])));
    ASSERT_EQ(pPlain.size(), pOne.size());
    EXPECT_EQ(0, std::memcmp(pPlain.data(), pOne.data(), pPlain.size() * sizeof(double)));
    EXPECT_EQ(0, std::memcmp(pPlain.data(), pTwo.data(), pPlain.size() * sizeof(double)));
    // Stopped right after a deferred forcing: flush() writes what reapply() would have.
    std::vector<double> qPlain, qHooked;
    const auto plainLast = history(false, 1, qPlain, true);
    const auto hookedLast = history(true, 2, qHooked, true);
    ASSERT_EQ(qPlain.size(), qHooked.size());
    EXPECT_EQ(0, std::memcmp(qPlain.data(), qHooked.data(), qPlain.size() * sizeof(double)));
  }
  omp_set_num_threads(saved);
}
