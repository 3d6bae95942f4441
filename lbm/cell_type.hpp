#pragma once
// What a cell is. Fluid cells are updated; every other type is a boundary that
// the link-wise rules of the kernel read (halfway, so the wall sits half a
// cell from the fluid cell centre).
#include <cstdint>

namespace velarium::lbm {

enum class CellType : std::uint8_t {
  Fluid = 0,
  Wall = 1,      // no-slip halfway bounce-back
  Velocity = 2,  // bounce-back with a prescribed velocity: moving lid, velocity inlet
  Pressure = 3,  // anti-bounce-back with a prescribed density: pressure outlet
};

}  // namespace velarium::lbm
