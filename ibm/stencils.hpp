#pragma once
// The kernel stencils of the forcing markers on this rank's fluid cells, in
// the form the forcing loops stream through, plus per-block scratch fields
// (u, f, 1/(2 rho), ...) the stencils read and write. Built once per step
// from the positions (linear in the markers, no search) and kept while the
// positions and the cell-type arrays stay the same (fixed bodies; a caller
// that rewrites cell types in place calls invalidate()).
//
// Every stencil is a 4 x 4 x 4 box of cells (narrower kernels get zero
// weights in the padding; a fast one has only its P x P kernel rows, padded
// to 4 cells in x). A slot weight is phi_x * (phi_y * phi_z), and
// every weighted sum over a stencil is one canonical tree of pairs
// (treeSum): over jy within each (jx, jz) column, then over jz, then over
// the x lanes, empty slots +0. Three kinds of marker evaluate that tree, so
// they agree bitwise:
//  - fast: each x row of the box (of the kernel's P x P rows) lies inside one local block's interior
//    (the 16 rows may be in different local blocks: a plate crossing block
//    faces in y or z stays fast) and its kernel cells are all fluid; only
//    the 16 rows' compact offsets and the 12 phi values are kept, and each
//    x row is one contiguous 4-wide SIMD strip;
//  - general: any other marker (walls, block faces, rank faces): 64 weights
//    and cell references, the slots of other ranks' or non-fluid cells
//    empty (adding zero is exact);
//  - split (a general marker whose box touches fluid blocks of more than one
//    rank): each rank sums the tree's nodes whose slots are all its own (an
//    x lane, a column) and sends those sums, and its single slots in
//    shared columns, to the other ranks of the box; each then finishes the
//    same tree, so 1 and N ranks agree bitwise (a tree can be cut along any
//    axis, where one chain per lane could not: a rank face across x, y
//    or z sends 4 or 16 values per sum instead of the slots; only a box
//    at a y-z block edge sends single slots of the columns it cuts).
// A marker is computed by one rank, its owner (the first rank met in slot
// order), except split markers, which every rank holding part computes.
#include "ibm/kernels/kernel.hpp"
#include "lbm/block_shape.hpp"
#include "lbm/domain.hpp"

#include <array>
#include <cstddef>
#include <cstdint>
#include <cstring>
#include <functional>
#include <utility>
#include <vector>

namespace velarium::ibm {

namespace simd {
// Four doubles, one x row of a stencil (GCC/Clang vector extension: lane-wise
// IEEE operations, so a vector lane rounds exactly like the scalar code).
typedef double v4 __attribute__((vector_size(32)));
inline v4 load(const double* p) {
  v4 v;
  std::memcpy(&v, p, sizeof v);
  return v;
}
inline void store(double* p, v4 v) { std::memcpy(p, &v, sizeof v); }
}  // namespace simd

// Scratch fields (compact, see field()): u* and rho of the touched cells,
// the force spread so far, 1/(2 rho). FX, FY, FZ adjacent (cleared in one
// sweep). (The weight sum W takes no field of ones: w * 1 is w, bitwise.)
enum Field : int { UX, UY, UZ, FX, FY, FZ, RINV2, RHO, kFields };

class Stencils {
 public:
  static constexpr int kSlots = 64;

  struct Marker {
    std::array<double, 12> phi{};  // phi[4 a + j], axis a, lane j
    std::array<int, 16> row{};     // fast: compact index of slot (0, jy, jz) at jy + 4 jz (jy, jz < P)
    int general = -1;              // general: slot data at general * 64
    int owner = -1;                // rank that computes it (-1: no fluid anywhere)
    int split = -1;                // split: position among the split markers
    // The tree's columns run along y, their leaves along z (else the other
    // way): the box crosses a block face in y and none in z, so a rank face
    // there cuts no column (geometry only: the same on every rank count).
    bool innerZ = false;
  };
  struct Cell {
    int block;             // local block
    std::ptrdiff_t index;  // cell index in the block
    int compact;           // index into the scratch fields
  };
  // One contiguous x row of touched cells (kernel cells and the padding
  // between them), the unit the moments are read in. `interior`: every cell
  // of the row and all its 26 neighbours are fluid, so its populations can
  // be read row-wise with no boundary rules (vectorized); other rows fall
  // back to cell by cell over their kernel cells cells()[first, last).
  struct Row {
    int block;
    std::ptrdiff_t index;  // first cell
    int compact;           // its scratch index (the row is contiguous there)
    int length;
    int first, last;       // its kernel cells in cells()
    bool interior;
    // Interior and one cell or more from the block's faces (x, y, z in
    // 2..n-1): its moments may be taken while the fluid steps
    // (lbm::Fluid::SweptHook).
    bool awayFromFaces;
  };

  Stencils(const lbm::Domain& domain, Kernel kernel);

  // Rebuilds unless points and types are unchanged since the last build
  // (returns whether anything changed). Markers that stay in their boxes
  // only get new weights; the cells and the layout are kept. A point outside the domain box on a
  // non-periodic axis throws std::runtime_error. beforeNewLayout, if given, runs just before the
  // cells and layout are replaced (while cells() and rows() still are the old ones).
  bool build(const std::vector<std::array<double, 3>>& points, const std::vector<const std::uint8_t*>& types,
             const std::function<void()>& beforeNewLayout = {});

  // Cell types changed in place (same arrays): rebuild at the next build().
  void invalidate() { built_ = false; }

  int points() const { return int(markers_.size()); }
  const Marker& marker(int p) const { return markers_[p]; }
  // This rank computes marker p (owns it, or holds part of a split one).
  bool computes(int p) const {
    const auto& m = markers_[p];
    return m.owner == rank_ || (m.split >= 0 && hasLocal_[p]);
  }
  const std::vector<int>& splitMarkers() const { return split_; }
  // Whether split marker splitMarkers()[i]'s box has a slot on this rank:
  // only then does the rank take part in its exchange (every rank lists
  // every split marker; on a cluster most lie far from a given rank).
  bool splitInBox(std::size_t i) const { return splitTree_[i].inBox; }
  // Completes a buffer of split markers' parts (splitMarkers().size() x
  // kSlots x width, slot-major, as splitParts leaves them) with the values
  // the other ranks of each box hold, sent point to point (each value has
  // one holder: the buffer is what a sum over ranks would give, with no
  // global reduction over all split markers). Collective over the ranks
  // that share split markers.
  void exchangeSplitSlots(std::vector<double>& buf, int width) const;
  // Distinct local fluid cells touched by any stencil, block by block.
  const std::vector<Cell>& cells() const { return cells_; }
  const std::vector<Row>& rows() const { return rows_; }
  // Rows of local block lb's plane z: rows()[planeRows(lb, z).first, .second).
  std::pair<int, int> planeRows(int lb, int z) const {
    if (planeFirst_.empty() || planeFirst_[lb].empty()) return {0, 0};
    return {planeFirst_[lb][z], planeFirst_[lb][z + 1]};
  }
  // Changes with every new layout (cells(), rows(), the scratch fields'
  // places): what was computed for one layout holds while this stays.
  std::uint64_t layout() const { return layout_; }
  bool built() const { return built_; }

  // Scratch fields, compact: the touched cells of one x row of a block are
  // contiguous, so a stencil's x rows stay SIMD strips, and the whole
  // working set is a few values per touched cell (it stays in cache).
  double* field(Field f) { return fields_.data() + std::size_t(f) * stride_; }
  const double* field(Field f) const { return fieldPtr(f); }
  std::size_t stride() const { return stride_; }  // values per field

  // Canonical weighted sums of C fields over marker p's local slots (the
  // tree of treeSum: fast markers' rows and general markers' slots agree
  // bitwise); Weight: the sum of the weights first (out[0], then the C
  // fields' sums in out[1..C]), as the weighted sum of a field of ones would be.
  template <int C, bool Weight = false>
  void sum(int p, const std::array<Field, C>& fields, double* out) const;
  // The velocity change by the force spread so far: weighted sums of
  // F / (2 rho) per slot (F{X,Y,Z} the force; u* itself is the first pass's
  // sum of U{X,Y,Z}).
  void velocity(int p, double* out) const;
  // A split marker's part of those sums on this rank (64 x (Weight + C),
  // slot-major; the positions splitSum reads that no rank sends are set to
  // 0, the rest of the buffer is left as it is): the tree's nodes whose slots are
  // all on this rank, summed here (an x lane's Z at slot jx, a column's Y
  // at its jy = 0 slot), and its own slots in columns it shares.
  // exchangeSplitSlots completes the buffer with the other ranks' parts,
  // splitSum adds them up: the same tree, the same bits as on one rank,
  // and only a few values travel when a rank face cuts the box in x, y or
  // z alone (the tree's columns run along y unless innerZ).
  template <int C, bool Weight = false>
  void splitParts(int p, const std::array<Field, C>& fields, double* out) const;
  void velocityParts(int p, double* out) const;
  template <int N>
  void splitSum(int split, const double* parts, double* out) const;
  bool fast(int p) const { return markers_[p].general < 0; }
  // Adds (dF * scale) * w to F{X,Y,Z} in marker p's local slots (the
  // scaled force once per marker, not once per row).
  void spread(int p, const std::array<double, 3>& dF, double scale);
  // spread(p, dF[p], scale[p]) for every marker this rank computes, bitwise
  // as one after the other in marker order, on all threads: each thread
  // owns a range of the compact cells and adds only there, still in marker
  // order (SpreadPlan), so every cell gets its terms in the same order
  // whatever the thread count. (In one thread it was a third of the forcing.)
  void spreadAll(const std::vector<std::array<double, 3>>& dF, const std::vector<double>& scale);

 private:
  const double* fieldPtr(Field f) const { return fields_.data() + std::size_t(f) * stride_; }
  // body(jy, jz) over a fast marker's rows, in the canonical (z, y) order;
  // skipping the zero-weight padding rows of a narrow kernel changes no sum
  // (a lane sum starts at +0, so adding +-0 leaves it as it is).
  template <class Body>
  void forRows(Body&& body) const {
    switch (points_) {
      case 2: rowsOf<2>(body); break;
      case 3: rowsOf<3>(body); break;
      default: rowsOf<4>(body);
    }
  }
  template <int P, class Body>
  static void rowsOf(Body& body) {
    for (int jz = 0; jz < P; ++jz)
      for (int jy = 0; jy < P; ++jy) body(jy, jz);
  }

  // Per thread: its compact range [lo, hi) and the markers with a slot
  // there, in marker order, with the fast rows (bit jy + 4 jz) inside it.
  // Range ends sit at row starts that no padded strip crosses.
  struct SpreadPlan {
    struct Item {
      int marker;
      std::uint32_t rows;  // fast markers; general ones test each slot
    };
    std::uint64_t layout = 0;
    std::vector<int> bounds;  // threads + 1 compact indices
    std::vector<std::vector<Item>> items;
  };
  void planSpread(int threads);

  // Block and local coordinates of a box's 4 lanes per axis (block -1
  // outside a non-periodic face).
  struct Box {
    std::array<std::array<int, 4>, 3> bc, lc;
  };
  void boxOf(const std::array<long, 3>& i0, Box& box) const;
  // visit(k, rank, lb, idx) for each slot k = jx + 4 (jy + 4 jz) of the
  // box's P^3 kernel cells inside the domain, in slot order: the rank of its
  // block and, on this rank, the local block and cell (else lb = -1).
  template <class Visit>
  void forSlots(const Box& box, Visit&& visit) const {
    const int P = points_;
    std::array<int, 3> lastBlock{-1, -1, -1};
    int gid = -1, rank = -1, lb = -1;
    for (int jz = 0; jz < P; ++jz)
      for (int jy = 0; jy < P; ++jy)
        for (int jx = 0; jx < P; ++jx) {
          if (box.bc[0][jx] < 0 || box.bc[1][jy] < 0 || box.bc[2][jz] < 0) continue;
          const std::array<int, 3> b{box.bc[0][jx], box.bc[1][jy], box.bc[2][jz]};
          if (b != lastBlock) {  // consecutive slots mostly share a block
            const auto id = domain_.neighbor(b, {0, 0, 0});
            gid = id ? *id : -1;
            lastBlock = b;
            rank = gid >= 0 ? domain_.block(gid).rank : -1;
            lb = rank == rank_ ? localOf_[gid] : -1;
          }
          if (gid < 0) continue;
          const std::ptrdiff_t idx = lb >= 0 ? shape_.index(box.lc[0][jx], box.lc[1][jy], box.lc[2][jz]) : 0;
          visit(jx + 4 * (jy + 4 * jz), rank, lb, idx);
        }
  }
  // Whether the box is a fast stencil here (its rows' local blocks and cells).
  bool fastRows(const Box& box, const std::vector<const std::uint8_t*>& types, std::array<int, 16>& rowBlock,
                std::array<std::ptrdiff_t, 16>& rowCell) const;
  // Markers that moved into other boxes keep the layout if every new box's
  // local kernel cells are in it already (its margin, see margin_) and each
  // marker stays the kind it was (fast, general, split; the same owner):
  // the new compact rows of fast markers go to restencil_, the new slots of
  // general and split ones to generalRestencil_, applied once every rank
  // agrees. 0: they can; 1: a new box leaves the layout (a margin helps);
  // 2: a marker changes kind or owner (full rebuild, and a margin would not
  // help).
  int canRestencil(const std::vector<const std::uint8_t*>& types);
  // Once markers cross cells, every box grown by one cell per side: its
  // local fluid cells become kernel cells of the layout (zero weights until
  // a marker moves in), so later crossings within a cell only restencil.
  void markMargin(const std::array<long, 3>& i0, const std::array<long, 3>* prev,
                  const std::vector<const std::uint8_t*>& types);
  struct Restencil {
    int marker;
    std::array<int, 16> row;
  };
  std::vector<Restencil> restencil_;
  // A general (or split) marker's new slots: compact index (-1 none), local
  // block and cell, and whether this rank holds fluid of it.
  struct GeneralRestencil {
    int marker;
    std::array<int, kSlots> index, block;
    std::array<std::ptrdiff_t, kSlots> cell;
    bool hasLocal;
  };
  std::vector<GeneralRestencil> generalRestencil_;
  // Per peer rank sharing split markers: the flat buffer positions (split
  // position x kSlots + a lane's, column's or slot's place) this rank
  // sends it and those it receives,
  // both in split and slot order (planned from the geometry after a build
  // or restencil, so both sides list the same slots).
  struct SplitPeer {
    int rank;
    std::vector<int> send, recv;
  };
  std::vector<SplitPeer> splitPeers_;
  mutable std::vector<std::vector<double>> exchangeSend_, exchangeRecv_;
  static constexpr int kSplitTag = 7301;
  void planSplitExchange();
  // Per split marker (position in split_): the tree's nodes whose slots
  // lie on more than one rank (bit jx: x lane jx; bit 4 + jx + 4 jz: the
  // column (jx, jz)), those whose slots all lie on this rank, and those of
  // a shared lane (and the lane's own bit) with no slot in the domain;
  // inBox: some slot of the box is on this rank (else the rank neither
  // sends nor needs the marker's values).
  struct SplitTree {
    std::uint32_t mixed = 0, mine = 0, empty = 0;
    bool inBox = true;
  };
  std::vector<SplitTree> splitTree_;
  static double pairs(double a, double b, double c, double d);
  template <int N, class Leaf>
  static void treeSum(Leaf&& leaf, double* out, bool innerZ);
  template <int Points, int N, bool InnerZ, class RowFn>
  static void treeSumFast(RowFn&& row, double* out);
  template <int N, class RowFn>
  void treeSumFast(const Marker& m, RowFn&& row, double* out) const;
  template <int N, class Leaf>
  void splitPartsOf(int split, Leaf&& leaf, double* out) const;
  // A general marker's slot values, the trees' leaves (+0 in empty slots):
  // weight and weighted fields, or the velocity change (w / (2 rho)) F.
  template <int C, bool Weight>
  auto fieldLeaves(const Marker& m, const std::array<Field, C>& fields) const;
  auto velocityLeaves(const Marker& m) const;
  template <bool AllRows>
  void spreadFast(const Marker& m, std::uint32_t rows, const std::array<double, 3>& dF, double scale);
  // A general marker's slots with compact index in [lo, hi).
  void spreadGeneral(const Marker& m, const std::array<double, 3>& dF, double scale, int lo, int hi);

  const lbm::Domain& domain_;
  Kernel kernel_;
  int points_;  // cells per axis of the kernel's support (P)
  lbm::BlockShape shape_;
  int rank_ = 0;
  std::vector<int> localOf_;                 // global block id -> local index or -1
  std::vector<std::vector<std::uint8_t>> mark_;  // per local block, empty until touched
  std::vector<double> fields_;
  std::size_t stride_ = 0;
  std::vector<Marker> markers_;
  std::vector<std::uint8_t> hasLocal_;
  std::vector<double> gWeight_;  // general slots
  std::vector<int> gIndex_;      // compact index, -1: empty slot
  // Build-time only: the local block and first cell of each fast marker's 16
  // x rows; general slot block (-1 empty) and cell; per touched block,
  // compact index minus cell index per x row.
  std::vector<int> fastBlock_;
  std::vector<std::ptrdiff_t> fastBase_;
  int fastRows_ = 0;
  std::vector<int> gBlock_;
  std::vector<std::ptrdiff_t> gCell_;
  std::vector<std::vector<int>> rowBase_;
  // Per touched block: each x row's span of the layout (first, last cell;
  // -1 none) and whether a cell is a kernel cell (in cells()).
  std::vector<std::vector<std::array<int, 2>>> rowSpan_;
  std::vector<std::vector<std::uint8_t>> kernelCell_;
  // Once markers have crossed into other cells, every full layout holds a
  // margin of one cell around each box (about 1.5x the cells of a
  // sheet), so the next crossings only restencil the markers that crossed.
  bool margin_ = false;
  std::vector<int> split_;
  std::vector<Cell> cells_;
  std::vector<Row> rows_;
  std::vector<std::vector<int>> planeFirst_;  // per local block (empty: untouched), z = 1..n + 1
  std::uint64_t layout_ = 0;
  std::vector<std::uint8_t> touchedBlocks_;
  SpreadPlan spreadPlan_;
  // What the last build saw.
  std::vector<std::array<long, 3>> i0_, lastI0_;  // first cell of each box
  std::vector<std::array<double, 3>> lastPoints_;
  std::vector<const std::uint8_t*> lastTypes_;
  bool built_ = false;
};

// ---- inline loops (the hot part of the forcing) ----

// The canonical tree over a stencil's 64 slot values v(k), k = jx + 4 (jy +
// 4 jz): Y(jx, jz) = (v(jy 0) + v(1)) + (v(2) + v(3)), then Z(jx) the same
// over jz of the Y, then (Z(0) + Z(1)) + (Z(2) + Z(3)); with innerZ the
// columns (jx, jy) instead, their leaves along jz.
inline double Stencils::pairs(double a, double b, double c, double d) { return (a + b) + (c + d); }

template <int N, class Leaf>
void Stencils::treeSum(Leaf&& leaf, double* out, bool innerZ) {
  const int leafStep = innerZ ? 16 : 4, columnStep = innerZ ? 4 : 16;
  double Z[N][4];
  for (int jx = 0; jx < 4; ++jx) {
    double Y[N][4];
    for (int jz = 0; jz < 4; ++jz) {  // (jz: the column; jy: the leaf)
      double l[4][N];
      for (int jy = 0; jy < 4; ++jy) leaf(jx + leafStep * jy + columnStep * jz, l[jy]);
      for (int n = 0; n < N; ++n) Y[n][jz] = pairs(l[0][n], l[1][n], l[2][n], l[3][n]);
    }
    for (int n = 0; n < N; ++n) Z[n][jx] = pairs(Y[n][0], Y[n][1], Y[n][2], Y[n][3]);
  }
  for (int n = 0; n < N; ++n) out[n] = pairs(Z[n][0], Z[n][1], Z[n][2], Z[n][3]);
}

template <int Points, int N, bool InnerZ, class RowFn>
void Stencils::treeSumFast(RowFn&& row, double* out) {
  constexpr int P = Points;
  // One x row (jy, jz) is one 4-wide vector, its lanes the four jx: the
  // same tree as treeSum, the x level last. Rows beyond a narrow kernel's
  // P are +0, as a general marker's empty slots.
  const simd::v4 zero = {0, 0, 0, 0};
  // Leaf l of column c: row (l, c), or (c, l) with InnerZ.
  auto rowOr0 = [&](int l, int c, simd::v4* r) __attribute__((always_inline)) {
    const int jy = InnerZ ? c : l, jz = InnerZ ? l : c;
    if (jy < P && jz < P) row(jy, jz, r);
    else
      for (int n = 0; n < N; ++n) r[n] = zero;
  };
  // Each pair summed as soon as both halves exist (few vectors live: with
  // all 16 rows of 5 sums at once the registers spilled).
  auto column = [&](int jz, simd::v4* y) __attribute__((always_inline)) {
    simd::v4 a[N], b[N];
    rowOr0(0, jz, a);
    rowOr0(1, jz, b);
    for (int n = 0; n < N; ++n) a[n] += b[n];
    simd::v4 c[N];
    rowOr0(2, jz, b);
    rowOr0(3, jz, c);
    for (int n = 0; n < N; ++n) y[n] = a[n] + (b[n] + c[n]);
  };
  simd::v4 A[N], B[N], y[N];
  column(0, A);
  column(1, y);
  for (int n = 0; n < N; ++n) A[n] += y[n];
  column(2, B);
  column(3, y);
  for (int n = 0; n < N; ++n) {
    const simd::v4 Z = A[n] + (B[n] + y[n]);
    out[n] = pairs(Z[0], Z[1], Z[2], Z[3]);
  }
}

template <int N, class RowFn>
void Stencils::treeSumFast(const Marker& m, RowFn&& row, double* out) const {
  const int key = 2 * points_ + (m.innerZ ? 1 : 0);
  switch (key) {
    case 4: treeSumFast<2, N, false>(row, out); break;
    case 5: treeSumFast<2, N, true>(row, out); break;
    case 6: treeSumFast<3, N, false>(row, out); break;
    case 7: treeSumFast<3, N, true>(row, out); break;
    case 9: treeSumFast<4, N, true>(row, out); break;
    default: treeSumFast<4, N, false>(row, out);
  }
}

template <int C, bool Weight>
auto Stencils::fieldLeaves(const Marker& m, const std::array<Field, C>& fields) const {
  std::array<const double*, C> f;
  for (int c = 0; c < C; ++c) f[c] = fieldPtr(fields[c]);
  const std::size_t g = std::size_t(m.general) * kSlots;
  return [this, f, g](int k, double* v) {
    constexpr int W = Weight ? 1 : 0;
    const int i = gIndex_[g + std::size_t(k)];
    const double w = gWeight_[g + std::size_t(k)];
    if constexpr (Weight) v[0] = i < 0 ? 0.0 : w;
    for (int c = 0; c < C; ++c) v[W + c] = i < 0 ? 0.0 : w * f[std::size_t(c)][i];
  };
}

inline auto Stencils::velocityLeaves(const Marker& m) const {
  const double *fx = fieldPtr(FX), *fy = fieldPtr(FY), *fz = fieldPtr(FZ), *r2 = fieldPtr(RINV2);
  const std::size_t g = std::size_t(m.general) * kSlots;
  return [this, fx, fy, fz, r2, g](int k, double* v) {
    const int i = gIndex_[g + std::size_t(k)];
    const double wr = i < 0 ? 0.0 : gWeight_[g + std::size_t(k)] * r2[i];
    v[0] = i < 0 ? 0.0 : wr * fx[i];
    v[1] = i < 0 ? 0.0 : wr * fy[i];
    v[2] = i < 0 ? 0.0 : wr * fz[i];
  };
}

template <int C, bool Weight>
void Stencils::sum(int p, const std::array<Field, C>& fields, double* out) const {
  constexpr int W = Weight ? 1 : 0, N = C + W;
  const Marker& m = markers_[p];
  const double* f[C];
  for (int c = 0; c < C; ++c) f[c] = fieldPtr(fields[c]);
  if (m.general < 0) {
    const simd::v4 px = simd::load(m.phi.data());
    // The weight sum as a tree of its own: five sums at once spilled.
    auto weight = [&](int jy, int jz, simd::v4* r) __attribute__((always_inline)) {
      r[0] = px * (m.phi[4 + jy] * m.phi[8 + jz]);
    };
    auto row = [&](int jy, int jz, simd::v4* r) __attribute__((always_inline)) {
      const simd::v4 w = px * (m.phi[4 + jy] * m.phi[8 + jz]);
      const int i = m.row[jy + 4 * jz];
      for (int c = 0; c < C; ++c) r[c] = w * simd::load(f[c] + i);
    };
    if constexpr (Weight) treeSumFast<1>(m, weight, out);
    treeSumFast<C>(m, row, out + W);
    return;
  }
  treeSum<N>(fieldLeaves<C, Weight>(m, fields), out, m.innerZ);
}

inline void Stencils::velocity(int p, double* out) const {
  const Marker& m = markers_[p];
  const double* f[3] = {fieldPtr(FX), fieldPtr(FY), fieldPtr(FZ)};
  const double* r2 = fieldPtr(RINV2);
  if (m.general < 0) {
    const simd::v4 px = simd::load(m.phi.data());
    auto row = [&](int jy, int jz, simd::v4* r) __attribute__((always_inline)) {
      const simd::v4 w = px * (m.phi[4 + jy] * m.phi[8 + jz]);
      const int i = m.row[jy + 4 * jz];
      const simd::v4 wr = w * simd::load(r2 + i);
      for (int c = 0; c < 3; ++c) r[c] = wr * simd::load(f[c] + i);
    };
    treeSumFast<3>(m, row, out);
    return;
  }
  treeSum<3>(velocityLeaves(m), out, m.innerZ);
}

template <int N, class Leaf>
void Stencils::splitPartsOf(int s, Leaf&& leaf, double* out) const {
  const SplitTree& t = splitTree_[std::size_t(s)];
  const bool innerZ = markers_[std::size_t(split_[std::size_t(s)])].innerZ;
  const int leafStep = innerZ ? 16 : 4, columnStep = innerZ ? 4 : 16;
  for (int jx = 0; jx < 4; ++jx) {
    if (t.mine >> jx & 1u) {  // a whole x lane here: its Z
      double Y[N][4];
      for (int jz = 0; jz < 4; ++jz) {  // (as in treeSum: jz the column, jy the leaf)
        double l[4][N];
        for (int jy = 0; jy < 4; ++jy) leaf(jx + leafStep * jy + columnStep * jz, l[jy]);
        for (int n = 0; n < N; ++n) Y[n][jz] = pairs(l[0][n], l[1][n], l[2][n], l[3][n]);
      }
      for (int n = 0; n < N; ++n) out[jx * N + n] = pairs(Y[n][0], Y[n][1], Y[n][2], Y[n][3]);
      continue;
    }
    if (t.empty >> jx & 1u) {
      for (int n = 0; n < N; ++n) out[jx * N + n] = 0.0;
      continue;
    }
    if (!(t.mixed >> jx & 1u)) continue;  // another rank's lane
    for (int jz = 0; jz < 4; ++jz) {
      const int bit = 4 + jx + 4 * jz, k0 = jx + columnStep * jz;
      if (t.empty >> bit & 1u)
        for (int n = 0; n < N; ++n) out[k0 * N + n] = 0.0;
      if (!(t.mine >> bit & 1u) && !(t.mixed >> bit & 1u)) continue;
      double l[4][N];
      for (int jy = 0; jy < 4; ++jy) leaf(k0 + leafStep * jy, l[jy]);
      if (t.mine >> bit & 1u) {  // a whole (jx, jz) column here: its Y
        for (int n = 0; n < N; ++n) out[k0 * N + n] = pairs(l[0][n], l[1][n], l[2][n], l[3][n]);
        continue;
      }
      for (int jy = 0; jy < 4; ++jy)  // shared column: the slots themselves (others' are 0 here)
        for (int n = 0; n < N; ++n) out[(k0 + leafStep * jy) * N + n] = l[jy][n];
    }
  }
}

template <int C, bool Weight>
void Stencils::splitParts(int p, const std::array<Field, C>& fields, double* out) const {
  const Marker& m = markers_[p];
  splitPartsOf<C + (Weight ? 1 : 0)>(m.split, fieldLeaves<C, Weight>(m, fields), out);
}

inline void Stencils::velocityParts(int p, double* out) const {
  const Marker& m = markers_[p];
  splitPartsOf<3>(m.split, velocityLeaves(m), out);
}

template <int N>
void Stencils::splitSum(int s, const double* parts, double* out) const {
  const SplitTree& t = splitTree_[std::size_t(s)];
  const bool innerZ = markers_[std::size_t(split_[std::size_t(s)])].innerZ;
  const int leafStep = innerZ ? 16 : 4, columnStep = innerZ ? 4 : 16;
  double Z[N][4];
  for (int jx = 0; jx < 4; ++jx) {
    if (!(t.mixed >> jx & 1u)) {  // whole on one rank (or empty: 0)
      for (int n = 0; n < N; ++n) Z[n][jx] = parts[jx * N + n];
      continue;
    }
    double Y[N][4];
    for (int jz = 0; jz < 4; ++jz) {
      const int bit = 4 + jx + 4 * jz, k0 = jx + columnStep * jz;
      for (int n = 0; n < N; ++n)
        Y[n][jz] = t.mixed >> bit & 1u
                       ? pairs(parts[k0 * N + n], parts[(k0 + leafStep) * N + n], parts[(k0 + 2 * leafStep) * N + n],
                               parts[(k0 + 3 * leafStep) * N + n])
                       : parts[k0 * N + n];
    }
    for (int n = 0; n < N; ++n) Z[n][jx] = pairs(Y[n][0], Y[n][1], Y[n][2], Y[n][3]);
  }
  for (int n = 0; n < N; ++n) out[n] = pairs(Z[n][0], Z[n][1], Z[n][2], Z[n][3]);
}

template <bool AllRows>
inline void Stencils::spreadFast(const Marker& m, std::uint32_t rows, const std::array<double, 3>& dF, double scale) {
  double* fx = field(FX);
  double* fy = field(FY);
  double* fz = field(FZ);
  const simd::v4 px = simd::load(m.phi.data());
  const double d0 = dF[0] * scale, d1 = dF[1] * scale, d2 = dF[2] * scale;
  forRows([&](int jy, int jz) {
    if (!AllRows && !(rows >> (jy + 4 * jz) & 1u)) return;
    const double wyz = m.phi[4 + jy] * m.phi[8 + jz];
    const int i = m.row[jy + 4 * jz];
    const simd::v4 w = px * wyz;
    simd::store(fx + i, simd::load(fx + i) + d0 * w);
    simd::store(fy + i, simd::load(fy + i) + d1 * w);
    simd::store(fz + i, simd::load(fz + i) + d2 * w);
  });
}

inline void Stencils::spreadGeneral(const Marker& m, const std::array<double, 3>& dF, double scale, int lo, int hi) {
  double* fx = field(FX);
  double* fy = field(FY);
  double* fz = field(FZ);
  const std::size_t g = std::size_t(m.general) * kSlots;
  for (int k = 0; k < kSlots; ++k) {
    const int i = gIndex_[g + k];
    if (i < lo || i >= hi) continue;  // (empty slots are -1)
    const double w = gWeight_[g + k];
    fx[i] += (dF[0] * scale) * w;
    fy[i] += (dF[1] * scale) * w;
    fz[i] += (dF[2] * scale) * w;
  }
}

inline void Stencils::spread(int p, const std::array<double, 3>& dF, double scale) {
  const Marker& m = markers_[p];
  if (m.general < 0) spreadFast<true>(m, 0, dF, scale);
  else spreadGeneral(m, dF, scale, 0, int(stride_));
}

}  // namespace velarium::ibm
