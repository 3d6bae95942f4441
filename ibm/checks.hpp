#pragma once
// Input checks run before a simulation starts (and by `velarium check`):
// each throws io::InputError (exit code 2) with the reason. The marker
// spacing and the pressure probe offset are checked where they are given
// (Markers, PressureProbe); this adds the placement in the fluid domain.
#include "ibm/markers.hpp"
#include "lbm/domain.hpp"

namespace velarium::ibm {

// Every marker inside the domain box on non-periodic axes and in an
// allocated (fluid-holding) block.
void checkMarkersInDomain(const lbm::Domain& domain, const Markers& markers);

}  // namespace velarium::ibm
