#include "coupling/immersed_fluid.hpp"

#include "lbm/lattice.hpp"

#include <mpi.h>

#include <chrono>
#include <limits>
#include <cmath>
#include <stdexcept>
#include <string>
#include <utility>

namespace velarium::coupling {

namespace {

double seconds() {
  return std::chrono::duration<double>(std::chrono::steady_clock::now().time_since_epoch()).count();
}

}  // namespace

template <class L, class Real>
ImmersedFluid<L, Real>::ImmersedFluid(lbm::Fluid<L, Real>& fluid, const lbm::Units& units,
                                      const std::array<double, 3>& origin, const Eigen::VectorXd& reference,
                                      ibm::Surface topology, ImmersedFluidParams params, FluidStepHooks<L, Real> hooks)
    : fluid_(fluid),
      units_(units),
      origin_(origin),
      reference_(reference),
      surface_(std::move(topology)),
      params_(params),
      hooks_(std::move(hooks)),
      forcing_(fluid.domain(), params.forcing) {
  const int n = int(reference.size() / 3);
  surface_.nodes.resize(n);
  surface_.velocities.assign(n, {0, 0, 0});
  for (int i = 0; i < n; ++i)
    for (int d = 0; d < 3; ++d) surface_.nodes[i][d] = (reference[3 * i + d] - origin[d]) / units.dx();
  if (!hooks_.step) hooks_.step = [&fluid](const typename lbm::Fluid<L, Real>::StepHooks& h) { fluid.step(h); };
  if (!hooks_.resetForces) hooks_.resetForces = [&fluid] { fluid.clearForces(); };
  markers_ = ibm::Markers(surface_, params.markerSpacing);
  map_ = NodeMarkerMap(surface_, markers_.element, markers_.local);
  if (params.dropSide != DropSide::None)
    probe_.emplace(fluid.domain(), params.forcing.kernel, ibm::PressureParams{params.probeOffset, 1, 0});
}

template <class L, class Real>
int ImmersedFluid<L, Real>::stepsPer(double dt) const {
  const double k = dt / units_.dt();
  const long r = std::lround(k);
  if (r < 1 || std::abs(k - double(r)) > 1e-6 * k)
    throw std::invalid_argument("coupling window " + std::to_string(dt) + " s is not a whole number of fluid steps (" +
                                std::to_string(units_.dt()) + " s)");
  return int(r);
}

template <class L, class Real>
void ImmersedFluid<L, Real>::snapshot() {
  const double t0 = seconds();
  snapshot_.capture(fluid_);
  snapshotSeconds_ += seconds() - t0;
}

template <class L, class Real>
void ImmersedFluid<L, Real>::restore() {
  const double t0 = seconds();
  snapshot_.restore(fluid_);
  forcing_.forgetForce();  // the force arrays are the window start's now
  forcing_.forgetMoments();  // and so are the populations
  snapshotSeconds_ += seconds() - t0;
}

template <class L, class Real>
Eigen::VectorXd ImmersedFluid<L, Real>::advance(const Eigen::VectorXd& d0, const Eigen::VectorXd& d1, double dt) {
  const int k = stepsPer(dt);
  const int n = int(reference_.size() / 3);
  const int M = markers_.size();
  std::vector<std::array<double, 3>> load(M, {0, 0, 0});  // lattice force on the structure, summed over steps
  // Nodes move with the constant window velocity, so positions and marker
  // velocities agree (the fluid sees no slip between them).
  for (int i = 0; i < n; ++i)
    for (int d = 0; d < 3; ++d) surface_.velocities[i][d] = units_.velocityToLattice((d1[3 * i + d] - d0[3 * i + d]) / dt);
  for (int s = 0; s < k; ++s) {
    const double t0 = seconds();
    const double w = (s + 0.5) / k;
    for (int i = 0; i < n; ++i)
      for (int d = 0; d < 3; ++d) {
        const double u = (1 - w) * d0[3 * i + d] + w * d1[3 * i + d];
        surface_.nodes[i][d] = (reference_[3 * i + d] + u - origin_[d]) / units_.dx();
      }
    markers_.update(surface_);
    // lastForcing() reports the window's last step: only its slip is measured.
    forcing_.measureSlip(s == k - 1);
    // The body force is constant, so while the force arrays hold the last
    // step's forcing, withdrawing it equals clearing and re-adding the body
    // force (bitwise), at a fraction of the cost (ibm/forcing.hpp); the
    // write-back into the force arrays waits for the step (its hooks), so
    // whatever reads them before it must flush().
    if (forcing_.holdsForce()) {
      report_ = forcing_.reapplyDeferred(fluid_, markers_);
    } else {
      hooks_.resetForces();
      report_ = forcing_.apply(fluid_, markers_);
    }
    for (int m = 0; m < M; ++m)
      for (int d = 0; d < 3; ++d) load[m][d] -= markers_.force[m][d] * markers_.area[m];
    if (probe_) {
      forcing_.flush(fluid_);  // the probe reads the force arrays
      // The dropped side pushed with p n (minus side) or -p n (plus side).
      const auto p = probe_->measure(fluid_, markers_);
      const bool plus = params_.dropSide == DropSide::Plus;
      for (int m = 0; m < M; ++m) {
        const double pm = plus ? p.plus[m] : p.minus[m];
        if (!std::isfinite(pm)) continue;
        const double sign = plus ? 1.0 : -1.0;
        for (int d = 0; d < 3; ++d) load[m][d] += sign * pm * markers_.normal[m][d] * markers_.area[m];
      }
    }
    const double t1 = seconds();
    hooks_.step(forcing_.stepHooks(fluid_));  // the forcing's moments and write-back inside the step
    const double t2 = seconds();
    ibmSeconds_ += t1 - t0;
    lbmSeconds_ += t2 - t1;
  }
  // Window mean in newtons.
  for (auto& f : load)
    for (double& c : f) c = units_.forceToSI(c / k);
  health_ = 0;
  for (std::size_t b = 0; b < fluid_.blocks().size(); ++b) {
    const auto mom = fluid_.macroscopic(int(b));
    for (std::size_t c = 0; c < mom.ux.size(); ++c) {
      const double s2 = mom.ux[c] * mom.ux[c] + mom.uy[c] * mom.uy[c] + mom.uz[c] * mom.uz[c];
      if (!std::isfinite(s2) || !std::isfinite(mom.rho[c])) health_ = std::numeric_limits<double>::quiet_NaN();
      else if (std::isfinite(health_)) health_ = std::max(health_, std::sqrt(s2));
    }
  }
  double global = 0;
  const double local = std::isfinite(health_) ? health_ : 1e300;
  MPI_Allreduce(&local, &global, 1, MPI_DOUBLE, MPI_MAX, fluid_.domain().comm());
  health_ = global >= 1e300 ? std::numeric_limits<double>::quiet_NaN() : global;
  return map_.toNodes(load);
}

template class ImmersedFluid<lbm::D3Q19, double>;
template class ImmersedFluid<lbm::D3Q19, float>;
template class ImmersedFluid<lbm::D3Q27, double>;
template class ImmersedFluid<lbm::D3Q27, float>;

}  // namespace velarium::coupling
