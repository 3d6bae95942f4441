#include "ibm/support.hpp"

#include "lbm/block_shape.hpp"
#include "lbm/cell_type.hpp"

#include <cmath>
#include <stdexcept>
#include <string>

namespace velarium::ibm {

SupportBuilder::SupportBuilder(const lbm::Domain& domain, Kernel kernel) : domain_(domain), kernel_(kernel) {
  localOf_.assign(domain.allBlocks().size(), -1);
  const auto& local = domain.localBlocks();
  for (std::size_t i = 0; i < local.size(); ++i) localOf_[local[i]] = int(i);
  cellMap_.resize(local.size());
  // A periodic axis shorter than the support would fold one support onto
  // itself and count a cell twice.
  const auto n = domain.cells();
  for (int a = 0; a < 3; ++a)
    if (domain.spec().periodic[a] && n[a] < kernel.points())
      throw std::invalid_argument("immersed boundary: periodic axis of " + std::to_string(n[a]) +
                                  " cells is narrower than the " + toString(kernel.type()) + " kernel support");
}

Support SupportBuilder::build(const std::vector<std::array<double, 3>>& points,
                              const std::vector<const std::uint8_t*>& types, bool strict) {
  const int P = kernel_.points();
  const double hw = kernel_.halfWidth();
  const int S = P * P * P;
  const int me = domain_.rank();
  const int n = domain_.spec().blockSize;
  const lbm::BlockShape shape(n);
  const auto N = domain_.cells();
  const auto& periodic = domain_.spec().periodic;

  Support s;
  s.slots = S;
  const std::size_t np = points.size();
  s.weight.assign(np * S, 0.0);
  s.cell.assign(np * S, -1);
  s.split.assign(np, 0);
  s.owner.assign(np, -1);
  s.offset.assign(np, 0);

  for (std::size_t p = 0; p < np; ++p) {
    std::array<long, 3> i0;
    std::array<std::array<double, 4>, 3> phi;
    bool outside = false;
    for (int a = 0; a < 3; ++a) {
      const double x = points[p][a];
      if (std::isfinite(x) && (periodic[a] || (x >= 0 && x <= double(N[a])))) continue;
      outside = true;
      if (strict)
        throw std::runtime_error("immersed boundary: point " + std::to_string(p) + " at " + std::to_string(x) +
                                 " on axis " + std::to_string(a) + " left the fluid domain [0, " +
                                 std::to_string(N[a]) + "]");
    }
    s.offset[p] = s.units;
    if (outside) {
      s.units += 1;
      continue;
    }
    for (int a = 0; a < 3; ++a) {
      const double x = points[p][a];
      // Cell i has its centre at i + 1/2; the first cell with |r| < hw.
      i0[a] = long(std::floor(x - 0.5 - hw)) + 1;
      for (int j = 0; j < P; ++j) phi[a][j] = kernel_(x - 0.5 - double(i0[a] + j));
    }
    int first = -1;
    bool split = false;
    int slot = 0;
    for (int jz = 0; jz < P; ++jz)
      for (int jy = 0; jy < P; ++jy)
        for (int jx = 0; jx < P; ++jx, ++slot) {
          std::array<long, 3> c = domain_.wrap({i0[0] + jx, i0[1] + jy, i0[2] + jz});
          if (c[0] < 0 || c[0] >= N[0] || c[1] < 0 || c[1] >= N[1] || c[2] < 0 || c[2] >= N[2]) continue;
          const std::array<int, 3> bc{int(c[0] / n), int(c[1] / n), int(c[2] / n)};
          const auto gid = domain_.neighbor(bc, {0, 0, 0});
          if (!gid) continue;
          const int rank = domain_.block(*gid).rank;
          if (first < 0) first = rank;
          else if (rank != first) split = true;
          if (rank != me) continue;
          const int lb = localOf_[*gid];
          const auto idx = shape.index(int(c[0] - long(bc[0]) * n) + 1, int(c[1] - long(bc[1]) * n) + 1,
                                       int(c[2] - long(bc[2]) * n) + 1);
          if (lbm::CellType(types[lb][idx]) != lbm::CellType::Fluid) continue;
          auto& map = cellMap_[lb];
          if (map.empty()) map.assign(shape.cells, -1);
          if (map[idx] < 0) {
            map[idx] = int(s.cells.size());
            s.cells.push_back({lb, idx});
          }
          s.cell[p * S + slot] = map[idx];
          s.weight[p * S + slot] = phi[0][jx] * phi[1][jy] * phi[2][jz];
        }
    s.split[p] = split;
    s.owner[p] = split ? -1 : first;
    s.units += split ? S : 1;
  }
  // Leave the maps clean for the next build.
  for (const auto& c : s.cells) cellMap_[c.localBlock][c.index] = -1;
  return s;
}

}  // namespace velarium::ibm
