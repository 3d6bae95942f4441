#include "lbm/ghost_exchange.hpp"

#include "lbm/cell_type.hpp"
#include "lbm/lattice.hpp"

#include <algorithm>
#include <tuple>

namespace velarium::lbm {

namespace {

std::vector<std::array<int, 3>> neighbourDirections() {
  std::vector<std::array<int, 3>> d;
  for (int z = -1; z <= 1; ++z)
    for (int y = -1; y <= 1; ++y)
      for (int x = -1; x <= 1; ++x)
        if (x || y || z) d.push_back({x, y, z});
  return d;
}

template <class L>
bool crosses(int j, const std::array<int, 3>& o) {
  for (int a = 0; a < 3; ++a)
    if (o[a] != 0 && L::c[j][a] != o[a]) return false;
  return true;
}

struct Box {
  std::array<int, 3> lo, hi;
  long volume() const {
    long v = 1;
    for (int a = 0; a < 3; ++a) v *= std::max(0, hi[a] - lo[a] + 1);
    return v;
  }
};

template <class L>
Box ghostBox(int n, const std::array<int, 3>& o, int j) {
  Box b;
  for (int a = 0; a < 3; ++a) {
    if (o[a] == 1) b.lo[a] = b.hi[a] = n + 1;
    else if (o[a] == -1) b.lo[a] = b.hi[a] = 0;
    else {
      b.lo[a] = std::max(1, 1 + L::c[j][a]);
      b.hi[a] = std::min(n, n + L::c[j][a]);
    }
  }
  return b;
}

}  // namespace

template <class L, class Real>
GhostExchange<L, Real>::GhostExchange(const Domain& domain, const BlockShape& shape,
                                      const std::vector<int>& localIndexOfGlobal)
    : domain_(domain), shape_(shape), dirs_(neighbourDirections()) {
  const int n = shape_.n;
  for (const auto& o : dirs_) {
    std::vector<Run> runs;
    std::size_t size = 0;
    for (int j = 0; j < L::Q; ++j) {
      if (!crosses<L>(j, o)) continue;
      const Box box = ghostBox<L>(n, o, j);
      const int len = box.hi[0] - box.lo[0] + 1;
      if (len <= 0) continue;
      const std::size_t popBase = std::size_t(j) * shape_.cells;
      for (int z = box.lo[2]; z <= box.hi[2]; ++z)
        for (int y = box.lo[1]; y <= box.hi[1]; ++y) {
          const auto g = shape_.index(box.lo[0], y, z);
          const auto l = shape_.index(box.lo[0] - o[0] * n, y - o[1] * n, z - o[2] * n);
          runs.push_back({popBase + std::size_t(g), popBase + std::size_t(l), len});
          size += std::size_t(len);
        }
    }
    runs_.push_back(std::move(runs));
    segmentSize_.push_back(size);
  }
  const int me = domain.rank();
  std::map<int, Peer> peers;
  // Each (B, o) pair with an allocated N is one link.
  std::vector<std::tuple<int, int, int>> remoteGhost, remoteLayer;  // (B gid, dir, N gid)
  for (const auto& info : domain.allBlocks()) {
    for (int d = 0; d < int(dirs_.size()); ++d) {
      auto nb = domain.neighbor(info.coord, dirs_[d]);
      if (!nb) continue;
      const auto& ninfo = domain.block(*nb);
      const bool bHere = info.rank == me, nHere = ninfo.rank == me;
      if (!bHere && !nHere) continue;
      Link link{bHere ? localIndexOfGlobal[info.globalId] : -1, nHere ? localIndexOfGlobal[*nb] : -1, d};
      if (bHere && nHere) local_.push_back(link);
      else if (bHere) peers[ninfo.rank].ghostHere.push_back(link);
      else peers[info.rank].layerHere.push_back(link);
    }
  }
  // allBlocks() is in global-id order and directions in a fixed order, so
  // both sides of a peer pair list their links identically.
  for (auto& [rank, p] : peers) {
    p.rank = rank;
    std::size_t g = 0, l = 0;
    for (const auto& k : p.ghostHere) g += segmentSize(k.dir);
    for (const auto& k : p.layerHere) l += segmentSize(k.dir);
    p.recvBuf.resize(std::max(g, l));
    p.sendBuf.resize(std::max(g, l));
    peers_.push_back(std::move(p));
  }
}

template <class L, class Real>
void GhostExchange<L, Real>::keepBoundarySlots(const std::vector<Block<Real>>& blocks) {
  const std::size_t cells = shape_.cells;
  keep_.assign(blocks.size(), std::vector<std::vector<std::uint8_t>>(dirs_.size()));
  for (std::size_t b = 0; b < blocks.size(); ++b)
    for (std::size_t d = 0; d < dirs_.size(); ++d) {
      std::vector<std::uint8_t> keep;
      bool any = false;
      for (const Run& r : runs_[d]) {
        const int j = int(r.layer / cells);
        const std::size_t cell = r.layer % cells;
        const auto source = std::ptrdiff_t(cell) - shape_.offset(L::c[j][0], L::c[j][1], L::c[j][2]);
        for (int x = 0; x < r.len; ++x) {
          const bool k = CellType(blocks[b].type[std::size_t(source + x)]) != CellType::Fluid;
          keep.push_back(std::uint8_t(k));
          any |= k;
        }
      }
      if (any) keep_[b][d] = std::move(keep);
    }
}

template <class L, class Real>
std::size_t GhostExchange<L, Real>::bytesPerExchange() const {
  std::size_t s = 0;
  for (const auto& k : local_) s += segmentSize(k.dir);
  for (const auto& p : peers_) {
    for (const auto& k : p.ghostHere) s += segmentSize(k.dir);
  }
  return s * sizeof(Real);
}

template <class L, class Real>
std::size_t GhostExchange<L, Real>::pack(const Block<Real>& b, int dir, bool ghostSide, Real* buf) const {
  const Real* f = b.f.data();
  std::size_t k = 0;
  for (const Run& r : runs_[dir]) {
    const Real* p = f + (ghostSide ? r.ghost : r.layer);
    for (int x = 0; x < r.len; ++x) buf[k + x] = p[x];
    k += std::size_t(r.len);
  }
  return k;
}

template <class L, class Real>
std::size_t GhostExchange<L, Real>::unpack(Block<Real>& b, int localBlock, int dir, bool ghostSide,
                                           const Real* buf) const {
  Real* f = b.f.data();
  const std::uint8_t* keep = nullptr;
  if (!ghostSide && !keep_.empty() && !keep_[localBlock][dir].empty()) keep = keep_[localBlock][dir].data();
  std::size_t k = 0;
  for (const Run& r : runs_[dir]) {
    Real* p = f + (ghostSide ? r.ghost : r.layer);
    if (keep) {
      for (int x = 0; x < r.len; ++x)
        if (!keep[k + x]) p[x] = buf[k + x];
    } else {
      for (int x = 0; x < r.len; ++x) p[x] = buf[k + x];
    }
    k += std::size_t(r.len);
  }
  return k;
}

template <class L, class Real>
void GhostExchange<L, Real>::run(std::vector<Block<Real>>& blocks, bool pull) {
  std::vector<MPI_Request> reqs;
  reqs.reserve(2 * peers_.size());
  const int tag = pull ? 41 : 42;
  const MPI_Datatype type = sizeof(Real) == 8 ? MPI_DOUBLE : MPI_FLOAT;
  for (auto& p : peers_) {
    const auto& incoming = pull ? p.ghostHere : p.layerHere;
    std::size_t len = 0;
    for (const auto& k : incoming) len += segmentSize(k.dir);
    reqs.emplace_back();
    MPI_Irecv(p.recvBuf.data(), int(len), type, p.rank, tag, domain_.comm(), &reqs.back());
  }
  for (auto& p : peers_) {
    const auto& outgoing = pull ? p.layerHere : p.ghostHere;
    std::size_t off = 0;
    for (const auto& k : outgoing) {
      if (pull) off += pack(blocks[k.layerBlock], k.dir, false, p.sendBuf.data() + off);
      else off += pack(blocks[k.ghostBlock], k.dir, true, p.sendBuf.data() + off);
    }
    reqs.emplace_back();
    MPI_Isend(p.sendBuf.data(), int(off), type, p.rank, tag, domain_.comm(), &reqs.back());
  }
  // Local links while messages travel.
  // Each (block, cell, slot) target is written by exactly one link, so the
  // links run in parallel; copies go run by run, with no buffer.
#pragma omp parallel for schedule(dynamic, 8)
  for (std::size_t i = 0; i < local_.size(); ++i) {
    const Link& k = local_[i];
    Real* ghost = blocks[k.ghostBlock].f.data();
    Real* layer = blocks[k.layerBlock].f.data();
    const std::uint8_t* keep = nullptr;
    if (!pull && !keep_.empty() && !keep_[k.layerBlock][k.dir].empty()) keep = keep_[k.layerBlock][k.dir].data();
    std::size_t e = 0;
    for (const Run& r : runs_[k.dir]) {
      Real* dst = pull ? ghost + r.ghost : layer + r.layer;
      const Real* src = pull ? layer + r.layer : ghost + r.ghost;
      if (keep) {
        for (int x = 0; x < r.len; ++x)
          if (!keep[e + x]) dst[x] = src[x];
      } else {
        for (int x = 0; x < r.len; ++x) dst[x] = src[x];
      }
      e += std::size_t(r.len);
    }
  }
  MPI_Waitall(int(reqs.size()), reqs.data(), MPI_STATUSES_IGNORE);
  for (auto& p : peers_) {
    const auto& incoming = pull ? p.ghostHere : p.layerHere;
    std::size_t off = 0;
    for (const auto& k : incoming) {
      if (pull) off += unpack(blocks[k.ghostBlock], k.ghostBlock, k.dir, true, p.recvBuf.data() + off);
      else off += unpack(blocks[k.layerBlock], k.layerBlock, k.dir, false, p.recvBuf.data() + off);
    }
  }
}

template class GhostExchange<D3Q19, double>;
template class GhostExchange<D3Q19, float>;
template class GhostExchange<D3Q27, double>;
template class GhostExchange<D3Q27, float>;

}  // namespace velarium::lbm
