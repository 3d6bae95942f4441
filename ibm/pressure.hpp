#pragma once
// Two-sided pressure on a zero-thickness membrane: the pressure is probed at
// x + d n and x - d n, outside the smeared force layer, so each face gets its
// own value (p+, p-), the jump dp = p+ - p- loads the membrane, and with a
// reference dynamic pressure q the coefficients Cp+ = p+/q, Cp-, dCp follow.
// Lattice units: p = (rho - 1)/3 - pRef.
#include "ibm/kernels/kernel.hpp"
#include "ibm/markers.hpp"
#include "ibm/support.hpp"
#include "lbm/fluid.hpp"

#include <vector>

namespace velarium::ibm {

struct PressureParams {
  double offset = 3;              // d in cells; at least the kernel half-width
  double dynamicPressure = 1;     // q_ref, lattice units (rho u^2 / 2 of the reference flow)
  double referencePressure = 0;   // p_ref subtracted from (rho - 1)/3
};

struct TwoSidedPressure {
  // Per marker; NaN where a probe point has no fluid around it (beyond a wall).
  std::vector<double> plus, minus, jump;
  std::vector<double> cpPlus, cpMinus, cpJump;
  // Sum over markers of -jump * area * normal: the pressure force on the
  // membrane (the + side pushes against +n).
  std::array<double, 3> force{0, 0, 0};
};

template <class L, class Real>
class PressureProbe {
 public:
  // Throws io::InputError when the offset lies inside the kernel support
  // (the probe would read the smeared jump) or q_ref <= 0.
  PressureProbe(const lbm::Domain& domain, KernelType kernel, PressureParams params);
  TwoSidedPressure measure(lbm::Fluid<L, Real>& fluid, const Markers& markers);

 private:
  PressureParams params_;
  SupportBuilder builder_;
};

// Area-weighted mean of a per-marker value over each element (NaN for an
// element without markers or where a marker value is NaN).
std::vector<double> elementMean(const Markers& markers, const std::vector<double>& value, int elements);

}  // namespace velarium::ibm
