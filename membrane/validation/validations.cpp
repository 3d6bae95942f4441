#include "membrane/validation/validations.hpp"

#include "membrane/formfinding/validation/catenoid.hpp"
#include "membrane/formfinding/validation/sail.hpp"
#include "membrane/validation/structural.hpp"

namespace velarium::membrane {

// Each entry names a check that lives beside it in this folder.
std::vector<io::Validation> validations() {
  return {
      // Structural solver (elements, statics, dynamics).
      {"hencky", "clamped circular membrane under pressure against Hencky's w0 = C a (pa/Eh)^(1/3)", henckyMembrane},
      {"catenary", "cable under self weight against the elastic catenary (Irvine)", cableCatenary},
      {"cable_frequency", "pretensioned cable, first natural frequency against f1 = sqrt(T/mu)/(2L)", cableFrequency},
      {"generalized_alpha", "1-DOF oscillator: period error, algorithmic damping (Chung & Hulbert 1993), order",
       generalizedAlphaOscillator},
      // Form finding (membrane/formfinding).
      {"catenoid", "URS form finding of a soap film between two rings against the catenoid a cosh(z/a)",
       catenoidValidation},
      {"sail", "four-point sail with edge cables by URS: cable arcs of radius S/n", sailValidation},
  };
}

}  // namespace velarium::membrane
