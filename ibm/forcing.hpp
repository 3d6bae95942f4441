#pragma once
// Multi-direct forcing (Wang, Fan & Luo 2008, here with Guo's half-force
// velocity): per fluid step, the velocity u* the fluid would have without the
// immersed boundary is interpolated at the markers, a force density
// F = 2 rho (U - u) is spread that brings it to the marker velocity U, the
// grid velocity is corrected by f / (2 rho), and the loop repeats k times so
// neighbouring markers stop undoing each other. The accumulated force is
// added to fluid.force() for the Guo kernel.
//
// Usage per step: fluid.clearForces(); add body forces; forcing.apply(fluid,
// markers); fluid.step(). With body forces constant in time, withdraw()
// replaces the clearing and re-adding: forcing.withdraw(fluid); apply; step,
// or, the same bitwise and cheaper, forcing.reapply(fluid, markers); step,
// or cheaper still, forcing.reapplyDeferred(fluid, markers);
// fluid.step(forcing.stepHooks(fluid)) (the moments and the write-back run
// inside the step, while the planes are in cache).
// The forcing adds to whatever force is already there and counts its
// half-shift in u*, so body forces and the IB combine exactly.
//
// Kernel weights are renormalized over the fluid cells of each support (the
// rest is wall, or no block): near a wall a marker keeps a consistent
// interpolation, and the spread force sums to the Lagrangian one to round-off.
//
// Cost: the stencils (stencils.hpp) are built once per step (kept while the
// markers stay put), the moments of the touched cells are read once, and the
// k iterations work on compact scratch fields with 4-wide row strips. Only
// the partial sums of markers split over ranks travel through MPI per pass,
// plus one gather of the marker forces at the end. Sums run over markers with OpenMP
// (one thread per marker, fixed order); spreads over threads that each own
// a range of cells, every cell getting its terms in marker order.
#include "ibm/kernels/kernel.hpp"
#include "ibm/markers.hpp"
#include "ibm/stencils.hpp"
#include "ibm/support.hpp"
#include "lbm/fluid.hpp"

#include <array>
#include <cstdint>
#include <vector>

namespace velarium::ibm {

// What the markers impose on the fluid: the whole velocity (no slip), or only
// its normal component (impermeable and shear free: at the Reynolds numbers
// of wind on roofs the skin friction is small against the pressure, while a
// diffuse no-slip layer a kernel wide on a coarse grid drags far too much).
enum class Tangential { NoSlip, FreeSlip };

struct ForcingParams {
  KernelType kernel = KernelType::Peskin4;
  int iterations = 4;  // forcing iterations per step (>= 1)
  Tangential tangential = Tangential::NoSlip;
};

struct ForcingReport {
  double slipBefore = 0;    // max |U - u*| over markers before forcing (lattice velocity; free slip: normal part)
  double slipMax = 0;       // max |U - u| after the k iterations (NaN: not measured, Forcing::measureSlip)
  double slipRms = 0;       // rms |U - u| after the k iterations (NaN: not measured)
  std::array<double, 3> lagrangianForce{0, 0, 0};  // sum of force * area: the force on the fluid
  std::array<double, 3> eulerianForce{0, 0, 0};    // sum of the spread cell forces, all ranks
};

template <class L, class Real>
class Forcing {
 public:
  Forcing(const lbm::Domain& domain, ForcingParams params);
  const ForcingParams& params() const { return params_; }

  // Sets markers.force and adds the spread force to fluid.force(). Collective.
  ForcingReport apply(lbm::Fluid<L, Real>& fluid, Markers& markers);
  // Restores the force arrays to what they held before the last apply(),
  // exactly: with constant body forces a step is withdraw(); apply(); step()
  // and no clearForces() sweep over whole blocks is needed.
  void withdraw(lbm::Fluid<L, Real>& fluid);
  // withdraw(); apply(fluid, markers), bitwise the same, cheaper: while the
  // markers keep their cells, the force there after withdraw() is the saved
  // copy, so it is not written back to the blocks, u* takes its half force
  // from the copy, and the write-back stores copy + IB force (one pass over
  // the blocks' force entries instead of three).
  ForcingReport reapply(lbm::Fluid<L, Real>& fluid, Markers& markers);
  // Whether the fluid's force arrays still hold what the last apply() left
  // (so reapply() may withdraw it); forgetForce() after they were replaced
  // from elsewhere (a rollback, a checkpoint): the next reapply() is then an
  // apply() on whatever the caller put there.
  bool holdsForce() const { return withdrawable_; }
  void forgetForce() { withdrawable_ = pending_ = false; }
  // reapply() whose write-back into the force arrays waits for the next
  // step, which writes each plane's IB force just before its kernel reads
  // it (from cache then: as a pass of its own the write-back fetched each
  // touched row's force lines from memory, 0.6 ms of 3 in the bench, 0.13
  // ms when hot). That step must get this forcing's stepHooks(); before
  // anything else reads or writes the force arrays (a PressureProbe reads
  // them), call flush(). Bitwise the same flow and report. (After a rebuild
  // of the stencils it writes at once, as reapply().)
  ForcingReport reapplyDeferred(lbm::Fluid<L, Real>& fluid, Markers& markers);
  void flush(lbm::Fluid<L, Real>& fluid);
  // Hooks for the step right after apply() or reapply*() (made anew for each
  // step; a caller's own beforeNaturalPlane may be set in them):
  //  - beforePlane: the deferred write-back, plane by plane;
  //  - afterSwept: the moments of the touched cells of each swept plane
  //    (lbm::Fluid::SweptHook), taken while its populations are still in
  //    cache, for the next apply() or reapply() right after that step
  //    (bitwise what it would read then; the cells not taken, near block
  //    faces and walls or at the ends of a thread's share, are read there as
  //    before). They are used if the markers keep their cells (moving within
  //    them is fine); a caller that changes populations between the step and
  //    apply() (other than next to non-fluid cells: obstacle links) calls
  //    forgetMoments().
  typename lbm::Fluid<L, Real>::StepHooks stepHooks(lbm::Fluid<L, Real>& fluid);
  void forgetMoments() { early_.fluid = nullptr; }
  // Whether apply() and reapply*() measure the slip left after the k
  // iterations (slipMax, slipRms; on by default). It takes one velocity
  // pass more than the forcing needs (about a tenth of the IB time in the
  // bench, 3 iterations), so a run steps with it off and turns it on for the
  // steps it reports (the marker and cell forces are the same either way).
  void measureSlip(bool on) { measureSlip_ = on; }
  // Rows of touched cells whose moments the last apply() took from the hook.
  long momentsTaken() const { return momentsTaken_; }
  // The stencils (their layout shows whether a move kept the cells).
  const Stencils& stencils() const { return stencils_; }
  // The stencils are kept while the markers stay put; call this after
  // rewriting cell types in place (moving obstacles), before the next apply.
  void cellTypesChanged() { stencils_.invalidate(); }

 private:
  // u* (with the half force already there), rho and zero force into the
  // stencils' scratch fields of every touched cell.
  // restored: the touched cells' force is saved_ (see reapply), read from there.
  void loadMoments(lbm::Fluid<L, Real>& fluid, bool restored);
  // stepHooks' moments for one plane: the population sums of its rows.
  void takeMoments(const lbm::Fluid<L, Real>& fluid, int localBlock, int z, bool oddNext);
  void takePlane(const lbm::Fluid<L, Real>& fluid, int localBlock, int z, bool oddNext);
  // faceMasks_ for the current stencil layout.
  void updateFaceMasks(const lbm::BlockShape& shape);
  // apply() once the stencils are built.
  // defer (restored only): no write-back, pending_ instead.
  ForcingReport forceBuilt(lbm::Fluid<L, Real>& fluid, Markers& markers, bool restored, bool defer);
  ForcingReport reapply(lbm::Fluid<L, Real>& fluid, Markers& markers, bool defer);
  // saved_ + the IB force into the blocks' kernel cells of rows [first, last).
  void writeBack(lbm::Fluid<L, Real>& fluid, int first, int last);
  // Weighted sums of C scratch fields at every marker this rank computes
  // (Weight: the weight sum first, see Stencils::sum).
  template <int C, bool Weight = false>
  void interpolate(const std::array<Field, C>& fields, std::vector<double>& out, MPI_Comm comm);
  // Weighted sums of f / (2 rho) at every marker this rank computes: the
  // velocity change by the force spread so far (the iterations).
  void interpolateVelocity(std::vector<double>& out, MPI_Comm comm);

  ForcingParams params_;
  Stencils stencils_;
  // Per-step work arrays, kept so their memory is reused.
  std::vector<double> first_, result_, splitBuf_, gather_, W_, rhoM_, scale_;
  std::vector<std::array<double, 3>> uM_, force_, dF_;  // dF_: this iteration's force change per marker
  std::vector<std::array<Real, 3>> saved_;  // force before the last apply, per stencils_.cells()
  // saved_ is all +0 (no body force on the touched cells): the write-back
  // copies the IB force, and u* adds no saved force (half the cold data the
  // write-back in the step reads).
  bool savedZero_ = false;
  bool withdrawable_ = false;
  bool measureSlip_ = true;
  bool pending_ = false;  // a deferred write-back waits for the next step (or flush)
  // Moments taken during a step (stepHooks): rho and the populations'
  // momentum (no force yet) in the RHO, UX, UY, UZ fields of the rows marked
  // in `taken`, valid at fluid time `time` for stencil layout `layout`.
  struct EarlyMoments {
    const lbm::Fluid<L, Real>* fluid = nullptr;
    long time = -1;
    std::uint64_t layout = 0;
    std::vector<std::uint8_t> taken;  // per stencils_.rows()
  } early_;
  long momentsTaken_ = 0;
  // Per stencils_.rows(): the ghost-sourced populations of a row next to a
  // block's y or z face (summed in two parts, forcing.cpp's rowSums), or 0.
  std::vector<std::uint32_t> faceMasks_;
  std::uint64_t faceMaskLayout_ = 0;
};

// Rho and velocity (with the half-shift of the force already in the block's
// force array) of local cells, at the fluid's current parity.
template <class L, class Real>
void cellMoments(lbm::Fluid<L, Real>& fluid, const std::vector<Support::Cell>& cells, std::vector<double>& rho,
                 std::vector<std::array<double, 3>>* u);

template <class L, class Real>
std::vector<const std::uint8_t*> cellTypes(const lbm::Fluid<L, Real>& fluid) {
  std::vector<const std::uint8_t*> t;
  for (const auto& b : fluid.blocks()) t.push_back(b.type.data());
  return t;
}

}  // namespace velarium::ibm
