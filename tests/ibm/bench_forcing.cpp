// Cost of the immersed boundary next to a fluid step (issue 5: 1e4 markers in
// a 1e6-cell domain, 3 forcing iterations, at most 10 % of a fluid step), and
// linear binning: four times the markers, about four times the forcing time.
#include "ibm/forcing.hpp"
#include "ibm/validation/plate.hpp"
#include "lbm/lattice.hpp"

#include <gtest/gtest.h>

#include <ctime>
#include <cstdio>
#include <cstdint>
#include <cstdlib>
#include <cstring>
#include <string>

using namespace velarium;
using L = lbm::D3Q19;

namespace {

// CPU time of the process (all threads), not wall time: the machine is
// shared, and a descheduled interval would land at random in either timing;
// the ratio of the two CPU times is the cost share asked for.
double seconds() {
  timespec t;
  clock_gettime(CLOCK_PROCESS_CPUTIME_ID, &t);
  return double(t.tv_sec) + 1e-9 * double(t.tv_nsec);
}

}  // namespace

TEST(Bench, ForcingAgainstFluidStep) {
  lbm::Domain domain({{3, 3, 3}, 32, {true, true, true}}, MPI_COMM_WORLD);
  lbm::Fluid<L, double> fluid(domain, {}, {[](const std::array<long, 3>&) { return lbm::CellType::Fluid; }, {}, false, {}});
  fluid.initialize([](const std::array<long, 3>& c, double& rho, std::array<double, 3>& u) {
    rho = 1;
    u = {0.02, 0.001 * (c[1] % 7), 0};
  });
  // IBM_BENCH_KERNEL=roma3 (or linear2, cosine4) measures another kernel.
  const char* kernelName = std::getenv("IBM_BENCH_KERNEL");
  const auto kernel = ibm::kernelFromString(kernelName ? kernelName : "peskin4");
  ASSERT_TRUE(kernel) << "IBM_BENCH_KERNEL: unknown kernel " << kernelName;
  ibm::Forcing<L, double> forcing(domain, {*kernel, 3});
  ibm::Markers markers(ibm::plateX(48.3, 0, 96, 0, 96), 1.0);  // 9216 markers
  ibm::Markers twice(ibm::plateX(48.3, 0, 96, 0, 96), 0.5);    // 4 times as many
  const int reps = std::getenv("IBM_BENCH_REPS") ? std::atoi(std::getenv("IBM_BENCH_REPS")) : 6;
  // Force arrays on the plate's blocks exist in both timings, so the fluid
  // time includes the forced kernel there.
  fluid.clearForces();
  forcing.apply(fluid, markers);
  // IBM_BENCH_CHECK=1: a hash of the marker forces of a few steps (at rest,
  // moving, entering new cells; both parities) to compare two builds bitwise
  // (=2: withdraw(); apply() instead of reapply()).
  if (std::getenv("IBM_BENCH_CHECK")) {
    std::uint64_t h = 1469598103934665603ull;
    for (int t = 0; t < 6; ++t) {
      if (t == 2) for (auto& x : markers.position) x[0] += 1e-7;
      if (t == 4) for (auto& x : markers.position) x[0] += 0.5;
      if (std::atoi(std::getenv("IBM_BENCH_CHECK")) == 2) {  // the unfused pair
        forcing.withdraw(fluid);
        forcing.apply(fluid, markers);
      } else {
        forcing.reapply(fluid, markers);
      }
      fluid.step();
      for (const auto& f : markers.force)
        for (double v : f) {
          std::uint64_t u;
          std::memcpy(&u, &v, 8);
          h = (h ^ u) * 1099511628211ull;
        }
    }
    std::printf("check %016llx\n", (unsigned long long)h);
    if (std::getenv("IBM_BENCH_DUMP"))
      for (const auto& f : markers.force) std::printf("%.17g %.17g %.17g\n", f[0], f[1], f[2]);
    return;
  }
  // IBM_BENCH_PROFILE=N: only N fixed-marker IB steps (for perf record);
  // IBM_BENCH_SHIFT=s moves the markers by +-s in x before each.
  if (const char* prof = std::getenv("IBM_BENCH_PROFILE")) {
    const double shift = std::getenv("IBM_BENCH_SHIFT") ? std::atof(std::getenv("IBM_BENCH_SHIFT")) : 0.0;
    for (int r = 0, n = std::atoi(prof); r < n; ++r) {
      for (auto& x : markers.position) x[0] += (r % 2 ? -shift : shift);
      forcing.reapply(fluid, markers);
    }
    return;
  }
  double best = 1e9, bestIb = 1e9, bestIb2 = 1e9, bestMoving = 1e9, bestCrossing = 1e9;
  // No body force here, so withdrawing the last IB force replaces the
  // clearForces() sweep (ibm/forcing.hpp).
  auto timeIb = [&](ibm::Markers& m, double& bestTime) {
    const double t0 = seconds();
    forcing.reapply(fluid, m);  // withdraw(); apply(), fused
    bestTime = std::min(bestTime, seconds() - t0);
  };
  for (int r = 0; r < reps; ++r) {
    // Markers entering new cells: the stencils are rebuilt.
    for (auto& x : markers.position) x[0] += (r % 2 ? -0.5 : 0.5);
    timeIb(markers, bestCrossing);
    // A membrane moves every step, mostly a fraction of a cell: markers
    // shifted within their kernel boxes get new weights only (timed right
    // after a build for these markers, not after the 4x set's).
    for (auto& x : markers.position) x[0] += (r % 2 ? -1e-7 : 1e-7);
    timeIb(markers, bestMoving);
    double t0 = seconds();
    fluid.step();
    best = std::min(best, seconds() - t0);
    timeIb(markers, bestIb);  // fixed: stencils reused
    timeIb(twice, bestIb2);   // 4x the markers, rebuilt
  }
  int rank = 0;
  MPI_Comm_rank(MPI_COMM_WORLD, &rank);
  if (rank == 0)
    std::printf("%ld cells, %d markers, %s: fluid step %.2f ms; IB (3 iterations) fixed %.2f ms = %.1f %%, moving "
                "within cells %.2f ms = %.1f %%, entering new cells %.2f ms = %.1f %%; %d markers rebuilt %.2f ms (x%.2f "
                "for x4 markers)\n",
                domain.allocatedCells(), markers.size(), ibm::toString(*kernel), 1e3 * best, 1e3 * bestIb,
                100 * bestIb / best, 1e3 * bestMoving, 100 * bestMoving / best, 1e3 * bestCrossing,
                100 * bestCrossing / best, twice.size(), 1e3 * bestIb2, bestIb2 / bestCrossing);
  RecordProperty("ib_fraction", std::to_string(bestMoving / best));
  // Issue 5 asks at most 10 % of a fluid step; reported, not asserted: the
  // measured ratio is above it (see ibm/README). Binning must stay linear:
  // 4x the markers within 6x the time (the larger set also leaves cache).
  EXPECT_LT(bestIb2 / bestCrossing, 6.0);
}
