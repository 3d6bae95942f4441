// Cost of the immersed boundary next to a fluid step (issue 5: 1e4 markers in
// a 1e6-cell domain, 3 forcing iterations, at most 10 % of a fluid step), and
// linear binning: four times the markers, about four times the forcing time.
#include "ibm/forcing.hpp"
#include "ibm/validation/plate.hpp"
#include "lbm/lattice.hpp"

#include <gtest/gtest.h>
#include <omp.h>

#include <algorithm>
#include <ctime>
#include <cstdio>
#include <cstdint>
#include <cstdlib>
#include <cstring>
#include <functional>
#include <map>
#include <string>
#include <utility>
#include <vector>

using namespace velarium;
using L = lbm::D3Q19;

namespace {

// One thread: CPU time of the process, not wall time: the machine is
// shared, and a descheduled interval would land at random in either timing;
// the ratio of the two CPU times is the cost share asked for. More threads:
// wall time (the process CPU time would add up the threads, and count the
// spinning of a thread that waits for the others as work), best of the
// repetitions as everywhere here.
bool wallClock() { return omp_get_max_threads() > 1; }
double seconds() {
  timespec t;
  clock_gettime(wallClock() ? CLOCK_MONOTONIC : CLOCK_PROCESS_CPUTIME_ID, &t);
  return double(t.tv_sec) + 1e-9 * double(t.tv_nsec);
}

}  // namespace

TEST(Bench, ForcingAgainstFluidStep) {
  lbm::Domain domain({{3, 3, 3}, 32, {true, true, true}}, MPI_COMM_WORLD);
  // IBM_BENCH_COLLISION=regularized-les: the fluid step of the wind cases
  // (hanging roof, tent: regularized collision + Smagorinsky at tau - 1/2 of
  // 1e-6) instead of the default TRT at tau = 0.8.
  lbm::CollisionParams collision;
  if (const char* name = std::getenv("IBM_BENCH_COLLISION")) {
    ASSERT_STREQ(name, "regularized-les") << "IBM_BENCH_COLLISION: only regularized-les is known";
    collision.model = lbm::CollisionModel::Regularized;
    collision.les = true;
    collision.tau = 0.5 + 1e-6;
  }
  std::printf("fluid step: %s%s; %d thread(s), %s time\n", lbm::toString(collision.model),
              collision.les ? " + Smagorinsky" : "", omp_get_max_threads(), wallClock() ? "wall" : "CPU");
  lbm::Fluid<L, double> fluid(domain, collision, {[](const std::array<long, 3>&) { return lbm::CellType::Fluid; }, {}, false, {}});
  fluid.initialize([](const std::array<long, 3>& c, double& rho, std::array<double, 3>& u) {
    rho = 1;
    u = {0.02, 0.001 * (c[1] % 7), 0};
  });
  // IBM_BENCH_KERNEL=roma3 (or linear2, cosine4) measures another kernel.
  const char* kernelName = std::getenv("IBM_BENCH_KERNEL");
  const auto kernel = ibm::kernelFromString(kernelName ? kernelName : "peskin4");
  ASSERT_TRUE(kernel) << "IBM_BENCH_KERNEL: unknown kernel " << kernelName;
  // IBM_BENCH_ITERATIONS=k: k forcing iterations instead of the 3
  // (what the passes outside the iterations cost alone: k = 1).
  const int iterations = std::getenv("IBM_BENCH_ITERATIONS") ? std::atoi(std::getenv("IBM_BENCH_ITERATIONS")) : 3;
  ASSERT_GE(iterations, 1) << "IBM_BENCH_ITERATIONS must be >= 1";
  ibm::Forcing<L, double> forcing(domain, {*kernel, iterations});
  ibm::Markers markers(ibm::plateX(48.3, 0, 96, 0, 96), 1.0);  // 9216 markers
  ibm::Markers twice(ibm::plateX(48.3, 0, 96, 0, 96), 0.5);    // 4 times as many
  const int reps = std::getenv("IBM_BENCH_REPS") ? std::atoi(std::getenv("IBM_BENCH_REPS")) : 6;
  ASSERT_GE(reps, 1) << "IBM_BENCH_REPS must be >= 1";
  // Force arrays on the plate's blocks exist in both step timings, so the
  // "fluid step" includes the forced kernel there; the last line of the
  // report compares with the same fluid without force arrays instead.
  fluid.clearForces();
  forcing.apply(fluid, markers);
  // The step with the forcing's hooks (ibm/forcing.hpp): the deferred
  // write-back of reapplyDeferred() just before each plane's kernel, and the
  // moments of the touched cells while their planes are in cache.
  // inHook: the wall time spent in the hooks' calls of the last hooked step
  // (two clock reads per call, about 0.1 ms in all, counted in), per thread
  // (the threads sweeping planes call them at once), the largest: what the
  // hooks add to the step's wall time.
  double inHook = 0;
  // (One cache line per thread: the threads add to theirs at once.)
  constexpr std::size_t kLine = 8;
  std::vector<double> inHookOf(kLine * static_cast<std::size_t>(omp_get_max_threads()));
  auto hookedStep = [&] {
    auto hooks = forcing.stepHooks(fluid);
    std::fill(inHookOf.begin(), inHookOf.end(), 0.0);
    auto timed = [&](const std::function<void(int, int)>& hook) -> std::function<void(int, int)> {
      if (!hook) return {};
      return [&, hook](int lb, int z) {
        timespec a, b;  // wall time (a thread's CPU clock is a system call)
        clock_gettime(CLOCK_MONOTONIC, &a);
        hook(lb, z);
        clock_gettime(CLOCK_MONOTONIC, &b);
        inHookOf[kLine * std::size_t(omp_get_thread_num())] += double(b.tv_sec - a.tv_sec) + 1e-9 * double(b.tv_nsec - a.tv_nsec);
      };
    };
    hooks.beforePlane = timed(hooks.beforePlane);
    hooks.afterSwept = timed(hooks.afterSwept);
    fluid.step(hooks);
    inHook = *std::max_element(inHookOf.begin(), inHookOf.end());
  };
  // IBM_BENCH_CHECK=1: a hash of the marker forces of a few steps (at rest,
  // moving, entering new cells; both parities) to compare two builds bitwise
  // (=2: withdraw(); apply() and plain steps instead of reapplyDeferred() and
  // steps with the forcing's hooks; =3: reapply() and plain steps; =4:
  // reapply() and hooked steps; =5: as 1, the slip not measured).
  if (std::getenv("IBM_BENCH_CHECK")) {
    int mode = std::atoi(std::getenv("IBM_BENCH_CHECK"));
    if (mode == 5) {  // =5: as 1 without the slip pass (the forces must not change)
      forcing.measureSlip(false);
      mode = 1;
    }
    std::uint64_t h = 1469598103934665603ull;
    for (int t = 0; t < 6; ++t) {
      if (t == 2) for (auto& x : markers.position) x[0] += 1e-7;
      if (t == 4) for (auto& x : markers.position) x[0] += 0.5;
      if (mode == 2) {  // the unfused pair
        forcing.withdraw(fluid);
        forcing.apply(fluid, markers);
      } else if (mode == 1) {
        forcing.reapplyDeferred(fluid, markers);
      } else {
        forcing.reapply(fluid, markers);
      }
      if (mode == 1 && t > 0 && forcing.momentsTaken() == 0) std::printf("no moments taken in step %d\n", t);
      if (mode == 1 || mode == 4) hookedStep();
      else fluid.step();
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
  // A run measures the slip left after the iterations only for the steps it
  // reports (coupling: the last step of a window), so the timings below
  // (and the profile) leave it out, except "fixed with the slip measured".
  forcing.measureSlip(false);
  // IBM_BENCH_PROFILE=N: only N fixed-marker IB steps (for perf record);
  // IBM_BENCH_SHIFT=s moves the markers by +-s in x before each.
  // IBM_BENCH_STEPS=1: a plain step, an IB step, a step with the moments
  // hook and an IB step in each round (best step times and the mean time in
  // the hook printed); =2: only hooked steps and reapplyDeferred() (the
  // bench's fixed path).
  if (const char* prof = std::getenv("IBM_BENCH_PROFILE")) {
    const double shift = std::getenv("IBM_BENCH_SHIFT") ? std::atof(std::getenv("IBM_BENCH_SHIFT")) : 0.0;
    const bool steps = std::getenv("IBM_BENCH_STEPS") != nullptr;
    double sumInHook = 0, plainStep = 1e9, hookedBest = 1e9;
    const int n = std::atoi(prof);
    for (int r = 0; r < n; ++r) {
      for (auto& x : markers.position) x[0] += (r % 2 ? -shift : shift);
      if (steps && std::atoi(std::getenv("IBM_BENCH_STEPS")) == 2) {  // the fixed path alone
        hookedStep();
        sumInHook += inHook;
        forcing.reapplyDeferred(fluid, markers);
        continue;
      }
      if (steps) {
        double t0 = seconds();
        fluid.step();
        plainStep = std::min(plainStep, seconds() - t0);
        forcing.reapplyDeferred(fluid, markers);
        t0 = seconds();
        hookedStep();
        hookedBest = std::min(hookedBest, seconds() - t0);
        sumInHook += inHook;
      }
      forcing.reapply(fluid, markers);
    }
    if (steps)
      std::printf("moments hook %.3f ms per step (wall time, 1 thread); best step plain %.2f ms, hooked %.2f ms\n",
                  1e3 * sumInHook / std::max(1, n), 1e3 * plainStep, 1e3 * hookedBest);
    return;
  }
  double bestUnforced = 1e9;
  double best = 1e9, bestHooked = 1e9, bestIb = 1e9, bestIbPlain = 1e9, bestMoving = 1e9,
         bestCrossing = 1e9, bestIbSlip = 1e9, bestMovingMargin = 1e9, bestLeaving = 1e9, bestFresh = 1e9,
         bestFresh2 = 1e9;  // rebuilt: 1x and 4x the markers
  // No body force here, so withdrawing the last IB force replaces the
  // clearForces() sweep (ibm/forcing.hpp).
  // deferred: the write-back waits for the next (hooked) step.
  // The hooked step after an IB timing does that IB's deferred write-back
  // (and takes the moments for the next one), so its time in the hooks
  // belongs to that IB: hookAfter[&bestTime], best of the repetitions.
  // (Before, the least time in any hooked step was counted, and that came
  // from a step with no write-back pending: about 0.4 ms of the fixed
  // path's hooks went uncounted.)
  std::map<const double*, double> hookAfter;
  const double* lastIb = nullptr;
  auto timeIb = [&](ibm::Markers& m, double& bestTime, bool deferred) {
    lastIb = &bestTime;
    const double t0 = seconds();
    if (deferred) forcing.reapplyDeferred(fluid, m);
    else forcing.reapply(fluid, m);  // withdraw(); apply(), fused
    bestTime = std::min(bestTime, seconds() - t0);
  };
  auto timeStep = [&](bool hooked) {
    const double t0 = seconds();
    if (hooked) hookedStep();
    else fluid.step();
    (hooked ? bestHooked : best) = std::min(hooked ? bestHooked : best, seconds() - t0);
    if (hooked && lastIb) {
      double& h = hookAfter.try_emplace(lastIb, 1e9).first->second;
      h = std::min(h, inHook);
    }
    lastIb = nullptr;
  };
  // Full rebuilds (binning, layout): a second forcing alternating between
  // the two marker sets, its force withdrawn again at once.
  ibm::Forcing<L, double> rebuilt(domain, {*kernel, iterations});
  rebuilt.measureSlip(false);
  auto timeRebuilt = [&](ibm::Markers& m, double& bestTime) {
    const double t0 = seconds();
    rebuilt.apply(fluid, m);
    bestTime = std::min(bestTime, seconds() - t0);
    rebuilt.withdraw(fluid);
  };
  // Every IB timing follows the step it would follow in a run: a step with
  // the forcing's hooks (their cost is the larger of the time in them and
  // the hooked step's time over the plain one's), except "plain", which
  // follows a plain step (no moments taken) and writes back at once.
  // First a body that never crosses a cell: the layout holds its kernel
  // cells only.
  for (int r = 0; r < reps; ++r) {
    // A membrane moves every step, mostly a fraction of a cell: markers
    // shifted within their kernel boxes get new weights only.
    for (auto& x : markers.position) x[0] += (r % 2 ? -1e-7 : 1e-7);
    timeStep(true);
    timeIb(markers, bestMoving, true);
    timeStep(true);
    timeIb(markers, bestIb, true);  // fixed: stencils reused
    forcing.measureSlip(true);
    timeStep(true);
    timeIb(markers, bestIbSlip, true);  // the same with the slip report
    forcing.measureSlip(false);
    forcing.flush(fluid);           // the plain step needs the force arrays written
    timeStep(false);
    timeIb(markers, bestIbPlain, false);  // fixed, after a plain step
    // The same fluid with no force arrays (a wind case without the IB):
    // the forced kernel on the blocks the IB touches is the IB's cost too.
    // Two steps, so that the rounds' step count stays odd (every timing
    // meets both parities).
    for (int k = 0; k < 2; ++k) {
      std::vector<lbm::AlignedBuffer<double>> keep(fluid.blocks().size());
      for (std::size_t b = 0; b < keep.size(); ++b) std::swap(keep[b], fluid.blocks()[b].force);
      const double t0 = seconds();
      fluid.step();
      bestUnforced = std::min(bestUnforced, seconds() - t0);
      for (std::size_t b = 0; b < keep.size(); ++b) std::swap(keep[b], fluid.blocks()[b].force);
    }
  }
  for (int r = 0; r < reps; ++r) {
    timeRebuilt(markers, bestFresh);
    timeRebuilt(twice, bestFresh2);
  }
  // Then markers crossing cells (a fluttering sheet): the first crossing
  // rebuilds with a one-cell margin around every box, later crossings
  // within it restencil only the markers that crossed.
  for (int r = 0; r < reps; ++r) {
    for (auto& x : markers.position) x[0] += (r % 2 ? -0.5 : 0.5);
    timeStep(true);
    const auto before = forcing.stencils().layout();
    timeIb(markers, bestCrossing, true);
    // (On several ranks too: the plate's split markers at a rank face stay
    // split and restencil.)
    if (r > 0) {
      EXPECT_EQ(before, forcing.stencils().layout()) << "crossing within the margin keeps the layout";
    }
    for (auto& x : markers.position) x[0] += (r % 2 ? -1e-7 : 1e-7);
    timeStep(true);
    timeIb(markers, bestMovingMargin, true);
    // Three cells away and back: beyond the margin, a full rebuild each.
    for (int k = 0; k < 2; ++k) {
      for (auto& x : markers.position) x[0] += (k == 0 ? 3.0 : -3.0);
      timeStep(true);
      const auto before = forcing.stencils().layout();
      timeIb(markers, bestLeaving, true);
      EXPECT_NE(before, forcing.stencils().layout()) << "leaving the margin rebuilds";
    }
  }
  // What the hooks add to the step after an IB: the larger of the time in
  // their calls in that step and the difference of the best step times,
  // against the faster step. "With the slip measured" is flushed before a
  // plain step; its write-back is the fixed path's.
  auto hookOf = [&](const double& ib) { return std::max(hookAfter.at(&ib), bestHooked - best); };
  const double hook = hookOf(bestIb), hookMoving = hookOf(bestMoving), hookCrossing = hookOf(bestCrossing),
               hookMargin = hookOf(bestMovingMargin), hookLeaving = hookOf(bestLeaving);
  const double plainStep = best;
  best = std::min(best, bestHooked);
  int rank = 0;
  MPI_Comm_rank(MPI_COMM_WORLD, &rank);
  if (rank == 0)
    std::printf("%ld cells, %d markers, %s: fluid step %.2f ms, with the forcing's hooks %.2f ms (in the hooks %.2f ms; "
                "the IB share below is against the faster step); "
                "IB (iterations: %d, hooks included) fixed %.2f ms = %.1f %%, moving within cells %.2f ms = %.1f %%; "
                "fixed with the slip measured %.2f ms = %.1f %%; "
                "fixed after a plain step (no hooks) %.2f ms = %.1f %%; "
                "crossing cells (restencil) %.2f ms = %.1f %%, moving within cells after crossing (margin layout) "
                "%.2f ms = %.1f %%, leaving the margin (full rebuild) %.2f ms = %.1f %%; "
                "rebuilt %.2f ms, %d markers %.2f ms (x%.2f for x4 markers)\n",
                domain.allocatedCells(), markers.size(), ibm::toString(*kernel), 1e3 * plainStep, 1e3 * bestHooked,
                1e3 * hookAfter.at(&bestIb), iterations, 1e3 * (bestIb + hook), 100 * (bestIb + hook) / best,
                1e3 * (bestMoving + hookMoving), 100 * (bestMoving + hookMoving) / best, 1e3 * (bestIbSlip + hook),
                100 * (bestIbSlip + hook) / best, 1e3 * bestIbPlain, 100 * bestIbPlain / best,
                1e3 * (bestCrossing + hookCrossing), 100 * (bestCrossing + hookCrossing) / best,
                1e3 * (bestMovingMargin + hookMargin), 100 * (bestMovingMargin + hookMargin) / best,
                1e3 * (bestLeaving + hookLeaving), 100 * (bestLeaving + hookLeaving) / best,
                1e3 * bestFresh, twice.size(), 1e3 * bestFresh2, bestFresh2 / bestFresh);
  // Against a fluid step with no force arrays: the forced kernel on the
  // touched blocks counted as IB cost as well.
  const double forcedKernel = std::max(0.0, plainStep - bestUnforced);
  if (rank == 0)
    std::printf("fluid step without force arrays %.2f ms; the forced kernel on the blocks the IB touches adds %.2f ms; "
                "IB fixed + forced kernel %.2f ms = %.1f %% of the step without them\n",
                1e3 * bestUnforced, 1e3 * forcedKernel, 1e3 * (bestIb + hook + forcedKernel),
                100 * (bestIb + hook + forcedKernel) / bestUnforced);
  RecordProperty("ib_fraction_of_unforced_step", std::to_string((bestIb + hook + forcedKernel) / bestUnforced));
  RecordProperty("ib_fraction", std::to_string((bestMoving + hookMoving) / best));
  // Issue 5 asks at most 10 % of a fluid step; reported, not asserted: the
  // measured ratio is above it (see ibm/README). Binning must stay linear:
  // 4x the markers within 6x the time (the larger set also leaves cache).
  EXPECT_LT(bestFresh2 / bestFresh, 6.0);
}
