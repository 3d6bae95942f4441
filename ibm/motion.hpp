#pragma once
// Prescribed membrane motion for one-way checks without a structure solver:
// the reference surface moved rigidly (translation + rotation about a
// centre), harmonically (x0 + A sin(2 pi f t + phase)), or by a table of
// displacements linearly interpolated in time. Lattice units, t in steps.
#include "ibm/surface.hpp"

#include <array>
#include <vector>

namespace velarium::ibm {

struct PrescribedMotion {
  enum class Kind { Rigid, Harmonic, Table };
  Kind kind = Kind::Rigid;
  // Rigid: x = c + R(omega t) (x0 - c) + v t.
  std::array<double, 3> velocity{0, 0, 0};
  std::array<double, 3> angularVelocity{0, 0, 0};  // rad per step, axis = direction
  std::array<double, 3> centre{0, 0, 0};
  // Harmonic: displacement A sin(2 pi f t + phase).
  std::array<double, 3> amplitude{0, 0, 0};
  double frequency = 0;  // cycles per step
  double phase = 0;
  // Table: displacement at times (ascending); held constant outside.
  std::vector<double> times;
  std::vector<std::array<double, 3>> displacements;

  // The reference surface moved to time t, node velocities filled in.
  Surface at(const Surface& reference, double t) const;
};

}  // namespace velarium::ibm
