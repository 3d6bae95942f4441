#pragma once
// The lattice-Boltzmann fluid with the membrane immersed as markers, as the
// coupled loop's fluid: per fluid step the FE nodes are placed on the line
// from the window's start to the iterate of its end (at the step's middle),
// mapped to the markers (consistent), the multi-direct forcing is applied,
// the marker loads are summed; the window mean goes back to the nodes
// (conservative). snapshot()/restore() keep the whole fluid in memory.
//
// Load side: the IB force is the jump of the traction across the membrane.
// When the fluid on one side only stands in for a region at a reference
// pressure (a chamber under a cavity's membrane, with p = 0 at its far end),
// `dropSide` removes that side's pressure, measured by a probe `probeOffset`
// cells off the surface, so the membrane carries the other side's load alone.
#include "coupling/mapping/node_marker_map.hpp"
#include "coupling/sides.hpp"
#include "ibm/forcing.hpp"
#include "ibm/markers.hpp"
#include "ibm/pressure.hpp"
#include "lbm/fluid.hpp"
#include "lbm/solver/fluid_snapshot.hpp"
#include "lbm/units.hpp"

#include <functional>
#include <memory>
#include <optional>

namespace velarium::coupling {

enum class DropSide { None, Plus, Minus };  // plus: the side the marker normals point to

struct ImmersedFluidParams {
  ibm::ForcingParams forcing;
  double markerSpacing = 1.0;  // cells
  DropSide dropSide = DropSide::None;
  double probeOffset = 3;      // cells
};

// What one fluid step is beyond the lattice kernel: a case's fluid adds its
// obstacle links and sponge after the kernel and keeps its body force in the
// force fields (lbm::CaseFluid). step gets the forcing's plane hooks (the
// moments and the deferred write-back, ibm::Forcing::stepHooks) and must
// pass them to the lattice's step. Empty members mean Fluid::step(hooks) and
// Fluid::clearForces().
template <class L, class Real>
struct FluidStepHooks {
  std::function<void(const typename lbm::Fluid<L, Real>::StepHooks&)> step;
  std::function<void()> resetForces;
};

template <class L, class Real>
class ImmersedFluid final : public FluidSide {
 public:
  // reference: node positions of the FE interface (m), 3 per node;
  // topology: its elements (ibm::Surface with nodes in lattice units);
  // origin: SI position of lattice x = 0.
  ImmersedFluid(lbm::Fluid<L, Real>& fluid, const lbm::Units& units, const std::array<double, 3>& origin,
                const Eigen::VectorXd& reference, ibm::Surface topology, ImmersedFluidParams params,
                FluidStepHooks<L, Real> hooks = {});

  void snapshot() override;
  void restore() override;
  Eigen::VectorXd advance(const Eigen::VectorXd& d0, const Eigen::VectorXd& d1, double dt) override;
  double health() const override { return health_; }

  const ibm::Markers& markers() const { return markers_; }
  // Forcing report of the last fluid step (slip, Lagrangian force), the
  // window's last step after advance().
  const ibm::ForcingReport& lastForcing() const { return report_; }
  int stepsPer(double dt) const;
  double ibmSeconds() const { return ibmSeconds_; }
  double lbmSeconds() const { return lbmSeconds_; }
  double snapshotSeconds() const { return snapshotSeconds_; }
  std::size_t snapshotBytes() const { return snapshot_.bytes(); }

 private:
  lbm::Fluid<L, Real>& fluid_;
  lbm::Units units_;
  std::array<double, 3> origin_;
  Eigen::VectorXd reference_;
  ibm::Surface surface_;
  ImmersedFluidParams params_;
  FluidStepHooks<L, Real> hooks_;
  ibm::Markers markers_;
  ibm::ForcingReport report_;
  NodeMarkerMap map_;
  ibm::Forcing<L, Real> forcing_;
  std::optional<ibm::PressureProbe<L, Real>> probe_;
  lbm::FluidSnapshot<Real> snapshot_;
  double health_ = 0;
  double ibmSeconds_ = 0, lbmSeconds_ = 0, snapshotSeconds_ = 0;
};

}  // namespace velarium::coupling
