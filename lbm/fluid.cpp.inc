#include "lbm/fluid.hpp"

#include "lbm/kernel/boundary_links.hpp"
#include "lbm/kernel/stream_collide.hpp"
#include "lbm/lattice.hpp"

#include <omp.h>

#include <algorithm>
#include <stdexcept>
#include <tuple>

namespace velarium::lbm {

template <class L, class Real>
Fluid<L, Real>::Fluid(const Domain& domain, const CollisionParams& collision, Geometry geometry)
    : domain_(domain), shape_(domain.spec().blockSize), collision_(collision), geometry_(std::move(geometry)) {
  if (!geometry_.cellType) throw std::invalid_argument("Fluid needs a cell-type function");
  localIndex_.assign(domain.allBlocks().size(), -1);
  const int n = shape_.n;
  const auto global = domain.cells();
  for (int gid : domain.localBlocks()) {
    const auto& info = domain.block(gid);
    localIndex_[gid] = int(blocks_.size());
    Block<Real> b;
    b.globalId = gid;
    b.coord = info.coord;
    b.f = AlignedBuffer<Real>(std::size_t(L::Q) * shape_.cells);
    b.type = AlignedBuffer<std::uint8_t>(shape_.cells);
    bool needsBoundary = false;
    for (int z = 0; z <= n + 1; ++z)
      for (int y = 0; y <= n + 1; ++y)
        for (int x = 0; x <= n + 1; ++x) {
          std::array<long, 3> c{long(info.coord[0]) * n + x - 1, long(info.coord[1]) * n + y - 1,
                                long(info.coord[2]) * n + z - 1};
          c = domain.wrap(c);
          CellType t = geometry_.cellType(c);
          // A ghost cell in an unallocated block is solid whatever the
          // geometry says: nothing would ever fill it.
          const bool inside = c[0] >= 0 && c[0] < global[0] && c[1] >= 0 && c[1] < global[1] && c[2] >= 0 &&
                              c[2] < global[2];
          if (inside && !shape_.interior(x, y, z)) {
            std::array<int, 3> dir{x == 0 ? -1 : x == n + 1 ? 1 : 0, y == 0 ? -1 : y == n + 1 ? 1 : 0,
                                   z == 0 ? -1 : z == n + 1 ? 1 : 0};
            if (!domain.neighbor(info.coord, dir) && t == CellType::Fluid) t = CellType::Wall;
          }
          if (!inside && t == CellType::Fluid) t = CellType::Wall;
          b.type[shape_.index(x, y, z)] = std::uint8_t(t);
          if (t == CellType::Velocity || t == CellType::Pressure) {
            needsBoundary = true;
            b.boundaryCells.push_back(shape_.index(x, y, z));
          }
        }
    if (needsBoundary) {
      b.boundary = AlignedBuffer<Real>(4 * shape_.cells);
      for (std::size_t i = 3 * shape_.cells; i < 4 * shape_.cells; ++i) b.boundary[i] = Real(1);
    }
    blocks_.push_back(std::move(b));
  }
  classifyRows();
  refreshBoundaries();
  exchange_ = std::make_unique<GhostExchange<L, Real>>(domain, shape_, localIndex_);
  exchange_->keepBoundarySlots(blocks_);
}

namespace {

// The plane's links from `first` on, one per link in cell order, become runs:
// links of the same direction and rule whose cells are consecutive along x.
// Within a plane the order of links barely matters: each link fills its own
// ghost slot, and redirects into its cell's own slots, where only at slip
// edges and corners can two links of one cell target the same slot (a
// mirror partner). The stable sort by direction keeps such pairs in their
// old order; pressure links keep their cell order, after the others.
inline void mergeEdgeLinkRuns(std::vector<EdgeLink>& links, std::size_t first) {
  auto key = [](const EdgeLink& l) {
    const bool pressure = CellType(l.type) == CellType::Pressure;
    return std::tuple(pressure, pressure ? 0 : int(l.dir), pressure ? 0 : int(l.type), pressure ? 0 : int(l.paired));
  };
  std::stable_sort(links.begin() + std::ptrdiff_t(first), links.end(),
                   [&](const EdgeLink& a, const EdgeLink& b) { return key(a) < key(b); });
  std::size_t out = first;
  for (std::size_t k = first; k < links.size(); ++k) {
    const EdgeLink& l = links[k];
    if (out > first) {
      EdgeLink& r = links[out - 1];
      if (CellType(l.type) != CellType::Pressure && key(r) == key(l) && l.cell == r.cell + r.length &&
          l.far == r.far + r.length && r.length < 0xffff) {
        ++r.length;
        continue;
      }
    }
    links[out++] = l;
  }
  links.resize(out);
}

}  // namespace

template <class L, class Real>
void Fluid<L, Real>::classifyRows() {
  const int n = shape_.n;
  // Each SIMD chunk of a row that holds fluid cells goes through the vector
  // path, with the links of its fluid cells to non-fluid ones as edge links
  // (a chunk cut by an obstacle stores only its fluid lanes); the rest of the
  // row (n not a multiple of the chunk) takes the scalar path with its rules.
  constexpr int W = simdLanes<Real>();
  const int chunks = n / W;
  for (auto& b : blocks_) {
    b.bulkChunk.assign(std::size_t(n) * n * chunks, 0);
    b.edgeLinks.clear();
    b.edgeLinkPlane.assign(std::size_t(n) + 1, 0);
    for (int z = 1; z <= n; ++z) {
      for (int y = 1; y <= n; ++y)
        for (int c = 0; c < chunks; ++c) {
          int fluid = 0;
          for (int x = c * W + 1; x <= c * W + W; ++x)
            fluid += CellType(b.type[shape_.index(x, y, z)]) == CellType::Fluid;
          b.bulkChunk[(std::size_t(z - 1) * n + (y - 1)) * chunks + c] = fluid == W ? 1 : fluid > 0 ? 2 : 0;
          for (int x = c * W + 1; x <= c * W + W; ++x) {
            const auto idx = shape_.index(x, y, z);
            if (CellType(b.type[idx]) != CellType::Fluid) continue;
            for (int i = 1; i < L::Q; ++i) {
              const auto far = idx + shape_.offset(L::c[i][0], L::c[i][1], L::c[i][2]);
              const std::uint8_t t = b.type[far];
              if (CellType(t) == CellType::Fluid) continue;
              std::uint8_t paired = 0;
              if (isSlip(t)) {
                const int o = L::opposite[i], kf = L::mirror[t & 7][o], kr = L::mirror[t & 7][i];
                const std::uint8_t tf = b.type[idx + shape_.offset(L::c[kf][0], L::c[kf][1], L::c[kf][2])];
                const std::uint8_t tr = b.type[idx - shape_.offset(L::c[kr][0], L::c[kr][1], L::c[kr][2])];
                if (tf == t) paired |= 1;
                if (tr == t) paired |= 2;
                if (CellType(tf) == CellType::Velocity) paired |= 4;
                if (CellType(tr) == CellType::Velocity) paired |= 8;
              }
              b.edgeLinks.push_back({idx, far, std::uint8_t(i), t, paired, 1});
            }
          }
        }
      mergeEdgeLinkRuns(b.edgeLinks, b.edgeLinkPlane[z - 1]);
      b.edgeLinkPlane[z] = b.edgeLinks.size();
    }
  }
}

template <class L, class Real>
void Fluid<L, Real>::refreshBoundaries() {
  if (!geometry_.boundaryValue) return;
  const int n = shape_.n;
  auto globalOf = [&](const Block<Real>& b, std::int64_t idx) {
    const auto [x, y, z] = shape_.coordinates(idx);
    return domain_.wrap(
        {long(b.coord[0]) * n + x - 1, long(b.coord[1]) * n + y - 1, long(b.coord[2]) * n + z - 1});
  };
  // All boundary cells at the first call; then, with steady pressure, the
  // others only (a list and sampler of their own).
  const int all = listed_ < 0 || !geometry_.steadyPressure ? 1 : 0;
  if (listed_ != all) {
    refreshed_.clear();
    for (std::size_t lb = 0; lb < blocks_.size(); ++lb)
      for (auto idx : blocks_[lb].boundaryCells)
        if (all || CellType(blocks_[lb].type[idx]) != CellType::Pressure) refreshed_.emplace_back(std::uint32_t(lb), idx);
    sampler_ = {};
    listed_ = all;
  }
  if (geometry_.prepareBoundary) {
    if (!sampler_) {
      std::vector<std::array<long, 3>> list;
      list.reserve(refreshed_.size());
      for (const auto& [lb, idx] : refreshed_) list.push_back(globalOf(blocks_[lb], idx));
      sampler_ = geometry_.prepareBoundary(list);
      sampled_.assign(4 * list.size(), 0.0);
    }
    const std::size_t count = refreshed_.size();
    sampler_(time_, sampled_.data(), sampled_.data() + 3 * count);
    for (std::size_t k = 0; k < count; ++k) {
      const auto [lb, idx] = refreshed_[k];
      BoundaryView<Real> bv(blocks_[lb], shape_.cells);
      bv.ux[idx] = Real(sampled_[k]);
      bv.uy[idx] = Real(sampled_[count + k]);
      bv.uz[idx] = Real(sampled_[2 * count + k]);
      bv.rho[idx] = Real(sampled_[3 * count + k]);
    }
  } else {
    for (const auto& [lb, idx] : refreshed_) {
      std::array<double, 3> u{0, 0, 0};
      double rho = 1;
      geometry_.boundaryValue(globalOf(blocks_[lb], idx), time_, u, rho);
      BoundaryView<Real> bv(blocks_[lb], shape_.cells);
      bv.ux[idx] = Real(u[0]);
      bv.uy[idx] = Real(u[1]);
      bv.uz[idx] = Real(u[2]);
      bv.rho[idx] = Real(rho);
    }
  }
}

template <class L, class Real>
void Fluid<L, Real>::initialize(
    const std::function<void(const std::array<long, 3>&, double&, std::array<double, 3>&)>& init) {
  if (!natural()) throw std::logic_error("Fluid::initialize needs an even time step");
  const int n = shape_.n;
  for (auto& b : blocks_)
    for (int z = 1; z <= n; ++z)
      for (int y = 1; y <= n; ++y)
        for (int x = 1; x <= n; ++x) {
          const auto idx = shape_.index(x, y, z);
          double rho = 1;
          std::array<double, 3> u{0, 0, 0};
          if (CellType(b.type[idx]) == CellType::Fluid)
            init({long(b.coord[0]) * n + x - 1, long(b.coord[1]) * n + y - 1, long(b.coord[2]) * n + z - 1}, rho, u);
          const double usq = u[0] * u[0] + u[1] * u[1] + u[2] * u[2];
          for (int i = 0; i < L::Q; ++i) {
            const double cu = L::c[i][0] * u[0] + L::c[i][1] * u[1] + L::c[i][2] * u[2];
            b.pop(i, shape_.cells)[idx] = Real(L::w[i] * (rho - 1 + rho * (3 * cu + 4.5 * cu * cu - 1.5 * usq)));
          }
          if (!b.boundary.empty()) {
            BoundaryView<Real> bv(b, shape_.cells);
            bv.ux[idx] = Real(u[0]);
            bv.uy[idx] = Real(u[1]);
            bv.uz[idx] = Real(u[2]);
          }
        }
}

namespace {

template <class L, class Real, CollisionModel M, bool LES, bool Forced>
void planeFor(Block<Real>& b, const BlockShape& s, const KernelConstants<Real>& k, int z, bool odd,
              const ChunkPass<Real>* chunkPass, int lb) {
  if (odd) {
    // The plane's edge links around its own kernel, while its populations
    // are in cache (each link's slots belong to that link alone).
    const std::size_t first = b.edgeLinkPlane[z - 1], last = b.edgeLinkPlane[z];
    fillEdgeLinks<L, Real>(b, s, first, last);
    updatePlane<L, Real, M, LES, Forced, true>(b, s, k, z);
    redirectEdgeLinks<L, Real>(b, s, first, last);
  } else {
    updatePlane<L, Real, M, LES, Forced, false>(b, s, k, z, chunkPass, lb);
  }
}

template <class L, class Real, CollisionModel M>
void planeForModel(Block<Real>& b, const BlockShape& s, const KernelConstants<Real>& k, int z, bool odd, bool les,
                   const ChunkPass<Real>* chunkPass, int lb) {
  const bool forced = !b.force.empty();
  if (les) {
    if (forced) planeFor<L, Real, M, true, true>(b, s, k, z, odd, chunkPass, lb);
    else planeFor<L, Real, M, true, false>(b, s, k, z, odd, chunkPass, lb);
  } else {
    if (forced) planeFor<L, Real, M, false, true>(b, s, k, z, odd, chunkPass, lb);
    else planeFor<L, Real, M, false, false>(b, s, k, z, odd, chunkPass, lb);
  }
}

}  // namespace

template <class L, class Real>
void Fluid<L, Real>::hookChunk(int localBlock, std::size_t chunk) {
  auto& flags = blocks_[std::size_t(localBlock)].hookedChunk;
  if (flags.empty()) flags.assign(chunkLayout().perBlock(), 0);
  flags.at(chunk) = 1;
}

template <class L, class Real>
void Fluid<L, Real>::runKernels(bool odd, const StepHooks& hooks) {
  const PlaneHook* beforeNatural = !odd && hooks.beforeNaturalPlane ? &hooks.beforeNaturalPlane : nullptr;
  const PlaneHook* beforePlane = hooks.beforePlane ? &hooks.beforePlane : nullptr;
  const ChunkHook* beforeChunk = !odd && hooks.beforeNaturalChunk ? &hooks.beforeNaturalChunk : nullptr;
  const SweptHook* afterSwept = hooks.afterSwept ? &hooks.afterSwept : nullptr;
  const KernelConstants<Real> k(collision_);
  const int n = shape_.n;
  const long work = long(blocks_.size()) * n;
  const CollisionModel model = collision_.model;
  const bool les = collision_.les;
  // Each thread sweeps one contiguous share of the (block, plane) items in
  // order (as a static schedule would), so it knows which neighbour planes
  // of a plane it has swept itself.
#pragma omp parallel
  {
    const long threads = omp_get_num_threads(), t = omp_get_thread_num();
    const long lo = work * t / threads, hi = work * (t + 1) / threads;
    for (long item = lo; item < hi; ++item) {
      const int lb = int(item / n);
      Block<Real>& b = blocks_[std::size_t(lb)];
      const int z = int(item % n) + 1;
      if (beforeNatural) (*beforeNatural)(lb, z);
      if (beforePlane) (*beforePlane)(lb, z);
      switch (model) {
        case CollisionModel::BGK:
          planeForModel<L, Real, CollisionModel::BGK>(b, shape_, k, z, odd, les, beforeChunk, lb);
          break;
        case CollisionModel::TRT:
          planeForModel<L, Real, CollisionModel::TRT>(b, shape_, k, z, odd, les, beforeChunk, lb);
          break;
        case CollisionModel::Regularized:
        case CollisionModel::RecursiveRegularized:
          if (k.recursive)
            planeForModel<L, Real, CollisionModel::RecursiveRegularized>(b, shape_, k, z, odd, les, beforeChunk, lb);
          else
            planeForModel<L, Real, CollisionModel::Regularized>(b, shape_, k, z, odd, les, beforeChunk, lb);
          break;
      }
      // Planes z - 2, z - 1 and z of this block are swept by this thread.
      if (afterSwept && z >= 3 && item - 2 >= lo) (*afterSwept)(lb, z - 1);
    }
  }
}

template <class L, class Real>
void Fluid<L, Real>::step(const StepHooks& hooks) {
  const bool odd = time_ % 2 == 1;
  if (geometry_.timeDependent) refreshBoundaries();
  runKernels(odd, hooks);
  if (odd) exchange_->push(blocks_);
  else exchange_->pull(blocks_);
  ++time_;
}

template <class L, class Real>
Macroscopic Fluid<L, Real>::macroscopic(int localBlock) const {
  const Block<Real>& b = blocks_[localBlock];
  const int n = shape_.n;
  Macroscopic m;
  const std::size_t N = std::size_t(n) * n * n;
  m.rho.assign(N, 1.0);
  m.ux.assign(N, 0.0);
  m.uy.assign(N, 0.0);
  m.uz.assign(N, 0.0);
  BoundaryView<Real> bv(const_cast<Block<Real>&>(b), shape_.cells);
  const Real* F = b.force.empty() ? nullptr : b.force.data();
  const bool oddNext = !natural();
  std::size_t k = 0;
  for (int z = 1; z <= n; ++z)
    for (int y = 1; y <= n; ++y)
      for (int x = 1; x <= n; ++x, ++k) {
        const auto idx = shape_.index(x, y, z);
        if (CellType(b.type[idx]) != CellType::Fluid) continue;
        Real f[L::Q];
        if (oddNext) loadCell<L, Real, true>(b, shape_, idx, f, bv);
        else loadCell<L, Real, false>(b, shape_, idx, f, bv);
        double rho = 1, jx = 0, jy = 0, jz = 0;
        for (int i = 0; i < L::Q; ++i) {
          rho += f[i];
          jx += L::c[i][0] * double(f[i]);
          jy += L::c[i][1] * double(f[i]);
          jz += L::c[i][2] * double(f[i]);
        }
        if (F) {
          jx += 0.5 * F[idx];
          jy += 0.5 * F[shape_.cells + idx];
          jz += 0.5 * F[2 * shape_.cells + idx];
        }
        m.rho[k] = rho;
        m.ux[k] = jx / rho;
        m.uy[k] = jy / rho;
        m.uz[k] = jz / rho;
      }
  return m;
}

template <class L, class Real>
Real* Fluid<L, Real>::force(int localBlock) {
  auto& b = blocks_[localBlock];
  if (b.force.empty()) b.force = AlignedBuffer<Real>(3 * shape_.cells);
  return b.force.data();
}

template <class L, class Real>
Real* Fluid<L, Real>::lesScale(int localBlock) {
  auto& b = blocks_[localBlock];
  if (b.lesScale.empty()) {
    b.lesScale = AlignedBuffer<Real>(shape_.cells);
    std::fill(b.lesScale.data(), b.lesScale.data() + shape_.cells, Real(1));
  }
  return b.lesScale.data();
}

template <class L, class Real>
void Fluid<L, Real>::clearForces() {
  for (auto& b : blocks_)
    if (!b.force.empty()) std::fill(b.force.data(), b.force.data() + b.force.size(), Real(0));
}

template <class L, class Real>
std::array<double, 4> Fluid<L, Real>::totals() const {
  std::array<double, 4> t{0, 0, 0, 0};
  for (std::size_t lb = 0; lb < blocks_.size(); ++lb) {
    const auto m = macroscopic(int(lb));
    const Block<Real>& b = blocks_[lb];
    const int n = shape_.n;
    std::size_t k = 0;
    for (int z = 1; z <= n; ++z)
      for (int y = 1; y <= n; ++y)
        for (int x = 1; x <= n; ++x, ++k)
          if (CellType(b.type[shape_.index(x, y, z)]) == CellType::Fluid) {
            t[0] += m.rho[k];
            t[1] += m.rho[k] * m.ux[k];
            t[2] += m.rho[k] * m.uy[k];
            t[3] += m.rho[k] * m.uz[k];
          }
  }
  std::array<double, 4> g{};
  MPI_Allreduce(t.data(), g.data(), 4, MPI_DOUBLE, MPI_SUM, domain_.comm());
  return g;
}

}  // namespace velarium::lbm
