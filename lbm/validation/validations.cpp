#include "lbm/validation/validations.hpp"

#include "lbm/validation/checks.hpp"

namespace velarium::lbm {

// Each entry names a check that lives beside it in this folder.
std::vector<io::Validation> validations() {
  using namespace validation;
  return {
      {"poiseuille", "force-driven channel, D3Q19/D3Q27, double/float: L2 error vs parabola and its order",
       poiseuille},
      {"taylor-green", "2D Taylor-Green vortex: decay rate vs 2 nu k^2 and its order (diffusive scaling)",
       taylorGreen},
      {"channel-inlet-outlet", "velocity inlet to pressure outlet: section flux, profile, pressure gradient",
       channelInletOutlet},
      {"cavity-ghia", "lid-driven cavity Re=100: centreline u vs Ghia, Ghia & Shin (1982) Table I", cavityGhia},
      {"parallel-identity", "walls, inlet, outlet, obstacle, sparse blocks: ranks and threads give the same field",
       parallelIdentity},
      {"conservation", "mass in a closed box, momentum in a periodic box, Galilean shift of a shear wave",
       conservation},
      {"schaefer-turek-2d1", "cylinder in a channel, Re=20: c_D, c_L, dp vs Schaefer & Turek (1996)", schaeferTurek},
      {"schaefer-turek-3d1z", "cylinder in a square channel, Re=20: c_D, c_L, dp vs Schaefer & Turek (1996) (--full)",
       schaeferTurek3D1Z},
      {"schaefer-turek-2d2", "cylinder in a channel, Re=100, shedding: St, c_D,max, c_L,max vs Schaefer & Turek (--full)",
       schaeferTurek2D2},
      {"voxelization", "sphere of 20 cells diameter from an STL mesh (OpenVDB) and as a primitive: volume",
       voxelization},
      {"free-slip", "specular-reflection faces: half channel vs the doubled parabola, slip sides vs periodic",
       freeSlip},
      {"turbulent-inflow", "divergence-free von Karman inflow turbulence: intensity and integral length 3.5 cells in",
       turbulentInflow},
      {"atmospheric-boundary-layer",
       "empty-domain ABL, log inlet over rough ground: u(z_ref) inlet to outlet, log-law wall function vs bounce-back, "
       "inflow turbulence intensity (and, --full, integral length) 3.5 cells in",
       atmosphericBoundaryLayer},
      {"high-re-stability",
       "square prism in 20 m/s wind, Re=1.3e7, regularized and recursive regularized + Smagorinsky LES: no NaN, speed, mass, c_D (50 flow-throughs --full)",
       highReStability},
  };
}

}  // namespace velarium::lbm
