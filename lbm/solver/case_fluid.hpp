#pragma once
// The fluid of a case with its lattice and precision as template arguments:
// the lattice-Boltzmann Fluid plus what the case adds to every step
// (interpolated obstacle links, the outlet sponge) and its body force.
// makeFluidSolver() hands it out behind the FluidSolver interface; code that
// works on the populations itself (the immersed boundary of a coupled run)
// takes it typed and reaches the Fluid through lattice().
//
// Instantiated in case_fluid.cpp for D3Q19 and D3Q27 in double and float.
#include "lbm/fluid.hpp"
#include "lbm/ground/log_law_wall.hpp"
#include "lbm/inflow/inlet_layer.hpp"
#include "lbm/lattice.hpp"
#include "lbm/obstacles/obstacle_links.hpp"
#include "lbm/outflow/sponge_layer.hpp"
#include "lbm/solver/fluid_snapshot.hpp"
#include "lbm/solver/fluid_solver.hpp"

namespace velarium::lbm {

template <class L, class Real>
class CaseFluid final : public FluidSolver {
 public:
  CaseFluid(const FluidCase& c, MPI_Comm comm);

  // Kernel and ghost exchange with the inlet layer, wall functions and
  // sponge run chunk by chunk inside it (even steps), then the obstacle links.
  void step() override { step({}); }
  // The same with a caller's hooks (the immersed boundary's moments and
  // deferred write-back): its beforeNaturalChunk runs after the case's own.
  void step(const typename Fluid<L, Real>::StepHooks& extra);
  // Force fields back to the case's body force alone (zero without one):
  // what a step starts from before the immersed boundary adds its forcing.
  void resetForces();
  bool hasBodyForce() const;

  Fluid<L, Real>& lattice() { return fluid_; }
  const Fluid<L, Real>& lattice() const { return fluid_; }

  std::vector<ObstacleLoadSI> obstacleLoads() const override;
  long steps() const override { return fluid_.time(); }
  const Domain& domain() const override { return domain_; }
  const Units& units() const override { return units_; }
  const FluidCase& fluidCase() const override { return case_; }
  FieldSnapshot fields() const override;
  std::array<double, 4> probe(const std::array<double, 3>& x) const override;
  double maxLatticeSpeed() const override;
  void save(io::CheckpointWriter& out) const override;
  void load(const io::CheckpointReader& in) override;
  void snapshot() override;
  void restore() override;

 private:
  static DomainSpec spec(const FluidCase& c);
  static SpongeLayer<L, Real> makeSponge(const FluidCase& c, const Units& units, Fluid<L, Real>& fluid);
  static InletLayer<L, Real> makeInletLayer(const FluidCase& c, Fluid<L, Real>& fluid);
  static std::vector<LogLawWall<L, Real>> makeWallFunctions(const FluidCase& c, const Units& units,
                                                            Fluid<L, Real>& fluid);

  FluidCase case_;
  Units units_;
  ObstacleSet obstacles_;
  Domain domain_;
  Fluid<L, Real> fluid_;
  FluidSnapshot<Real> snapshot_;
  ObstacleLinks<L, Real> links_;
  SpongeLayer<L, Real> sponge_;
  InletLayer<L, Real> inlet_;
  std::vector<LogLawWall<L, Real>> grounds_;
};

extern template class CaseFluid<D3Q19, double>;
extern template class CaseFluid<D3Q19, float>;
extern template class CaseFluid<D3Q27, double>;
extern template class CaseFluid<D3Q27, float>;

}  // namespace velarium::lbm
