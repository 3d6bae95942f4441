#include "ibm/checks.hpp"

#include "io/input_error.hpp"

#include <cmath>
#include <sstream>

namespace velarium::ibm {

void checkMarkersInDomain(const lbm::Domain& domain, const Markers& markers) {
  const auto N = domain.cells();
  const auto& periodic = domain.spec().periodic;
  const int n = domain.spec().blockSize;
  for (int m = 0; m < markers.size(); ++m) {
    const auto& x = markers.position[m];
    bool inside = true;
    std::array<long, 3> cell{};
    for (int a = 0; a < 3; ++a) {
      if (!std::isfinite(x[a]) || (!periodic[a] && (x[a] < 0 || x[a] > double(N[a])))) inside = false;
      const long c = long(std::floor(x[a]));
      cell[a] = std::min(c, long(N[a]) - 1);
    }
    if (inside) {
      cell = domain.wrap(cell);
      inside = bool(domain.neighbor({int(cell[0] / n), int(cell[1] / n), int(cell[2] / n)}, {0, 0, 0}));
    }
    if (!inside) {
      std::ostringstream msg;
      msg << "immersed boundary: marker " << m << " (element " << markers.element[m] << ") at lattice position ("
          << x[0] << ", " << x[1] << ", " << x[2] << ") lies outside the fluid domain [0, " << N[0] << "] x [0, "
          << N[1] << "] x [0, " << N[2] << "] or in a block without fluid: move the membrane or enlarge the domain";
      throw io::InputError(msg.str());
    }
  }
}

}  // namespace velarium::ibm
