#include "ibm/stencils.hpp"

#include "lbm/cell_type.hpp"

#include <mpi.h>
#include <omp.h>

#include <algorithm>
#include <cmath>
#include <cstring>
#include <stdexcept>
#include <string>

namespace velarium::ibm {

Stencils::Stencils(const lbm::Domain& domain, Kernel kernel)
    : domain_(domain), kernel_(kernel), points_(kernel.points()), shape_(domain.spec().blockSize), rank_(domain.rank()) {
  localOf_.assign(domain.allBlocks().size(), -1);
  const auto& local = domain.localBlocks();
  for (std::size_t i = 0; i < local.size(); ++i) localOf_[local[i]] = int(i);
  mark_.resize(local.size());
  rowBase_.resize(local.size());
  rowSpan_.resize(local.size());
  kernelCell_.resize(local.size());
  // A periodic axis shorter than the support would fold one support onto
  // itself and count a cell twice.
  const auto n = domain.cells();
  for (int a = 0; a < 3; ++a)
    if (domain.spec().periodic[a] && n[a] < 4)
      throw std::invalid_argument("immersed boundary: periodic axis of " + std::to_string(n[a]) +
                                  " cells is narrower than the 4-cell stencil");
}

void Stencils::boxOf(const std::array<long, 3>& i0, Box& box) const {
  const int n = shape_.n;
  const auto N = domain_.cells();
  const auto& periodic = domain_.spec().periodic;
  // Per axis and lane: block coordinate and local coordinate of the cell
  // (block -1 outside a non-periodic face). Lanes step from the first valid
  // one, divisions only there and at a block face or wrap (per-lane
  // divisions were most of the build's marker loop).
  for (int a = 0; a < 3; ++a) {
    long c = i0[a];
    if (periodic[a]) {
      if (c < 0 && c >= -N[a]) c += N[a];
      else if (c >= N[a] && c < 2 * N[a]) c -= N[a];
      else if (c < 0 || c >= N[a]) c = ((c % N[a]) + N[a]) % N[a];
    }
    int b = -1, l = 0;
    for (int j = 0; j < 4; ++j, ++c) {
      if (periodic[a] && c == N[a]) c = 0;
      if (c < 0 || c >= N[a]) {
        box.bc[a][j] = -1;
        box.lc[a][j] = 0;
        continue;
      }
      if (b < 0 || c == 0 || l == n) {
        b = int(c / n);
        l = int(c - long(b) * n) + 1;
      } else {
        ++l;
      }
      box.bc[a][j] = b;
      box.lc[a][j] = l;
    }
  }
}

bool Stencils::fastRows(const Box& box, const std::vector<const std::uint8_t*>& types, std::array<int, 16>& rowBlock,
                        std::array<std::ptrdiff_t, 16>& rowCell) const {
  // Fast: every x row of the box (P x P rows, each 4 cells wide, narrow
  // kernels padded in x only) contiguous inside one local block's interior
  // (the rows may lie in different blocks: the compact row offsets do not
  // care), kernel cells fluid.
  const int P = points_;
  const auto& bc = box.bc;
  const auto& lc = box.lc;
  if (bc[0][0] < 0) return false;
  for (int j = 1; j < 4; ++j)
    if (bc[0][j] != bc[0][0] || lc[0][j] != lc[0][0] + j) return false;
  for (int a = 1; a < 3; ++a)
    for (int j = 0; j < P; ++j)
      if (bc[a][j] < 0) return false;
  std::array<int, 3> lastB{-1, -1, -1};
  int lastLb = -1;
  for (int jz = 0; jz < P; ++jz)
    for (int jy = 0; jy < P; ++jy) {
      const std::array<int, 3> b{bc[0][0], bc[1][jy], bc[2][jz]};
      if (b != lastB) {
        const auto id = domain_.neighbor(b, {0, 0, 0});
        lastB = b;
        lastLb = id && domain_.block(*id).rank == rank_ ? localOf_[*id] : -1;
      }
      if (lastLb < 0) return false;
      const std::ptrdiff_t r = shape_.index(lc[0][0], lc[1][jy], lc[2][jz]);
      rowBlock[jy + 4 * jz] = lastLb;
      rowCell[jy + 4 * jz] = r;
      for (int jx = 0; jx < P; ++jx)
        if (lbm::CellType(types[lastLb][r + jx]) != lbm::CellType::Fluid) return false;
    }
  return true;
}

bool Stencils::build(const std::vector<std::array<double, 3>>& points, const std::vector<const std::uint8_t*>& types,
                     const std::function<void()>& beforeNewLayout) {
  int ranks = 1;
  MPI_Comm_size(domain_.comm(), &ranks);
  const int P = kernel_.points();
  const double hw = kernel_.halfWidth();
  const int n = shape_.n;
  const auto N = domain_.cells();
  const auto& periodic = domain_.spec().periodic;
  const std::size_t np = points.size();

  // Fixed markers (the common case for bodies at rest): nothing to do, not
  // even the boxes (the comparison is one memcmp; the boxes cost floor()s).
  int mode = built_ && types == lastTypes_ && points == lastPoints_ ? 0 : -1;
  if (ranks > 1) MPI_Allreduce(MPI_IN_PLACE, &mode, 1, MPI_INT, MPI_MIN, domain_.comm());
  if (mode == 0) return false;
  // First cell of every marker's box (and the domain check).
  i0_.resize(np);
  for (std::size_t p = 0; p < np; ++p)
    for (int a = 0; a < 3; ++a) {
      const double x = points[p][a];
      if (!(std::isfinite(x) && (periodic[a] || (x >= 0 && x <= double(N[a])))))
        throw std::runtime_error("immersed boundary: marker " + std::to_string(p) + " at " + std::to_string(x) +
                                 " on axis " + std::to_string(a) + " left the fluid domain [0, " +
                                 std::to_string(N[a]) + "]");
      // Cell i has its centre at i + 1/2; the first cell with |r| < hw.
      i0_[p][a] = long(std::floor(x - 0.5 - hw)) + 1;
    }
  // 0: nothing moved; 1: markers moved within their boxes (a membrane moves
  // a fraction of a cell per step): new weights, same cells and layout;
  // 2: as 1, and some markers moved into new boxes the layout holds (their
  // rows restencilled); 3: full rebuild, markers crossed beyond the layout;
  // 4: full rebuild for another reason (first build, new cell types or
  // markers, a crossing general or split marker: a margin would not help).
  // The same on every rank (ranks must agree on collectives).
  mode = 0;
  // A rank whose boxes stay has nothing to restencil, even if another
  // rank's mode makes this a restencil step (no entries left from before).
  restencil_.clear();
  generalRestencil_.clear();
  const bool sameMarkers = built_ && types == lastTypes_ && i0_.size() == lastI0_.size();
  if (!sameMarkers) mode = 4;
  else if (i0_ != lastI0_) mode = 2 + canRestencil(types);
  else if (points != lastPoints_) mode = 1;
  if (ranks > 1) MPI_Allreduce(MPI_IN_PLACE, &mode, 1, MPI_INT, MPI_MAX, domain_.comm());
  if (mode == 0) return false;
  auto crossesBlockFace = [&](std::size_t p, int a) {
    const long lo = i0_[p][std::size_t(a)], hi = lo + P - 1, bn = shape_.n;
    auto blockOf = [bn](long c) { return c >= 0 ? c / bn : -((-c + bn - 1) / bn); };
    return blockOf(lo) != blockOf(hi);
  };
  auto weights = [&](std::size_t p) {
    Marker& m = markers_[p];
    m.innerZ = crossesBlockFace(p, 1) && !crossesBlockFace(p, 2);
    for (int a = 0; a < 3; ++a)
      for (int j = 0; j < 4; ++j)
        m.phi[4 * a + j] = j < P ? kernel_(points[p][a] - 0.5 - double(i0_[p][a] + j)) : 0.0;
  };
  if (mode <= 2) {
    // Only a split marker that moved to another box can hold other slots
    // of each rank (the same answer on every rank: the boxes are global).
    bool splitMoved = false;
    if (mode == 2)
      for (int p : split_) splitMoved = splitMoved || i0_[std::size_t(p)] != lastI0_[std::size_t(p)];
    if (mode == 2) {
      for (const auto& r : restencil_) markers_[std::size_t(r.marker)].row = r.row;
      for (const auto& r : generalRestencil_) {
        const std::size_t g = std::size_t(markers_[std::size_t(r.marker)].general) * kSlots;
        for (int k = 0; k < kSlots; ++k) {
          gIndex_[g + k] = r.index[std::size_t(k)];
          gBlock_[g + k] = r.block[std::size_t(k)];
          gCell_[g + k] = r.cell[std::size_t(k)];
          gWeight_[g + k] = 0.0;  // the weights below, for the slots kept
        }
        hasLocal_[std::size_t(r.marker)] = r.hasLocal;
      }
      spreadPlan_.layout = 0;  // its items follow the markers' rows
      lastI0_ = i0_;
    }
    for (std::size_t p = 0; p < np; ++p) {
      weights(p);
      const Marker& m = markers_[p];
      if (m.general < 0) continue;
      const std::size_t g = std::size_t(m.general) * kSlots;
      for (int k = 0; k < kSlots; ++k)
        if (gIndex_[g + k] >= 0) gWeight_[g + k] = m.phi[k & 3] * (m.phi[4 + ((k >> 2) & 3)] * m.phi[8 + (k >> 4)]);
    }
    lastPoints_ = points;
    if (splitMoved) planSplitExchange();
    return true;
  }

  // Markers crossed beyond the layout: the new one keeps room for the next
  // crossings; where one changed kind or owner, it would only cost.
  if (sameMarkers && i0_ != lastI0_) margin_ = mode == 3;
  if (beforeNewLayout) beforeNewLayout();
  markers_.assign(np, Marker{});
  hasLocal_.assign(np, 0);
  gWeight_.clear();
  gIndex_.clear();
  gBlock_.clear();
  split_.clear();
  fastBlock_.clear();
  fastBase_.clear();
  fastRows_ = 0;

  // Pass 1: kernel weights, kind of stencil, and marks on the touched cells
  // (1: a kernel cell, 2: x padding of a narrow kernel's fast rows).
  std::vector<std::uint8_t>& touched = touchedBlocks_;
  touched.assign(mark_.size(), 0);
  auto marks = [&](int lb) {
    auto& mk = mark_[lb];
    if (mk.empty()) mk.assign(shape_.cells, 0);
    touched[lb] = 1;
    return mk.data();
  };

  for (std::size_t p = 0; p < np; ++p) {
    Marker& m = markers_[p];
    const std::array<long, 3>& i0 = i0_[p];
    weights(p);
    Box box;
    boxOf(i0, box);
    std::array<int, 16> rowBlock;
    std::array<std::ptrdiff_t, 16> rowCell;
    const bool fast = fastRows(box, types, rowBlock, rowCell);
    if (fast) {
      fastBlock_.resize(std::size_t(fastRows_) + 16);
      fastBase_.resize(std::size_t(fastRows_) + 16);
      m.row[0] = fastRows_;  // build-time: first of its 16 rows in fastBlock_/fastBase_
      m.owner = rank_;
      hasLocal_[p] = 1;
      for (int jz = 0; jz < 4; ++jz)
        for (int jy = 0; jy < 4; ++jy) {
          const int k = jy + 4 * jz;
          fastBlock_[fastRows_ + k] = -1;  // no row (narrow kernel)
          if (jy >= P || jz >= P) continue;
          fastBlock_[fastRows_ + k] = rowBlock[k];
          fastBase_[fastRows_ + k] = rowCell[k];
          std::uint8_t* r = marks(rowBlock[k]) + rowCell[k];
          for (int jx = 0; jx < 4; ++jx)
            if (jx < P) r[jx] = 1;
            else if (!r[jx]) r[jx] = 2;
        }
      fastRows_ += 16;
      if (margin_) markMargin(i0, p > 0 ? &i0_[p - 1] : nullptr, types);
      continue;
    }
    // General: slot by slot.
    m.general = int(gIndex_.size() / kSlots);
    const std::size_t g = std::size_t(m.general) * kSlots;
    gWeight_.resize(g + kSlots, 0.0);
    gIndex_.resize(g + kSlots, -1);
    gBlock_.resize(g + kSlots, -1);
    gCell_.resize(g + kSlots, 0);
    int first = -1;
    bool split = false;
    forSlots(box, [&](int k, int rank, int lb, std::ptrdiff_t idx) {
      if (first < 0) first = rank;
      else if (rank != first) split = true;
      if (lb < 0 || lbm::CellType(types[lb][idx]) != lbm::CellType::Fluid) return;
      gBlock_[g + k] = lb;
      gCell_[g + k] = idx;
      gWeight_[g + k] = m.phi[k & 3] * (m.phi[4 + ((k >> 2) & 3)] * m.phi[8 + (k >> 4)]);
      hasLocal_[p] = 1;
      marks(lb)[idx] = 1;
    });
    m.owner = first;
    if (split) {
      m.split = int(split_.size());
      split_.push_back(int(p));
    }
    if (margin_) markMargin(i0, p > 0 ? &i0_[p - 1] : nullptr, types);
  }
  // A split marker's owner is the lowest rank with fluid in its box (the
  // first rank met in slot order may hold only walls there).
  if (ranks > 1 && !split_.empty()) {
    std::vector<int> lowest(split_.size());
    for (std::size_t i = 0; i < split_.size(); ++i) lowest[i] = hasLocal_[split_[i]] ? rank_ : ranks;
    MPI_Allreduce(MPI_IN_PLACE, lowest.data(), int(lowest.size()), MPI_INT, MPI_MIN, domain_.comm());
    for (std::size_t i = 0; i < split_.size(); ++i) markers_[split_[i]].owner = lowest[i] < ranks ? lowest[i] : -1;
  }

  // Pass 2: compact layout. Each marked x row of a block gets a contiguous
  // span from its first to its last mark; rowBase + cell index = compact
  // index. Kernel cells (mark 1) are listed for the moments and write-back,
  // block by block in index order; marks are cleared for the next build.
  cells_.clear();
  rows_.clear();
  ++layout_;
  planeFirst_.resize(touched.size());
  int next = 0;
  const int rows = (n + 2) * (n + 2);
  for (std::size_t b = 0; b < touched.size(); ++b) {
    planeFirst_[b].clear();
    rowSpan_[b].clear();
    kernelCell_[b].clear();
    if (!touched[b]) continue;
    auto& base = rowBase_[b];
    base.assign(rows, 0);
    rowSpan_[b].assign(rows, {-1, -1});
    kernelCell_[b].assign(shape_.cells, 0);
    std::uint8_t* mk = mark_[b].data();
    auto& planeFirst = planeFirst_[b];
    planeFirst.assign(n + 2, 0);
    for (int z = 1; z <= n; ++z) {
      planeFirst[z] = int(rows_.size());
      for (int y = 1; y <= n; ++y) {
        const std::ptrdiff_t r0 = shape_.index(0, y, z);
        // Most rows of a touched block hold no mark: test them 8 bytes at a
        // time (r0 + 1 is 8-aligned; marks sit on interior cells only, so
        // the bytes past x = n read are zero).
        bool any = false;
        for (int x = 1; x <= n && !any; x += 8) {
          std::uint64_t w;
          std::memcpy(&w, mk + r0 + x, 8);
          any = w != 0;
        }
        if (!any) continue;
        int lo = -1, hi = -1;
        for (int x = 1; x <= n; ++x)
          if (mk[r0 + x]) {
            if (lo < 0) lo = x;
            hi = x;
          }
        if (lo < 0) continue;
        base[z * (n + 2) + y] = next - int(r0 + lo);
        rowSpan_[b][std::size_t(z * (n + 2) + y)] = {lo, hi};
        const int first = int(cells_.size());
        for (int x = lo; x <= hi; ++x) {
          if (mk[r0 + x] == 1) {
            cells_.push_back({int(b), r0 + x, next + (x - lo)});
            kernelCell_[b][std::size_t(r0 + x)] = 1;
          }
          mk[r0 + x] = 0;
        }
        // Interior row: cells lo..hi and their neighbours (x lo-1..hi+1 of
        // the 3 x 3 rows around it, ghost layer included) all fluid.
        bool interior = true;
        for (int dz = -1; dz <= 1 && interior; ++dz)
          for (int dy = -1; dy <= 1 && interior; ++dy) {
            const std::uint8_t* t = types[b] + shape_.index(0, y + dy, z + dz);
            for (int x = lo - 1; x <= hi + 1; ++x)
              if (lbm::CellType(t[x]) != lbm::CellType::Fluid) {
                interior = false;
                break;
              }
          }
        const bool away = interior && y >= 2 && y <= n - 1 && z >= 2 && z <= n - 1 && lo >= 2 && hi <= n - 1;
        rows_.push_back({int(b), r0 + lo, next, hi - lo + 1, first, int(cells_.size()), interior, away});
        next += hi - lo + 1;
      }
    }
    planeFirst[n + 1] = int(rows_.size());
  }
  // Row z (n + 2) + y of a cell index, (idx - kLead) / rowStride, by a
  // multiplication: the quotient's fraction is a multiple of 1 / rowStride
  // and the product errs by far less than half of that (idx < 2^31), so
  // adding half of it and truncating is exact. (The integer division was a
  // tenth of a rebuild.)
  const double inv = 1.0 / shape_.rowStride, half = 0.5 * inv;
  auto compact = [&](int lb, std::ptrdiff_t idx) {
    const std::ptrdiff_t r = std::ptrdiff_t(double(idx - lbm::BlockShape::kLead) * inv + half);
    return rowBase_[lb][r] + int(idx);
  };
  for (std::size_t p = 0; p < np; ++p) {
    Marker& m = markers_[p];
    if (m.general < 0 && m.owner == rank_) {
      const int first = m.row[0];
      for (int k = 0; k < 16; ++k)
        m.row[k] = fastBlock_[first + k] < 0 ? 0 : compact(fastBlock_[first + k], fastBase_[first + k]);
    } else if (m.general >= 0) {
      const std::size_t g = std::size_t(m.general) * kSlots;
      for (int k = 0; k < kSlots; ++k)
        if (gBlock_[g + k] >= 0) gIndex_[g + k] = compact(gBlock_[g + k], gCell_[g + k]);
    }
  }
  // Room for a 4-wide load past the last span. Entries that are no kernel
  // cell (padding, gaps, the room past the end) only ever meet zero weights,
  // so they need only be finite: the fields keep whatever finite values the
  // last layout left (no sweep over all of them).
  stride_ = (std::size_t(next) + 4 + 7) / 8 * 8;
  fields_.resize(std::size_t(kFields) * stride_, 0.0);

  lastPoints_ = points;
  lastTypes_ = types;
  lastI0_ = i0_;
  built_ = true;
  planSplitExchange();
  return true;
}

void Stencils::markMargin(const std::array<long, 3>& i0, const std::array<long, 3>* prev,
                          const std::vector<const std::uint8_t*>& types) {
  // Per axis, the six cells' block and local coordinate (block -1: beyond a
  // wall); then row by row, one block lookup per run of x cells in a block
  // (the cell by cell loop cost a margin rebuild 2.6x a tight one). Cells
  // in the grown box of the marker before (prev) are marked already: on a
  // sheet the next marker's box is one cell over, so only a slice is new.
  const int n = shape_.n;
  const auto N = domain_.cells();
  const auto& periodic = domain_.spec().periodic;
  // Lanes step from the first one: a division only there and where a lane
  // wraps or crosses a wall (two 64-bit divisions per lane were most of it).
  std::array<std::array<int, 6>, 3> mb, ml;
  for (int a = 0; a < 3; ++a) {
    long c = i0[a] - 1;
    if (periodic[a]) c = ((c % N[a]) + N[a]) % N[a];
    int b = -1, l = 0;
    for (int j = 0; j < 6; ++j, ++c) {
      if (periodic[a] && c == N[a]) {
        c = 0;
        b = -1;
      }
      if (c < 0 || c >= N[a]) {
        mb[a][j] = -1;
        b = -1;
        continue;
      }
      if (b < 0 || l == n) {
        b = int(c / n);
        l = int(c - long(b) * n) + 1;
      } else {
        ++l;
      }
      mb[a][j] = b;
      ml[a][j] = l;
    }
  }
  // Per axis and lane: inside the previous grown box.
  std::array<std::array<bool, 6>, 3> seen{};
  for (int a = 0; a < 3; ++a)
    for (int j = 0; j < 6; ++j) seen[a][j] = prev && i0[a] + j >= (*prev)[a] && i0[a] + j <= (*prev)[a] + 5;
  std::array<int, 3> lastB{-1, -1, -1};
  int lastLb = -1;
  for (int jz = 0; jz < 6; ++jz) {
    if (mb[2][jz] < 0) continue;
    for (int jy = 0; jy < 6; ++jy) {
      if (mb[1][jy] < 0) continue;
      const bool rowSeen = seen[1][jy] && seen[2][jz];
      for (int jx = 0; jx < 6;) {
        if (mb[0][jx] < 0 || (rowSeen && seen[0][jx])) {
          ++jx;
          continue;
        }
        int end = jx + 1;  // a run of cells in one block, consecutive in x
        while (end < 6 && mb[0][end] == mb[0][jx] && ml[0][end] == ml[0][end - 1] + 1 && !(rowSeen && seen[0][end]))
          ++end;
        const std::array<int, 3> b{mb[0][jx], mb[1][jy], mb[2][jz]};
        if (b != lastB) {
          const auto id = domain_.neighbor(b, {0, 0, 0});
          lastB = b;
          lastLb = id && domain_.block(*id).rank == rank_ ? localOf_[*id] : -1;
        }
        if (lastLb >= 0) {
          const int lb = lastLb;
          auto& mk = mark_[std::size_t(lb)];
          const std::uint8_t* type = types[std::size_t(lb)];
          const auto first = shape_.index(ml[0][jx], ml[1][jy], ml[2][jz]);
          for (auto idx = first; idx < first + (end - jx); ++idx) {
            if (lbm::CellType(type[idx]) != lbm::CellType::Fluid) continue;
            if (mk.empty()) mk.assign(shape_.cells, 0);
            touchedBlocks_[std::size_t(lb)] = 1;
            mk[std::size_t(idx)] = 1;
          }
        }
        jx = end;
      }
    }
  }
}

void Stencils::planSplitExchange() {
  splitPeers_.clear();
  splitTree_.assign(split_.size(), SplitTree{});
  int ranks = 1;
  MPI_Comm_size(domain_.comm(), &ranks);
  if (ranks == 1 || split_.empty()) return;
  // Per split marker, the rank of each slot's block (-1: beyond a wall);
  // the same on every rank (geometry only), so each pair of ranks lists
  // the same positions in the same order. A node of the canonical tree
  // (an x lane, a column (jx, jz)) whose slots lie on one rank travels as
  // its sum, from that rank; in a shared column each slot travels.
  const auto count = static_cast<std::size_t>(ranks);
  std::vector<std::vector<int>> send(count), recv(count);
  std::array<int, kSlots> slotRank;
  std::vector<int> boxRanks;
  constexpr int kMixed = -2;
  auto holder = [&](int k0, int step, int n) {  // one rank, -1 (no slot), or kMixed
    int h = -1;
    for (int j = 0; j < n; ++j) {
      const int r = slotRank[std::size_t(k0 + j * step)];
      if (r < 0) continue;
      if (h >= 0 && r != h) return kMixed;
      h = r;
    }
    return h;
  };
  for (std::size_t i = 0; i < split_.size(); ++i) {
    Box box;
    boxOf(i0_[std::size_t(split_[i])], box);
    slotRank.fill(-1);
    boxRanks.clear();
    forSlots(box, [&](int k, int rank, int, std::ptrdiff_t) {
      slotRank[std::size_t(k)] = rank;
      if (std::find(boxRanks.begin(), boxRanks.end(), rank) == boxRanks.end()) boxRanks.push_back(rank);
    });
    SplitTree& t = splitTree_[i];
    // (position, rank holding it) of this marker's travelling values.
    std::vector<std::pair<int, int>> positions;
    const bool innerZ = markers_[std::size_t(split_[i])].innerZ;
    const int leafStep = innerZ ? 16 : 4, columnStep = innerZ ? 4 : 16;
    for (int jx = 0; jx < 4; ++jx) {
      int lane = -1;  // the lane's holder over its columns
      std::array<int, 4> column;
      for (int jz = 0; jz < 4; ++jz) {  // (jz: the column, as in treeSum)
        column[std::size_t(jz)] = holder(jx + columnStep * jz, leafStep, 4);
        const int c = column[std::size_t(jz)];
        if (c == kMixed || (c >= 0 && lane >= 0 && c != lane)) lane = kMixed;
        else if (c >= 0 && lane != kMixed) lane = c;
      }
      if (lane >= 0) {
        if (lane == rank_) t.mine |= 1u << jx;
        positions.push_back({jx, lane});
        continue;
      }
      if (lane == -1) {
        t.empty |= 1u << jx;
        continue;
      }
      t.mixed |= 1u << jx;
      for (int jz = 0; jz < 4; ++jz) {
        const int c = column[std::size_t(jz)], bit = 4 + jx + 4 * jz, k0 = jx + columnStep * jz;
        if (c == -1) t.empty |= 1u << bit;
        if (c >= 0) {
          if (c == rank_) t.mine |= 1u << bit;
          positions.push_back({k0, c});
        } else if (c == kMixed) {
          t.mixed |= 1u << bit;
          for (int jy = 0; jy < 4; ++jy)
            if (const int r = slotRank[std::size_t(k0 + leafStep * jy)]; r >= 0)
              positions.push_back({k0 + leafStep * jy, r});
        }
      }
    }
    // Nothing of it on this rank: it neither sends nor needs its values.
    t.inBox = std::find(boxRanks.begin(), boxRanks.end(), rank_) != boxRanks.end();
    if (!t.inBox) continue;
    std::sort(positions.begin(), positions.end());  // slot order on both sides
    for (const auto& [k, r] : positions) {
      const int flat = int(i) * kSlots + k;
      if (r != rank_) recv[std::size_t(r)].push_back(flat);
      else
        for (int q : boxRanks)  // to every other rank in the box
          if (q != rank_) send[std::size_t(q)].push_back(flat);
    }
  }
  for (int q = 0; q < ranks; ++q)
    if (!send[std::size_t(q)].empty() || !recv[std::size_t(q)].empty())
      splitPeers_.push_back({q, std::move(send[std::size_t(q)]), std::move(recv[std::size_t(q)])});
}

void Stencils::exchangeSplitSlots(std::vector<double>& buf, int width) const {
  if (splitPeers_.empty()) return;
  const std::size_t w = std::size_t(width);
  exchangeSend_.resize(splitPeers_.size());
  exchangeRecv_.resize(splitPeers_.size());
  std::vector<MPI_Request> requests;
  requests.reserve(2 * splitPeers_.size());
  for (std::size_t j = 0; j < splitPeers_.size(); ++j) {
    const SplitPeer& peer = splitPeers_[j];
    auto& in = exchangeRecv_[j];
    in.resize(peer.recv.size() * w);
    requests.emplace_back();
    MPI_Irecv(in.data(), int(in.size()), MPI_DOUBLE, peer.rank, kSplitTag, domain_.comm(), &requests.back());
  }
  for (std::size_t j = 0; j < splitPeers_.size(); ++j) {
    const SplitPeer& peer = splitPeers_[j];
    auto& out = exchangeSend_[j];
    out.resize(peer.send.size() * w);
    for (std::size_t s = 0; s < peer.send.size(); ++s)
      std::copy_n(&buf[std::size_t(peer.send[s]) * w], w, &out[s * w]);
    requests.emplace_back();
    MPI_Isend(out.data(), int(out.size()), MPI_DOUBLE, peer.rank, kSplitTag, domain_.comm(), &requests.back());
  }
  MPI_Waitall(int(requests.size()), requests.data(), MPI_STATUSES_IGNORE);
  for (std::size_t j = 0; j < splitPeers_.size(); ++j) {
    const SplitPeer& peer = splitPeers_[j];
    const auto& in = exchangeRecv_[j];
    for (std::size_t s = 0; s < peer.recv.size(); ++s) std::copy_n(&in[s * w], w, &buf[std::size_t(peer.recv[s]) * w]);
  }
}

int Stencils::canRestencil(const std::vector<const std::uint8_t*>& types) {
  restencil_.clear();
  generalRestencil_.clear();
  const int P = points_;
  const int n = shape_.n;
  const double inv = 1.0 / shape_.rowStride, half = 0.5 * inv;
  for (std::size_t p = 0; p < markers_.size(); ++p) {
    if (i0_[p] == lastI0_[p]) continue;
    const Marker& m = markers_[p];
    Box box;
    boxOf(i0_[p], box);
    if (m.general >= 0) {
      // New slots, as a fresh build would make them; the marker must stay
      // what it was (general, split or not, the same owner), its local
      // fluid slots kernel cells of the layout. (A general marker whose new
      // box could be fast stays general: the two agree bitwise.)
      GeneralRestencil r{int(p), {}, {}, {}, false};
      r.index.fill(-1);
      r.block.fill(-1);
      r.cell.fill(0);
      int first = -1;
      bool split = false, outside = false;
      forSlots(box, [&](int k, int rank, int lb, std::ptrdiff_t idx) {
        if (first < 0) first = rank;
        else if (rank != first) split = true;
        if (lb < 0 || lbm::CellType(types[lb][idx]) != lbm::CellType::Fluid) return;
        if (kernelCell_[lb].empty() || !kernelCell_[lb][std::size_t(idx)]) {
          outside = true;
          return;
        }
        const std::ptrdiff_t row = std::ptrdiff_t(double(idx - lbm::BlockShape::kLead) * inv + half);
        r.index[std::size_t(k)] = rowBase_[lb][row] + int(idx);
        r.block[std::size_t(k)] = lb;
        r.cell[std::size_t(k)] = idx;
        r.hasLocal = true;
      });
      if (outside) return 1;
      if (split != (m.split >= 0)) return 2;
      // A split marker's owner is the lowest rank with fluid in its box: it
      // stays if it keeps fluid there and no lower rank gains some (each
      // rank checks its part; the mode is the maximum over ranks).
      if (!split && first != m.owner) return 2;
      if (split && (m.owner < 0 || (r.hasLocal && rank_ < m.owner) || (!r.hasLocal && rank_ == m.owner))) return 2;
      if (r.hasLocal || hasLocal_[p]) generalRestencil_.push_back(r);
      continue;
    }
    std::array<int, 16> rowBlock;
    std::array<std::ptrdiff_t, 16> rowCell;
    if (m.owner != rank_ || !fastRows(box, types, rowBlock, rowCell)) return 2;
    Restencil r{int(p), {}};
    for (int jz = 0; jz < P; ++jz)
      for (int jy = 0; jy < P; ++jy) {
        const int k = jy + 4 * jz;
        const int lb = rowBlock[k];
        if (rowSpan_[lb].empty()) return 1;
        const int x = box.lc[0][0];
        const auto span = rowSpan_[lb][std::size_t(box.lc[2][jz] * (n + 2) + box.lc[1][jy])];
        if (span[0] < 0 || x < span[0] || x + 3 > span[1]) return 1;
        for (int jx = 0; jx < P; ++jx)
          if (!kernelCell_[lb][std::size_t(rowCell[k] + jx)]) return 1;
        const std::ptrdiff_t row = std::ptrdiff_t(double(rowCell[k] - lbm::BlockShape::kLead) * inv + half);
        r.row[k] = rowBase_[lb][row] + int(rowCell[k]);
      }
    restencil_.push_back(r);
  }
  return 0;
}

void Stencils::planSpread(int threads) {
  SpreadPlan& plan = spreadPlan_;
  plan.layout = layout_;
  plan.items.assign(std::size_t(threads), {});
  plan.bounds.assign(std::size_t(threads) + 1, 0);
  const int np = points();
  const int cellsEnd = int(stride_);
  // Row of each compact index (gaps and the room past the end: -1), each
  // row's terms (strips and general slots), and the places a thread's range
  // must not end at: inside a strip (a narrow kernel's padding reaches past
  // its row).
  std::vector<int> rowOf(stride_, -1);
  for (std::size_t q = 0; q < rows_.size(); ++q)
    for (int x = 0; x < rows_[q].length; ++x) rowOf[std::size_t(rows_[q].compact + x)] = int(q);
  std::vector<long> work(rows_.size(), 0);
  std::vector<std::uint8_t> inside(stride_ + 1, 0);
  for (int p = 0; p < np; ++p) {
    if (!computes(p)) continue;
    const Marker& m = markers_[p];
    if (m.general < 0) {
      forRows([&](int jy, int jz) {
        const int i = m.row[jy + 4 * jz];
        if (rowOf[i] >= 0) ++work[rowOf[i]];
        for (int c = i + 1; c < i + 4; ++c) inside[c] = 1;
      });
    } else {
      const std::size_t g = std::size_t(m.general) * kSlots;
      for (int k = 0; k < kSlots; ++k)
        if (const int i = gIndex_[g + k]; i >= 0 && rowOf[i] >= 0) ++work[rowOf[i]];
    }
  }
  long total = 0;
  for (long w : work) total += w;
  // Ends at row starts, each about where its share of the terms is reached.
  long sum = 0;
  int t = 1;
  for (std::size_t q = 0; q < rows_.size() && t < threads; ++q) {
    const int start = rows_[q].compact;
    while (t < threads && sum >= total * t / threads && !inside[start]) plan.bounds[std::size_t(t++)] = start;
    sum += work[q];
  }
  for (; t <= threads; ++t) plan.bounds[std::size_t(t)] = cellsEnd;
  auto threadOf = [&](int i) {
    return int(std::upper_bound(plan.bounds.begin() + 1, plan.bounds.end() - 1, i) - (plan.bounds.begin() + 1));
  };
  std::vector<std::uint32_t> masks(std::size_t(threads), 0u);
  for (int p = 0; p < np; ++p) {
    if (!computes(p)) continue;
    const Marker& m = markers_[p];
    std::fill(masks.begin(), masks.end(), 0u);
    if (m.general < 0) {
      forRows([&](int jy, int jz) { masks[std::size_t(threadOf(m.row[jy + 4 * jz]))] |= 1u << (jy + 4 * jz); });
    } else {
      const std::size_t g = std::size_t(m.general) * kSlots;
      for (int k = 0; k < kSlots; ++k)
        if (const int i = gIndex_[g + k]; i >= 0) masks[std::size_t(threadOf(i))] = 1;
    }
    for (int u = 0; u < threads; ++u)
      if (masks[std::size_t(u)]) plan.items[std::size_t(u)].push_back({p, masks[std::size_t(u)]});
  }
}

void Stencils::spreadAll(const std::vector<std::array<double, 3>>& dF, const std::vector<double>& scale) {
  const int threads = omp_get_max_threads();
  if (threads == 1) {  // the marker loop itself: no plan to build
    for (int p = 0; p < points(); ++p)
      if (computes(p)) spread(p, dF[std::size_t(p)], scale[std::size_t(p)]);
    return;
  }
  if (spreadPlan_.layout != layout_ || int(spreadPlan_.items.size()) != threads) planSpread(threads);
  std::uint32_t allRows = 0;
  forRows([&](int jy, int jz) { allRows |= 1u << (jy + 4 * jz); });
#pragma omp parallel for schedule(static, 1)
  for (int t = 0; t < threads; ++t) {
    const int lo = spreadPlan_.bounds[std::size_t(t)], hi = spreadPlan_.bounds[std::size_t(t) + 1];
    for (const auto& item : spreadPlan_.items[std::size_t(t)]) {
      const Marker& m = markers_[item.marker];
      const auto& d = dF[std::size_t(item.marker)];
      const double s = scale[std::size_t(item.marker)];
      if (m.general >= 0) spreadGeneral(m, d, s, lo, hi);
      else if (item.rows == allRows) spreadFast<true>(m, allRows, d, s);
      else spreadFast<false>(m, item.rows, d, s);
    }
  }
}

}  // namespace velarium::ibm
