#pragma once
// Turns the faces of a FluidCase into the cell-type and boundary-value
// functions the Fluid asks for (lattice units).
#include "lbm/fluid.hpp"
#include "lbm/options/fluid_case.hpp"

namespace velarium::lbm {

Geometry caseGeometry(const FluidCase& c);

}  // namespace velarium::lbm
