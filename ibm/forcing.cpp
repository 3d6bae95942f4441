#include "ibm/forcing.hpp"

#include "ibm/row_moments.hpp"
#include "lbm/kernel/stream_collide.hpp"
#include "lbm/lattice.hpp"

#include <array>
#include <cmath>
#include <cstdint>
#include <cstring>
#include <limits>
#include <stdexcept>
#include <string>
#include <utility>

#include <omp.h>

namespace velarium::ibm {

using namespace detail;

namespace {

// The touched cells' force entries of the fluid, row by row: a row whose
// cells are all kernel cells is contiguous both in the block and in the
// scratch fields and goes to whole(f0, f1, f2, row) with its three force
// components; the others cell by cell to each(F, cellIndex, i), i in cells().
// Rows and cells in the order of cells(), so sums are those of cell by cell.
// Rows [first, last) of rows() only (default: all); their blocks' force
// arrays must exist then.
template <class L, class Real, class Whole, class Each>
void forTouchedForces(lbm::Fluid<L, Real>& fluid, const Stencils& stencils, Whole&& whole, Each&& each,
                      int first = 0, int last = -1) {
  const std::size_t cells = fluid.shape().cells;
  const auto& touched = stencils.cells();
  const auto& rows = stencils.rows();
  if (last < 0) last = int(rows.size());
  int lastBlock = -1;
  Real* F = nullptr;
  for (int q = first; q < last; ++q) {
    const auto& row = rows[q];
    if (row.block != lastBlock) {
      lastBlock = row.block;
      F = first == 0 && last == int(rows.size()) ? fluid.force(row.block) : fluid.blocks()[row.block].force.data();
    }
    if (row.last - row.first == row.length) {
      Real* f0 = F + row.index;
      whole(f0, f0 + cells, f0 + 2 * cells, row);
      continue;
    }
    for (int i = row.first; i < row.last; ++i) each(F, touched[i].index, i);
  }
}

// The spread cell forces of this rank summed (the report's Eulerian force):
// rows in chunks, each summed in row order, then the chunks in order, so the
// sum is the same for any thread count.
std::array<double, 3> eulerianSum(const Stencils& stencils) {
  const double* fx = stencils.field(FX);
  const double* fy = stencils.field(FY);
  const double* fz = stencils.field(FZ);
  const auto& touched = stencils.cells();
  const auto& rows = stencils.rows();
  constexpr int kChunk = 64;
  const int nr = int(rows.size());
  const int chunks = (nr + kChunk - 1) / kChunk;
  std::vector<std::array<double, 3>> part(static_cast<std::size_t>(chunks));
#pragma omp parallel for schedule(static)
  for (int c = 0; c < chunks; ++c) {
    double l0 = 0, l1 = 0, l2 = 0;
    for (int q = c * kChunk; q < std::min(nr, (c + 1) * kChunk); ++q) {
      const auto& row = rows[std::size_t(q)];
      if (row.last - row.first == row.length) {
        for (int x = 0; x < row.length; ++x) {
          l0 += fx[row.compact + x];
          l1 += fy[row.compact + x];
          l2 += fz[row.compact + x];
        }
        continue;
      }
      for (int i = row.first; i < row.last; ++i) {
        const int k = touched[std::size_t(i)].compact;
        l0 += fx[k];
        l1 += fy[k];
        l2 += fz[k];
      }
    }
    part[std::size_t(c)] = {l0, l1, l2};
  }
  std::array<double, 3> sum{0, 0, 0};
  for (const auto& p : part)
    for (int d = 0; d < 3; ++d) sum[d] += p[d];
  return sum;
}

// dst[0, len) = +0 + src converted (a row of the write-back onto a saved
// copy of +0). The +0 matters in float: a tiny negative double converts
// to -0, and the write-back of apply() stores +0 + -0 = +0 there.
template <class Real>
void copyRow(Real* dst, const double* src, int len) {
  int x = 0;
  if constexpr (sizeof(Real) == sizeof(double)) {  // a double IB force is never -0 (sums onto +0)
    for (; x + 4 <= len; x += 4) simd::store(dst + x, simd::load(src + x));
    for (; x < len; ++x) dst[x] = src[x];
  } else {
    for (; x < len; ++x) dst[x] = Real(0) + Real(src[x]);
  }
}

// Whether every value is +0 (all bits clear: adding it to a sum that is
// not -0 changes nothing).
template <class Real>
bool allPositiveZero(const std::vector<std::array<Real, 3>>& v) {
  static_assert(sizeof(std::array<Real, 3>) % sizeof(std::uint32_t) == 0);
  const std::size_t words = v.size() * sizeof(v[0]) / sizeof(std::uint32_t);
  std::uint32_t bits = 0;
  for (std::size_t i = 0; i < words; ++i) {
    std::uint32_t w;
    std::memcpy(&w, reinterpret_cast<const char*>(v.data()) + i * sizeof w, sizeof w);
    bits |= w;
  }
  return bits == 0;
}

}  // namespace

template <class L, class Real>
void cellMoments(lbm::Fluid<L, Real>& fluid, const std::vector<Support::Cell>& cells, std::vector<double>& rho,
                 std::vector<std::array<double, 3>>* u) {
  const auto& shape = fluid.shape();
  const bool oddNext = !fluid.natural();  // as Fluid::macroscopic reads them
  rho.resize(cells.size());
  if (u) u->resize(cells.size());
  for (std::size_t c = 0; c < cells.size(); ++c) {
    const auto [r, jx, jy, jz] =
        densityMomentum<L, Real>(fluid.blocks()[cells[c].localBlock], shape, cells[c].index, oddNext);
    rho[c] = r;
    if (u) (*u)[c] = {jx / r, jy / r, jz / r};
  }
}

template <class L, class Real>
Forcing<L, Real>::Forcing(const lbm::Domain& domain, ForcingParams params)
    : params_(params), stencils_(domain, Kernel(params.kernel)) {
  if (params.iterations < 1)
    throw std::invalid_argument("immersed boundary: forcing iterations must be >= 1, got " +
                                std::to_string(params.iterations));
}

template <class L, class Real>
void Forcing<L, Real>::loadMoments(lbm::Fluid<L, Real>& fluid, bool restored) {
  const auto& shape = fluid.shape();
  const bool oddNext = !fluid.natural();  // as Fluid::macroscopic reads them
  const auto& cells = stencils_.cells();
  const auto& rows = stencils_.rows();
  const long nr = long(rows.size());
  double* ux = stencils_.field(UX);
  double* uy = stencils_.field(UY);
  double* uz = stencils_.field(UZ);
  double* rho = stencils_.field(RHO);
  double* rinv2 = stencils_.field(RINV2);
  // The sums of the rows stepHooks took in the last step, if they hold.
  const bool useEarly = early_.fluid == &fluid && early_.time == fluid.time() && early_.layout == stencils_.layout() &&
                        early_.taken.size() == rows.size();
  updateFaceMasks(shape);
  early_.fluid = nullptr;  // the fields are overwritten now: once only
  momentsTaken_ = 0;
  if (useEarly)
    for (auto t : early_.taken) momentsTaken_ += t;
#pragma omp parallel for schedule(static)
  for (long q = 0; q < nr; ++q) {
    const auto& row = rows[q];
    const auto& b = fluid.blocks()[row.block];
    if (row.interior) {
      const int k = row.compact;
      double *rx = ux + k, *ry = uy + k, *rz = uz + k, *rr = rho + k, *r2 = rinv2 + k;
      const std::size_t n = shape.cells;
      const std::uint32_t m = faceMasks_[q];
      const bool taken = useEarly && early_.taken[q];
      if (m != 0) {  // two parts (see rowSums), the first one unless the hook took it
        if (oddNext) {
          if (!taken) rowSums<L, Real, true, 0>(b, shape, row.index, row.length, rx, ry, rz, rr, m);
          rowSums<L, Real, true, 1>(b, shape, row.index, row.length, rx, ry, rz, rr, m);
        } else {
          if (!taken) rowSums<L, Real, false, 0>(b, shape, row.index, row.length, rx, ry, rz, rr, m);
          rowSums<L, Real, false, 1>(b, shape, row.index, row.length, rx, ry, rz, rr, m);
        }
      } else if (!taken) {
        // Not taken in the step: away from the faces (no ghosts), or at a
        // block's x face. There the middle cells sum the row's y/z ghosts
        // last and the end cells their own (cellGhostMask), as on every path.
        const int x0 = shape.coordinates(row.index)[0];
        const std::uint32_t my = rowGhostMask<L>(shape, row);
        if (my == 0) {
          if (oddNext) rowSums<L, Real, true>(b, shape, row.index, row.length, rx, ry, rz, rr);
          else rowSums<L, Real, false>(b, shape, row.index, row.length, rx, ry, rz, rr);
        } else if (oddNext) {
          rowSums<L, Real, true, 0>(b, shape, row.index, row.length, rx, ry, rz, rr, my);
          rowSums<L, Real, true, 1>(b, shape, row.index, row.length, rx, ry, rz, rr, my);
        } else {
          rowSums<L, Real, false, 0>(b, shape, row.index, row.length, rx, ry, rz, rr, my);
          rowSums<L, Real, false, 1>(b, shape, row.index, row.length, rx, ry, rz, rr, my);
        }
        for (int x : {0, row.length - 1}) {
          if (x0 + x != 1 && x0 + x != shape.n) continue;
          auto& bw = fluid.blocks()[row.block];
          const auto [cr, cx, cy, cz] = cellSums<L, Real>(bw, shape, row.index + x, oddNext);
          rr[x] = cr;
          rx[x] = cx;
          ry[x] = cy;
          rz[x] = cz;
        }
      }
      if (!restored) {
        const Real* F = b.force.empty() ? nullptr : b.force.data() + row.index;
        rowFinish<Real, 1>(row.length, rx, ry, rz, rr, r2, F, n);
      } else if (savedZero_) {
        rowFinish<Real, 1>(row.length, rx, ry, rz, rr, r2, nullptr, n);  // (+0 added to j changes no sum)
      } else if (row.last - row.first == row.length) {
        rowFinish<Real, 3>(row.length, rx, ry, rz, rr, r2, saved_[row.first].data(), 1);
      } else {
        // Restored, a row with gaps (padding of a narrow kernel, cells between
        // two supports): the blocks still hold the last IB force on its kernel
        // cells, so the row's force comes from saved_ and the gaps get zero
        // (their values only meet zero weights: any finite value will do).
        thread_local std::vector<Real> gapped;
        const int len = row.length;
        gapped.assign(3 * std::size_t(len), Real(0));
        for (int c = row.first; c < row.last; ++c) {
          const int x = cells[c].compact - k;
          for (int d = 0; d < 3; ++d) gapped[d * len + x] = saved_[c][d];
        }
        rowFinish<Real, 1>(len, rx, ry, rz, rr, r2, gapped.data(), len);
      }
      continue;
    }
    for (int c = row.first; c < row.last; ++c) {
      const int k = cells[c].compact;
      const auto [r, jx, jy, jz] = densityMomentum<L, Real>(fluid.blocks()[cells[c].block], shape, cells[c].index,
                                                            oddNext, restored ? &saved_[c] : nullptr);
      ux[k] = jx / r;
      uy[k] = jy / r;
      uz[k] = jz / r;
      rho[k] = r;
      rinv2[k] = 1 / (2 * r);
    }
  }
  // Force fields are contiguous: one sweep (gaps and padding stay finite).
  std::fill(stencils_.field(FX), stencils_.field(FX) + 3 * stencils_.stride(), 0.0);
}

template <class L, class Real>
typename lbm::Fluid<L, Real>::StepHooks Forcing<L, Real>::stepHooks(lbm::Fluid<L, Real>& fluid) {
  typename lbm::Fluid<L, Real>::StepHooks hooks;
  early_.fluid = nullptr;
  if (!stencils_.built()) return hooks;  // no cells yet: apply() reads them
  if (pending_) {  // the deferred write-back, plane by plane
    pending_ = false;
    // Force arrays exist on every touched block (the hooks run in threads
    // and must not allocate).
    int lastBlock = -1;
    for (const auto& row : stencils_.rows())
      if (row.block != lastBlock) fluid.force(lastBlock = row.block);
    hooks.beforePlane = [this, &fluid](int lb, int z) {
      const auto [first, last] = stencils_.planeRows(lb, z);
      if (first < last) writeBack(fluid, first, last);
    };
  }
  updateFaceMasks(fluid.shape());  // (the hooks run in threads)
  early_.fluid = &fluid;
  early_.time = fluid.time() + 1;  // after the step
  early_.layout = stencils_.layout();
  early_.taken.assign(stencils_.rows().size(), 0);
  const bool oddNext = fluid.time() % 2 == 0;  // an even step leaves them swapped
  hooks.afterSwept = [this, &fluid, oddNext](int lb, int z) { takeMoments(fluid, lb, z, oddNext); };
  return hooks;
}

template <class L, class Real>
void Forcing<L, Real>::writeBack(lbm::Fluid<L, Real>& fluid, int first, int last) {
  const std::size_t cells = fluid.shape().cells;
  const double* fx = stencils_.field(FX);
  const double* fy = stencils_.field(FY);
  const double* fz = stencils_.field(FZ);
  const auto& touched = stencils_.cells();
  forTouchedForces(
      fluid, stencils_,
      [&](Real* f0, Real* f1, Real* f2, const Stencils::Row& row) {
        const double *gx = fx + row.compact, *gy = fy + row.compact, *gz = fz + row.compact;
        if (savedZero_) {  // +0 + g is g
          copyRow(f0, gx, row.length);
          copyRow(f1, gy, row.length);
          copyRow(f2, gz, row.length);
          return;
        }
        const std::array<Real, 3>* sv = saved_.data() + row.first;
        for (int x = 0; x < row.length; ++x) {
          f0[x] = sv[x][0] + Real(gx[x]);
          f1[x] = sv[x][1] + Real(gy[x]);
          f2[x] = sv[x][2] + Real(gz[x]);
        }
      },
      [&](Real* F, std::ptrdiff_t idx, int i) {
        const int k = touched[i].compact;
        F[idx] = saved_[i][0] + Real(fx[k]);
        F[cells + idx] = saved_[i][1] + Real(fy[k]);
        F[2 * cells + idx] = saved_[i][2] + Real(fz[k]);
      },
      first, last);
}

template <class L, class Real>
void Forcing<L, Real>::flush(lbm::Fluid<L, Real>& fluid) {
  if (!pending_) return;
  pending_ = false;
  writeBack(fluid, 0, int(stencils_.rows().size()));
}

template <class L, class Real>
void Forcing<L, Real>::updateFaceMasks(const lbm::BlockShape& shape) {
  if (faceMaskLayout_ == stencils_.layout()) return;
  faceMaskLayout_ = stencils_.layout();
  const auto& rows = stencils_.rows();
  faceMasks_.resize(rows.size());
  for (std::size_t q = 0; q < rows.size(); ++q) faceMasks_[q] = faceMask<L>(shape, rows[q]);
}

template <class L, class Real>
void Forcing<L, Real>::takeMoments(const lbm::Fluid<L, Real>& fluid, int lb, int z, bool oddNext) {
  // The hook comes for planes 2..n-1; planes 1 and n (next to the ghost
  // planes) are taken with planes 2 and n-1, once their neighbour planes in
  // the block are swept (the rest comes from the ghost layer: faceMask).
  const int n = fluid.shape().n;
  if (z == 2) takePlane(fluid, lb, 1, oddNext);
  takePlane(fluid, lb, z, oddNext);
  if (z == n - 1) takePlane(fluid, lb, n, oddNext);
}

template <class L, class Real>
void Forcing<L, Real>::takePlane(const lbm::Fluid<L, Real>& fluid, int lb, int z, bool oddNext) {
  const auto [first, last] = stencils_.planeRows(lb, z);
  if (first == last) return;
  const auto& shape = fluid.shape();
  const auto& b = fluid.blocks()[lb];
  const auto& rows = stencils_.rows();
  double* ux = stencils_.field(UX);
  double* uy = stencils_.field(UY);
  double* uz = stencils_.field(UZ);
  double* rho = stencils_.field(RHO);
  for (int q = first; q < last; ++q) {
    const auto& row = rows[q];
    const int k = row.compact;
    if (const std::uint32_t m = faceMasks_[q]; m != 0) {  // the first part now, the rest after the step
      if (oddNext) rowSums<L, Real, true, 0>(b, shape, row.index, row.length, ux + k, uy + k, uz + k, rho + k, m);
      else rowSums<L, Real, false, 0>(b, shape, row.index, row.length, ux + k, uy + k, uz + k, rho + k, m);
      early_.taken[q] = 1;
      continue;
    }
    if (!row.awayFromFaces) continue;  // read after the step (ghosts, boundary rules)
    if (oddNext) rowSums<L, Real, true>(b, shape, row.index, row.length, ux + k, uy + k, uz + k, rho + k);
    else rowSums<L, Real, false>(b, shape, row.index, row.length, ux + k, uy + k, uz + k, rho + k);
    early_.taken[q] = 1;
  }
}

template <class L, class Real>
template <int C, bool Weight>
void Forcing<L, Real>::interpolate(const std::array<Field, C>& fields, std::vector<double>& out, MPI_Comm comm) {
  constexpr int N = C + (Weight ? 1 : 0);  // sums per marker
  const int np = stencils_.points();
  out.resize(std::size_t(np) * N);
  auto alone = [&](int p) { return stencils_.computes(p) && stencils_.marker(p).split < 0; };
#pragma omp parallel for schedule(static)
  for (int p = 0; p < np; ++p)
    if (alone(p)) stencils_.sum<C, Weight>(p, fields, &out[std::size_t(p) * N]);
  // Split markers: this rank's parts of their sums, completed by the other
  // ranks' (see Stencils::splitParts), then added up in the canonical tree.
  const auto& split = stencils_.splitMarkers();
  if (split.empty()) return;
  const std::size_t per = std::size_t(Stencils::kSlots) * N;
  // (Not zeroed as a whole: 2 MB a pass for the bench plate's 768 split
  // markers; the parts set every position the sums read.)
  splitBuf_.resize(split.size() * per);
  for (std::size_t i = 0; i < split.size(); ++i)
    if (stencils_.computes(split[i])) stencils_.splitParts<C, Weight>(split[i], fields, &splitBuf_[i * per]);
    else if (stencils_.splitInBox(i)) std::fill_n(&splitBuf_[i * per], per, 0.0);  // (it sends its solid cells' zeros)
  stencils_.exchangeSplitSlots(splitBuf_, N);
  for (std::size_t i = 0; i < split.size(); ++i)  // (only the ranks computing a marker use its sums)
    if (stencils_.computes(split[i])) stencils_.splitSum<N>(int(i), &splitBuf_[i * per], &out[std::size_t(split[i]) * N]);
}

template <class L, class Real>
void Forcing<L, Real>::interpolateVelocity(std::vector<double>& out, MPI_Comm comm) {
  const int np = stencils_.points();
  out.resize(std::size_t(np) * 3);
  auto alone = [&](int p) { return stencils_.computes(p) && stencils_.marker(p).split < 0; };
#pragma omp parallel for schedule(static)
  for (int p = 0; p < np; ++p)
    if (alone(p)) stencils_.velocity(p, &out[std::size_t(p) * 3]);
  const auto& split = stencils_.splitMarkers();
  if (split.empty()) return;
  const std::size_t per = std::size_t(Stencils::kSlots) * 3;
  // (Not zeroed as a whole: 2 MB a pass for the bench plate's 768 split
  // markers; the parts set every position the sums read.)
  splitBuf_.resize(split.size() * per);
  for (std::size_t i = 0; i < split.size(); ++i)
    if (stencils_.computes(split[i])) stencils_.velocityParts(split[i], &splitBuf_[i * per]);
    else if (stencils_.splitInBox(i)) std::fill_n(&splitBuf_[i * per], per, 0.0);  // (it sends its solid cells' zeros)
  stencils_.exchangeSplitSlots(splitBuf_, 3);
  for (std::size_t i = 0; i < split.size(); ++i)  // (only the ranks computing a marker use its sums)
    if (stencils_.computes(split[i])) stencils_.splitSum<3>(int(i), &splitBuf_[i * per], &out[std::size_t(split[i]) * 3]);
}

template <class L, class Real>
ForcingReport Forcing<L, Real>::apply(lbm::Fluid<L, Real>& fluid, Markers& markers) {
  withdrawable_ = false;  // the stencils' cells may change now
  pending_ = false;
  stencils_.build(markers.position, cellTypes(fluid));
  return forceBuilt(fluid, markers, false, false);
}

template <class L, class Real>
ForcingReport Forcing<L, Real>::reapply(lbm::Fluid<L, Real>& fluid, Markers& markers) {
  return reapply(fluid, markers, false);
}

template <class L, class Real>
ForcingReport Forcing<L, Real>::reapplyDeferred(lbm::Fluid<L, Real>& fluid, Markers& markers) {
  return reapply(fluid, markers, true);
}

template <class L, class Real>
ForcingReport Forcing<L, Real>::reapply(lbm::Fluid<L, Real>& fluid, Markers& markers, bool defer) {
  // While the cells stay, withdraw() would only write saved_ back to them.
  bool restored = withdrawable_;
  if (restored)
    stencils_.build(markers.position, cellTypes(fluid), [&] {
      withdraw(fluid);  // new cells: the old ones get their force back first
      restored = false;
    });
  else stencils_.build(markers.position, cellTypes(fluid));
  withdrawable_ = false;
  pending_ = false;  // replaced by this forcing's
  return forceBuilt(fluid, markers, restored, defer && restored);
}

template <class L, class Real>
ForcingReport Forcing<L, Real>::forceBuilt(lbm::Fluid<L, Real>& fluid, Markers& markers, bool restored, bool defer) {
  const auto& domain = fluid.domain();
  const MPI_Comm comm = domain.comm();
  const int rank = domain.rank();
  int ranks = 1;
  MPI_Comm_size(comm, &ranks);
  const int np = stencils_.points();
  loadMoments(fluid, restored);

  // First pass also gives each marker its fluid weight W and density.
  interpolate<4, true>({RHO, UX, UY, UZ}, first_, comm);
  W_.resize(np);
  scale_.resize(np);
  rhoM_.resize(np);
  uM_.resize(np);
  // Gathered from the owners at the end: per marker its force (3) and,
  // when measured, the slip after; then per rank its largest slip before
  // (a max needs no per-marker value: 3 or 4 doubles a marker instead of 5
  // in the one collective, 1.6 MB a step less for 1e5 markers).
  const bool slipAfter = measureSlip_;
  const int width = slipAfter ? 4 : 3;
  gather_.assign(std::size_t(np) * std::size_t(width) + std::size_t(ranks), 0.0);
  double slipBefore = 0;
  force_.assign(np, {0, 0, 0});
  dF_.resize(np);
  const bool freeSlip = params_.tangential == Tangential::FreeSlip;
  // The velocity error the forcing removes: all of U - u, or its normal part.
  auto error = [&](int p) {
    std::array<double, 3> e;
    for (int d = 0; d < 3; ++d) e[d] = markers.velocity[p][d] - uM_[p][d];
    if (freeSlip) {
      const auto& n = markers.normal[p];
      const double en = e[0] * n[0] + e[1] * n[1] + e[2] * n[2];
      for (int d = 0; d < 3; ++d) e[d] = en * n[d];
    }
    return e;
  };
  auto slip = [&](int p) {
    const auto e = error(p);
    return std::sqrt(e[0] * e[0] + e[1] * e[1] + e[2] * e[2]);
  };
  // This iteration's force change of a marker (added to its force).
  auto change = [&](int p) {
    std::array<double, 3> dF = error(p);
    for (int d = 0; d < 3; ++d) {
      dF[d] *= 2 * rhoM_[p];
      force_[p][d] += dF[d];
    }
    return dF;
  };
  // The marker bookkeeping runs on all threads (as serial loops it held the
  // second thread idle: fixed markers 1.48-1.50 -> 1.40 ms on two threads),
  // four markers at a time where all four are computed here (their
  // divisions were a chain of scalar ones; lane-wise IEEE, the same quotients).
  const int threads = omp_get_max_threads();
  const int groups = (np + 3) / 4;
  auto computed4 = [&](int p) {
    return p + 4 <= np && stencils_.computes(p) && stencils_.computes(p + 1) && stencils_.computes(p + 2) &&
           stencils_.computes(p + 3);
  };
  int bad = np;  // the first marker with no fluid in its support
#pragma omp parallel for schedule(static) reduction(min : bad) reduction(max : slipBefore)
  for (int g = 0; g < groups; ++g) {
    const int p0 = 4 * g, p1 = std::min(np, p0 + 4);
    for (int p = p0; p < p1; ++p)
      if (stencils_.marker(p).owner < 0 || (stencils_.computes(p) && !(first_[std::size_t(p) * 5] > 0)))
        bad = std::min(bad, p);
    if (computed4(p0)) {
      const auto lanes = [&](auto value) { return simd::v4{value(p0), value(p0 + 1), value(p0 + 2), value(p0 + 3)}; };
      simd::v4 r[5];
      for (int k = 0; k < 5; ++k) r[k] = lanes([&](int q) { return first_[std::size_t(q) * 5 + k]; });
      const simd::v4 area = lanes([&](int q) { return markers.area[q]; });
      const simd::v4 scale = area / r[0], rho = r[1] / r[0], ux = r[2] / r[0], uy = r[3] / r[0], uz = r[4] / r[0];
      for (int l = 0; l < 4; ++l) {
        W_[p0 + l] = r[0][l];
        scale_[p0 + l] = scale[l];
        rhoM_[p0 + l] = rho[l];
        uM_[p0 + l] = {ux[l], uy[l], uz[l]};
      }
    } else {
      for (int p = p0; p < p1; ++p) {
        if (!stencils_.computes(p)) continue;
        const double* r = &first_[std::size_t(p) * 5];
        W_[p] = r[0];
        scale_[p] = markers.area[p] / r[0];  // the spread's factor, once per step instead of once per iteration
        rhoM_[p] = r[1] / r[0];
        uM_[p] = {r[2] / r[0], r[3] / r[0], r[4] / r[0]};
      }
    }
    for (int p = p0; p < p1; ++p) {
      if (!stencils_.computes(p)) continue;
      slipBefore = std::max(slipBefore, slip(p));
      if (threads > 1) dF_[p] = change(p);  // one thread: computed as it is spread
    }
  }
  if (bad == np) bad = -1;
  if (ranks > 1) MPI_Allreduce(MPI_IN_PLACE, &bad, 1, MPI_INT, MPI_MAX, comm);
  if (bad >= 0)
    throw std::runtime_error("immersed boundary: marker " + std::to_string(bad) + " at (" +
                             std::to_string(markers.position[bad][0]) + ", " + std::to_string(markers.position[bad][1]) +
                             ", " + std::to_string(markers.position[bad][2]) +
                             ") has no fluid cell in its support at step " + std::to_string(fluid.time()));

  for (int it = 0; it < params_.iterations; ++it) {
    if (it > 0) {
      interpolateVelocity(result_, comm);
#pragma omp parallel for schedule(static)
      for (int g = 0; g < groups; ++g) {
        const int p0 = 4 * g, p1 = std::min(np, p0 + 4);
        if (computed4(p0)) {  // as above
          simd::v4 u[3], w;
          for (int l = 0; l < 4; ++l) {
            for (int d = 0; d < 3; ++d)
              u[d][l] = first_[std::size_t(p0 + l) * 5 + 2 + d] + result_[std::size_t(p0 + l) * 3 + d];
            w[l] = W_[p0 + l];
          }
          for (int d = 0; d < 3; ++d) u[d] /= w;
          for (int l = 0; l < 4; ++l) uM_[p0 + l] = {u[0][l], u[1][l], u[2][l]};
        } else {
          for (int p = p0; p < p1; ++p)
            if (stencils_.computes(p))
              for (int d = 0; d < 3; ++d)
                uM_[p][d] = (first_[std::size_t(p) * 5 + 2 + d] + result_[std::size_t(p) * 3 + d]) / W_[p];
        }
        if (threads > 1)
          for (int p = p0; p < p1; ++p)
            if (stencils_.computes(p)) dF_[p] = change(p);
      }
    }
    // Spread in marker order: every rank (and thread) adds to a cell in the
    // same order. One thread: each marker's change spread at once (its
    // arithmetic hides under the spread's stores; as a pass of its own it
    // cost 0.1 ms a step here).
    if (threads == 1) {
      for (int p = 0; p < np; ++p)
        if (stencils_.computes(p)) stencils_.spread(p, change(p), scale_[p]);
    } else {
      stencils_.spreadAll(dF_, scale_);
    }
  }
  // The slip left after the k iterations takes one more velocity pass; it
  // serves only the report, so it is skipped when not asked for.
  if (slipAfter) interpolateVelocity(result_, comm);
#pragma omp parallel for schedule(static)
  for (int p = 0; p < np; ++p) {
    double* g = &gather_[std::size_t(p) * std::size_t(width)];
    if (stencils_.marker(p).owner != rank) {  // non-owners of split markers send zeros
      std::fill_n(g, width, 0.0);
      continue;
    }
    g[0] = force_[p][0];
    g[1] = force_[p][1];
    g[2] = force_[p][2];
    if (!slipAfter) continue;
    for (int d = 0; d < 3; ++d) uM_[p][d] = (first_[std::size_t(p) * 5 + 2 + d] + result_[std::size_t(p) * 3 + d]) / W_[p];
    g[3] = slip(p);
  }
  gather_[std::size_t(np) * std::size_t(width) + std::size_t(rank)] = slipBefore;
  if (ranks > 1) MPI_Allreduce(MPI_IN_PLACE, gather_.data(), int(gather_.size()), MPI_DOUBLE, MPI_SUM, comm);

  // The report's sums in chunks of markers, each summed in marker order,
  // then the chunks in order: the same for any thread or rank count.
  ForcingReport rep;
  markers.force.resize(np);
  constexpr int kChunk = 256;
  const int chunks = (np + kChunk - 1) / kChunk;
  std::vector<std::array<double, 5>> part(static_cast<std::size_t>(chunks));  // slip after (max), sum2, force
#pragma omp parallel for schedule(static)
  for (int c = 0; c < chunks; ++c) {
    std::array<double, 5> a{0, 0, 0, 0, 0};
    for (int p = c * kChunk; p < std::min(np, (c + 1) * kChunk); ++p) {
      const double* g = &gather_[std::size_t(p) * std::size_t(width)];
      markers.force[p] = {g[0], g[1], g[2]};
      if (slipAfter) {
        a[0] = std::max(a[0], g[3]);
        a[1] += g[3] * g[3];
      }
      for (int d = 0; d < 3; ++d) a[2 + d] += g[d] * markers.area[p];
    }
    part[std::size_t(c)] = a;
  }
  for (int r = 0; r < ranks; ++r)
    rep.slipBefore = std::max(rep.slipBefore, gather_[std::size_t(np) * std::size_t(width) + std::size_t(r)]);
  double sum2 = 0;
  for (const auto& a : part) {
    rep.slipMax = std::max(rep.slipMax, a[0]);
    sum2 += a[1];
    for (int d = 0; d < 3; ++d) rep.lagrangianForce[d] += a[2 + d];
  }
  rep.slipRms = np > 0 ? std::sqrt(sum2 / np) : 0;
  if (!slipAfter) rep.slipMax = rep.slipRms = std::numeric_limits<double>::quiet_NaN();

  const std::size_t cells = fluid.shape().cells;
  const std::array<double, 3> local = eulerianSum(stencils_);
  // What was there before, so withdraw() can restore it exactly.
  // (The stencils, and so their cells, stay as they are until the next apply.)
  // Restored: it is saved_ already, and the blocks need not be read.
  saved_.resize(stencils_.cells().size());
  withdrawable_ = true;
  const double* fx = stencils_.field(FX);
  const double* fy = stencils_.field(FY);
  const double* fz = stencils_.field(FZ);
  const auto& touched = stencils_.cells();
  if (defer) {
    // The blocks get saved_ + the IB force while the next step sweeps them
    // (stepHooks).
    pending_ = true;
  } else if (restored) {
    writeBack(fluid, 0, int(stencils_.rows().size()));
  } else {
    forTouchedForces(
        fluid, stencils_,
        [&](Real* f0, Real* f1, Real* f2, const Stencils::Row& row) {
          const double *gx = fx + row.compact, *gy = fy + row.compact, *gz = fz + row.compact;
          std::array<Real, 3>* sv = saved_.data() + row.first;
          for (int x = 0; x < row.length; ++x) {
            sv[x] = {f0[x], f1[x], f2[x]};
            f0[x] += Real(gx[x]);
            f1[x] += Real(gy[x]);
            f2[x] += Real(gz[x]);
          }
        },
        [&](Real* F, std::ptrdiff_t idx, int i) {
          const int k = touched[i].compact;
          saved_[i] = {F[idx], F[cells + idx], F[2 * cells + idx]};
          F[idx] += Real(fx[k]);
          F[cells + idx] += Real(fy[k]);
          F[2 * cells + idx] += Real(fz[k]);
        });
    savedZero_ = allPositiveZero(saved_);
  }
  if (ranks > 1) MPI_Allreduce(local.data(), rep.eulerianForce.data(), 3, MPI_DOUBLE, MPI_SUM, comm);
  else rep.eulerianForce = local;
  return rep;
}

template <class L, class Real>
void Forcing<L, Real>::withdraw(lbm::Fluid<L, Real>& fluid) {
  pending_ = false;  // (the blocks hold saved_ + the last written IB force; saved_ is written below)
  if (!withdrawable_) return;
  const std::size_t cells = fluid.shape().cells;
  forTouchedForces(
      fluid, stencils_,
      [&](Real* f0, Real* f1, Real* f2, const Stencils::Row& row) {
        const std::array<Real, 3>* sv = saved_.data() + row.first;
        for (int x = 0; x < row.length; ++x) {
          f0[x] = sv[x][0];
          f1[x] = sv[x][1];
          f2[x] = sv[x][2];
        }
      },
      [&](Real* F, std::ptrdiff_t idx, int i) {
        F[idx] = saved_[i][0];
        F[cells + idx] = saved_[i][1];
        F[2 * cells + idx] = saved_[i][2];
      });
  withdrawable_ = false;
}

#define VELARIUM_IBM_INSTANTIATE(L, R)                                                                    \
  template class Forcing<lbm::L, R>;                                                                    \
  template void cellMoments<lbm::L, R>(lbm::Fluid<lbm::L, R>&, const std::vector<Support::Cell>&,        \
                                       std::vector<double>&, std::vector<std::array<double, 3>>*);
VELARIUM_IBM_INSTANTIATE(D3Q19, double)
VELARIUM_IBM_INSTANTIATE(D3Q19, float)
VELARIUM_IBM_INSTANTIATE(D3Q27, double)
VELARIUM_IBM_INSTANTIATE(D3Q27, float)
#undef VELARIUM_IBM_INSTANTIATE

}  // namespace velarium::ibm
