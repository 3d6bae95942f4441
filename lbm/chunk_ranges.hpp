#pragma once
// Where the entries of one SIMD chunk (kernel/stream_collide.hpp: W cells of
// an interior row, the last one of a row possibly shorter) start and end in
// a list of cells sorted by local block, then cell index. The passes that
// change a few cells in the even step (inlet layer, wall function, sponge)
// run on the chunk the kernel holds, just before it collides it
// (Fluid::StepHooks::beforeNaturalChunk), and find that chunk's cells here
// without a search; the chunks of one plane are consecutive, so a whole
// plane is one range as well.
#include "lbm/block.hpp"
#include "lbm/block_shape.hpp"

#include <cstddef>
#include <cstdint>
#include <functional>
#include <stdexcept>
#include <vector>

namespace velarium::lbm {

// Lanes of the kernel's vector path: one 64-byte line of populations.
template <class Real>
constexpr int simdLanes() {
  return 64 / int(sizeof(Real));
}

// A pass run on a chunk of one block just before the kernel collides it (even
// steps): (local block, chunk, f[i * W + lane] in natural slots, cells in
// the chunk).
template <class Real>
using ChunkPass = std::function<void(int, std::size_t, Real*, int)>;

// The chunk layout of a block: chunk ((z - 1) n + y - 1) * perRow + (x - 1) / W.
struct ChunkLayout {
  int n = 0, lanes = 1, perRow = 0;
  ChunkLayout() = default;
  ChunkLayout(const BlockShape& s, int w) : n(s.n), lanes(w), perRow((s.n + w - 1) / w), rowStride(s.rowStride),
                                            planeStride(s.planeStride) {}
  std::size_t perBlock() const { return std::size_t(n) * std::size_t(n) * std::size_t(perRow); }
  std::size_t firstOfPlane(int z) const { return std::size_t(z - 1) * std::size_t(n) * std::size_t(perRow); }
  std::size_t chunkOf(std::ptrdiff_t idx) const {
    const std::ptrdiff_t local = idx - BlockShape::kLead;
    const int z = int(local / planeStride), y = int(local % planeStride / rowStride), x = int(local % rowStride);
    return (std::size_t(z - 1) * std::size_t(n) + std::size_t(y - 1)) * std::size_t(perRow) + std::size_t((x - 1) / lanes);
  }
  int laneOf(std::ptrdiff_t idx) const { return int((idx - BlockShape::kLead) % rowStride - 1) % lanes; }
  // Cell index of a chunk's first lane.
  std::ptrdiff_t firstCell(const BlockShape& s, std::size_t chunk) const {
    const std::size_t row = chunk / std::size_t(perRow);
    const int x = int(chunk % std::size_t(perRow)) * lanes + 1;
    return s.index(x, int(row % std::size_t(n)) + 1, int(row / std::size_t(n)) + 1);
  }
  // Cells of the chunk inside the row (lanes, or fewer at the row's end).
  int width(std::size_t chunk) const {
    const int x0 = int(chunk % std::size_t(perRow)) * lanes;
    return n - x0 < lanes ? n - x0 : lanes;
  }

 private:
  int rowStride = 0, planeStride = 0;
};

class ChunkRanges {
 public:
  ChunkRanges() = default;
  // blockOf(k), indexOf(k): local block and cell index of entry k < count,
  // sorted by block, then index (a set-up walk in forEachFluidCell order is).
  template <class BlockOf, class IndexOf>
  ChunkRanges(const ChunkLayout& layout, std::size_t blocks, std::size_t count, BlockOf&& blockOf,
              IndexOf&& indexOf)
      : perBlock_(layout.perBlock()) {
    if (count == 0) return;
    if (count > UINT32_MAX) throw std::length_error("ChunkRanges: more than 2^32 entries");
    start_.assign(blocks * perBlock_ + 1, 0);
    std::size_t last = 0;
    for (std::size_t k = 0; k < count; ++k) {
      const std::size_t key = std::size_t(blockOf(k)) * perBlock_ + layout.chunkOf(indexOf(k));
      if (key < last) throw std::logic_error("ChunkRanges: entries not sorted by block and cell");
      last = key;
      ++start_[key + 1];
    }
    for (std::size_t p = 1; p < start_.size(); ++p) start_[p] += start_[p - 1];
  }

  // Entries [begin, end) lie in chunk `chunk` of local block lb (or, with
  // chunk = layout.firstOfPlane(z), from plane z on).
  std::size_t begin(int lb, std::size_t chunk) const { return at(std::size_t(lb) * perBlock_ + chunk); }
  std::size_t end(int lb, std::size_t chunk) const { return at(std::size_t(lb) * perBlock_ + chunk + 1); }

 private:
  std::size_t at(std::size_t key) const { return start_.empty() ? 0 : std::size_t(start_[key]); }
  std::size_t perBlock_ = 0;
  std::vector<std::uint32_t> start_;
};

// Runs pass(f, cells) on a copy of one chunk of a block whose populations
// sit in their natural slots, then writes it back: a chunk pass applied
// outside the step (between steps, as a reference, or on the scalar path).
template <int Q, class Real, class Pass>
void onChunkInMemory(Block<Real>& b, const BlockShape& s, const ChunkLayout& layout, std::size_t chunk, Pass&& pass) {
  constexpr int W = simdLanes<Real>();
  const std::ptrdiff_t first = layout.firstCell(s, chunk);
  const int width = layout.width(chunk);
  alignas(64) Real f[Q][W] = {};
  for (int i = 0; i < Q; ++i)
    for (int w = 0; w < width; ++w) f[i][w] = b.pop(i, s.cells)[first + w];
  pass(&f[0][0], width);
  for (int i = 0; i < Q; ++i)
    for (int w = 0; w < width; ++w) b.pop(i, s.cells)[first + w] = f[i][w];
}

// pass(chunk, f) on a copy of each chunk of plane z of local block lb that
// holds entries of `ranges` (onChunkInMemory): a layer's plane between steps.
template <int Q, class Real, class Pass>
void onPlaneChunksInMemory(Block<Real>& b, const BlockShape& s, const ChunkLayout& layout, const ChunkRanges& ranges,
                           int lb, int z, Pass&& pass) {
  for (std::size_t c = layout.firstOfPlane(z); c < layout.firstOfPlane(z + 1); ++c)
    if (ranges.begin(lb, c) != ranges.end(lb, c))
      onChunkInMemory<Q>(b, s, layout, c, [&](Real* f, int) { pass(c, f); });
}

}  // namespace velarium::lbm
