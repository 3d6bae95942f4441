#pragma once
// The collision operators the kernels are instantiated for, and their
// run-time parameters in lattice units.
#include <cstdint>

namespace velarium::lbm {

enum class CollisionModel : std::uint8_t {
  BGK,          // single relaxation time
  TRT,          // two relaxation times; the magic parameter fixes wall location
  Regularized,  // BGK on the Hermite-projected non-equilibrium: stable at high Re
  // Not a case's choice: the kernel instantiation Fluid picks for
  // Regularized with CollisionParams::recursive (one relaxation loop per
  // instantiation: with both in one, GCC stopped inlining the kernel and
  // it ran 3.5 times slower).
  RecursiveRegularized,
};

const char* toString(CollisionModel m);

struct CollisionParams {
  CollisionModel model = CollisionModel::TRT;
  double tau = 0.8;              // molecular relaxation time (nu = (tau - 1/2)/3)
  double magic = 3.0 / 16.0;     // TRT Lambda = (tau+ - 1/2)(tau- - 1/2)
  bool les = false;              // Smagorinsky eddy viscosity from the local non-equilibrium stress
  double smagorinsky = 0.14;     // C_s
  // Regularized only: relaxation time of the trace of the non-equilibrium
  // stress, i.e. a bulk viscosity (2/9)(tauBulk - 1/2) of its own; 0 keeps
  // the shear tau (the standard model). Why: at tau - 1/2 ~ 1e-7 nothing
  // damps the lattice's acoustic waves, which then ring across a periodic
  // or slip-walled span (lbm/validation/README.md, the ABL study).
  double bulkTau = 0;
  // Regularized only: recursive regularization (Malaspinas 2015, Coreixas et
  // al. 2017): the equilibrium and the rebuilt non-equilibrium carry the
  // third-order Hermite terms the lattice supports, the latter from the
  // second-order ones, a3 = u a2 + ... (more stable at tau -> 1/2).
  bool recursive = false;

  // The model as a case names it (fluid.collision): recursive_regularized
  // for Regularized with recursive.
  CollisionModel effectiveModel() const {
    return model == CollisionModel::Regularized && recursive ? CollisionModel::RecursiveRegularized : model;
  }
};

}  // namespace velarium::lbm
