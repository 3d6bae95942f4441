#pragma once
// A FluidCase in lattice units for tests that build a fluid from a case:
// dx = dt = 1, so SI values are lattice values; nu = 1/30 (tau = 0.6),
// reference speed 0.1; the box [0, cells] with the given block size. The
// caller sets the collision model, the faces and what lies inside.
#include "lbm/options/fluid_case.hpp"

#include <array>

namespace velarium::lbm::test {

inline FluidCase latticeUnitsBox(const std::array<int, 3>& cells, int blockSize, CollisionModel model) {
  FluidCase c;
  c.collision.model = model;
  c.blockSize = blockSize;
  c.cells = cells;
  c.min = {0, 0, 0};
  c.max = {double(cells[0]), double(cells[1]), double(cells[2])};
  c.unitsInput.dx = 1;
  c.unitsInput.dt = 1;
  c.unitsInput.viscosity = 0.1 / 3;  // tau = 0.6
  c.unitsInput.referenceVelocity = 0.1;
  c.collision.tau = c.units().tau();
  return c;
}

}  // namespace velarium::lbm::test
