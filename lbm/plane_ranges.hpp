#pragma once
// Where the entries of one (local block, interior plane z) start and end in
// a list of cells sorted by block, then plane. The passes that run inside
// the fluid step plane by plane (Fluid::step's plane hook: inlet layer,
// wall function, sponge) find the cells of the plane the kernel is about to
// sweep without a search.
#include "lbm/block_shape.hpp"

#include <cstddef>
#include <stdexcept>
#include <vector>

namespace velarium::lbm {

class PlaneRanges {
 public:
  PlaneRanges() = default;
  // blockOf(k), indexOf(k): local block and cell index of entry k < count;
  // the entries must be sorted by block, then plane (a set-up walk in
  // forEachFluidCell order is).
  template <class BlockOf, class IndexOf>
  PlaneRanges(const BlockShape& s, std::size_t blocks, std::size_t count, BlockOf&& blockOf, IndexOf&& indexOf)
      : n_(s.n), start_(blocks * std::size_t(s.n) + 1, 0) {
    std::size_t last = 0;
    for (std::size_t k = 0; k < count; ++k) {
      const std::size_t key = std::size_t(blockOf(k)) * std::size_t(n_) + std::size_t(plane(s, indexOf(k)) - 1);
      if (key < last) throw std::logic_error("PlaneRanges: entries not sorted by block and plane");
      last = key;
      ++start_[key + 1];
    }
    for (std::size_t p = 1; p < start_.size(); ++p) start_[p] += start_[p - 1];
  }

  // Entries [begin, end) lie in plane z (1..n) of local block lb.
  std::size_t begin(int lb, int z) const { return start_.empty() ? 0 : start_[std::size_t(lb) * n_ + z - 1]; }
  std::size_t end(int lb, int z) const { return start_.empty() ? 0 : start_[std::size_t(lb) * n_ + z]; }

  // The plane (local z, 0..n+1) of a cell index of the block.
  static int plane(const BlockShape& s, std::ptrdiff_t idx) {
    return int((idx - BlockShape::kLead) / s.planeStride);
  }

 private:
  int n_ = 0;
  std::vector<std::size_t> start_;
};

}  // namespace velarium::lbm
