#include "lbm/domain.hpp"

#include <algorithm>
#include <cstdint>
#include <stdexcept>

namespace velarium::lbm {

namespace {
std::uint64_t spreadBits(std::uint64_t v) {
  std::uint64_t r = 0;
  for (int b = 0; b < 21; ++b) r |= ((v >> b) & 1u) << (3 * b);
  return r;
}
std::uint64_t morton(const std::array<int, 3>& c) {
  return spreadBits(c[0]) | (spreadBits(c[1]) << 1) | (spreadBits(c[2]) << 2);
}
}  // namespace

Domain::Domain(const DomainSpec& spec, MPI_Comm comm,
               const std::function<bool(const std::array<int, 3>&)>& blockHasFluid)
    : spec_(spec), comm_(comm) {
  MPI_Comm_rank(comm, &rank_);
  MPI_Comm_size(comm, &ranks_);
  if (spec.blockSize < 2) throw std::invalid_argument("block size must be at least 2 cells");
  std::vector<BlockInfo> candidates;
  for (int z = 0; z < spec.blocks[2]; ++z)
    for (int y = 0; y < spec.blocks[1]; ++y)
      for (int x = 0; x < spec.blocks[0]; ++x) {
        std::array<int, 3> c{x, y, z};
        if (!blockHasFluid || blockHasFluid(c)) candidates.push_back(BlockInfo{-1, c, 0});
      }
  std::stable_sort(candidates.begin(), candidates.end(),
                   [](const BlockInfo& a, const BlockInfo& b) { return morton(a.coord) < morton(b.coord); });
  const int nb = int(candidates.size());
  idAt_.assign(std::size_t(spec.blocks[0]) * spec.blocks[1] * spec.blocks[2], -1);
  for (int id = 0; id < nb; ++id) {
    BlockInfo& b = candidates[id];
    b.globalId = id;
    // Contiguous, balanced pieces of the curve: rank r owns [r*nb/P, (r+1)*nb/P).
    b.rank = int((long(id) * ranks_) / std::max(nb, 1));
    idAt_[(std::size_t(b.coord[2]) * spec.blocks[1] + b.coord[1]) * spec.blocks[0] + b.coord[0]] = id;
    if (b.rank == rank_) local_.push_back(id);
  }
  all_ = std::move(candidates);
}

long Domain::allocatedCells() const {
  const long n = spec_.blockSize;
  return long(all_.size()) * n * n * n;
}

std::optional<int> Domain::neighbor(const std::array<int, 3>& coord, const std::array<int, 3>& dir) const {
  std::array<int, 3> c{};
  for (int a = 0; a < 3; ++a) {
    c[a] = coord[a] + dir[a];
    if (c[a] < 0 || c[a] >= spec_.blocks[a]) {
      if (!spec_.periodic[a]) return std::nullopt;
      c[a] = (c[a] + spec_.blocks[a]) % spec_.blocks[a];
    }
  }
  const int id = idAt_[(std::size_t(c[2]) * spec_.blocks[1] + c[1]) * spec_.blocks[0] + c[0]];
  if (id < 0) return std::nullopt;
  return id;
}

std::array<long, 3> Domain::wrap(std::array<long, 3> cell) const {
  const auto n = cells();
  for (int a = 0; a < 3; ++a)
    if (spec_.periodic[a]) cell[a] = ((cell[a] % n[a]) + n[a]) % n[a];
  return cell;
}

}  // namespace velarium::lbm
