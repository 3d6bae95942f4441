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

const Support& SupportBuilder::build(const std::vector<std::array<double, 3>>& points,
                              const std::vector<const std::uint8_t*>& types, bool strict) {
  const int P = kernel_.points();
  const double hw = kernel_.halfWidth();
  const int S = P * P * P;
  const int me = domain_.rank();
  const int n = domain_.spec().blockSize;
  const lbm::BlockShape shape(n);
  const auto N = domain_.cells();
  const auto& periodic = domain_.spec().periodic;

  Support& s = support_;
  s.slots = S;
  s.units = 0;
  s.cells.clear();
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
    // Per axis: wrapped cell -> block coordinate and local coordinate (-1
    // outside a non-periodic face), so the slots below only combine them.
    std::array<std::array<int, 4>, 3> bc, lc;
    for (int a = 0; a < 3; ++a)
      for (int j = 0; j < P; ++j) {
        long c = i0[a] + j;
        if (periodic[a]) c = ((c % N[a]) + N[a]) % N[a];
        if (c < 0 || c >= N[a]) {
          bc[a][j] = -1;
          continue;
        }
        bc[a][j] = int(c / n);
        lc[a][j] = int(c - long(bc[a][j]) * n) + 1;
      }
    int first = -1;
    bool split = false;
    int slot = 0;
    std::array<int, 3> lastBlock{-1, -1, -1};
    int gid = -1;
    for (int jz = 0; jz < P; ++jz)
      for (int jy = 0; jy < P; ++jy)
        for (int jx = 0; jx < P; ++jx, ++slot) {
          if (bc[0][jx] < 0 || bc[1][jy] < 0 || bc[2][jz] < 0) continue;
          const std::array<int, 3> b{bc[0][jx], bc[1][jy], bc[2][jz]};
          if (b != lastBlock) {  // consecutive slots mostly share a block
            const auto id = domain_.neighbor(b, {0, 0, 0});
            gid = id ? *id : -1;
            lastBlock = b;
          }
          if (gid < 0) continue;
          const int rank = domain_.block(gid).rank;
          if (first < 0) first = rank;
          else if (rank != first) split = true;
          if (rank != me) continue;
          const int lb = localOf_[gid];
          const auto idx = shape.index(lc[0][jx], lc[1][jy], lc[2][jz]);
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
