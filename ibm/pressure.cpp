#include "ibm/pressure.hpp"

#include "ibm/forcing.hpp"
#include "ibm/reduction.hpp"
#include "io/input_error.hpp"
#include "lbm/lattice.hpp"

#include <cmath>
#include <limits>
#include <string>

namespace velarium::ibm {

template <class L, class Real>
PressureProbe<L, Real>::PressureProbe(const lbm::Domain& domain, KernelType kernel, PressureParams params)
    : params_(params), builder_(domain, Kernel(kernel)) {
  const double hw = Kernel(kernel).halfWidth();
  if (!(params.offset >= hw))
    throw io::InputError("immersed boundary: pressure probe offset d = " + std::to_string(params.offset) +
                         " cells lies inside the " + toString(kernel) + " kernel support (half-width " +
                         std::to_string(hw) + "): the probes would read the smeared pressure jump; use d >= " +
                         std::to_string(hw) + " (default 3)");
  if (!(params.dynamicPressure > 0))
    throw io::InputError("immersed boundary: reference dynamic pressure " + std::to_string(params.dynamicPressure) +
                         " must be positive");
}

template <class L, class Real>
TwoSidedPressure PressureProbe<L, Real>::measure(lbm::Fluid<L, Real>& fluid, const Markers& markers) {
  const int nm = markers.size();
  const double d = params_.offset;
  // Probe points: all + side ones, then all - side ones.
  std::vector<std::array<double, 3>> probes(2 * std::size_t(nm));
  for (int m = 0; m < nm; ++m)
    for (int a = 0; a < 3; ++a) {
      probes[m][a] = markers.position[m][a] + d * markers.normal[m][a];
      probes[nm + m][a] = markers.position[m][a] - d * markers.normal[m][a];
    }
  const Support& s = builder_.build(probes, cellTypes(fluid), false);
  std::vector<double> rho;
  cellMoments<L, Real>(fluid, s.cells, rho, nullptr);
  std::vector<double> buf, r;
  reduceSupports(s, 2, fluid.domain().comm(), fluid.domain().rank(), buf, r, [&](int c, double w, double* out) {
    out[0] = w;
    out[1] = w * rho[c];
  });
  const double nan = std::numeric_limits<double>::quiet_NaN();
  auto pressure = [&](int p) { return r[2 * p] > 0 ? (r[2 * p + 1] / r[2 * p] - 1) / 3 - params_.referencePressure : nan; };
  TwoSidedPressure out;
  const double q = params_.dynamicPressure;
  for (int m = 0; m < nm; ++m) {
    const double pp = pressure(m), pm = pressure(nm + m);
    out.plus.push_back(pp);
    out.minus.push_back(pm);
    out.jump.push_back(pp - pm);
    out.cpPlus.push_back(pp / q);
    out.cpMinus.push_back(pm / q);
    out.cpJump.push_back((pp - pm) / q);
    if (std::isfinite(pp - pm))
      for (int a = 0; a < 3; ++a) out.force[a] -= (pp - pm) * markers.area[m] * markers.normal[m][a];
  }
  return out;
}

std::vector<double> elementMean(const Markers& markers, const std::vector<double>& value, int elements) {
  std::vector<double> sum(elements, 0.0), area(elements, 0.0);
  for (int m = 0; m < markers.size(); ++m) {
    sum[markers.element[m]] += value[m] * markers.area[m];
    area[markers.element[m]] += markers.area[m];
  }
  for (int e = 0; e < elements; ++e) sum[e] = area[e] > 0 ? sum[e] / area[e] : std::numeric_limits<double>::quiet_NaN();
  return sum;
}

template class PressureProbe<lbm::D3Q19, double>;
template class PressureProbe<lbm::D3Q19, float>;
template class PressureProbe<lbm::D3Q27, double>;
template class PressureProbe<lbm::D3Q27, float>;

}  // namespace velarium::ibm
