#include "ibm/validation/validations.hpp"

#include "ibm/validation/moving_plate.hpp"
#include "ibm/validation/plate_leakage.hpp"

namespace velarium::ibm {

// Each entry names a check that lives beside it in this folder.
std::vector<io::Validation> validations() {
  return {
      {"ibm_force_identity", "spread Eulerian force equals the Lagrangian force to 1e-12 (near a wall too)",
       forceIdentity},
      {"ibm_plate_leakage", "zero-thickness plate spanning a channel: flux <= 0.5 % of the Poiseuille flux",
       plateLeakage},
      {"ibm_galilean", "plate moving with a uniform flow feels no force", galileanPlate},
      {"ibm_oscillating_plate", "harmonically oscillating plate: periodic force, bitwise equal on 1 and N ranks",
       oscillatingPlate},
  };
}

}  // namespace velarium::ibm
