// The SIMD chunk layout (ChunkLayout) maps every interior cell of a block to
// one chunk and lane and back, with short chunks at the ends of rows whose
// length is not a multiple of the lanes; ChunkRanges finds exactly the
// entries of a chunk, and of a plane as a run of chunks.
#include "lbm/chunk_ranges.hpp"

#include <gtest/gtest.h>

#include <set>
#include <vector>

using namespace velarium::lbm;

TEST(ChunkLayout, EveryCellHasOneChunkAndLaneAndComesBack) {
  for (int n : {4, 8, 12, 16, 32}) {
    for (int lanes : {8, 16}) {
      const BlockShape s(n);
      const ChunkLayout layout(s, lanes);
      std::vector<int> seen(layout.perBlock() * std::size_t(lanes), 0);
      for (int z = 1; z <= n; ++z)
        for (int y = 1; y <= n; ++y)
          for (int x = 1; x <= n; ++x) {
            const auto idx = s.index(x, y, z);
            const std::size_t c = layout.chunkOf(idx);
            const int lane = layout.laneOf(idx);
            ASSERT_LT(c, layout.perBlock());
            ASSERT_LT(lane, layout.width(c)) << "n " << n << " lanes " << lanes << " x " << x;
            EXPECT_EQ(layout.firstCell(s, c) + lane, idx);
            ++seen[c * std::size_t(lanes) + std::size_t(lane)];
          }
      std::size_t cells = 0;
      for (std::size_t c = 0; c < layout.perBlock(); ++c)
        for (int l = 0; l < layout.width(c); ++l) {
          EXPECT_EQ(seen[c * std::size_t(lanes) + std::size_t(l)], 1);
          ++cells;
        }
      EXPECT_EQ(cells, std::size_t(n) * n * n);
      // The chunks of plane z are [firstOfPlane(z), firstOfPlane(z + 1)).
      EXPECT_EQ(layout.chunkOf(s.index(1, 1, 2)), layout.firstOfPlane(2));
      EXPECT_EQ(layout.chunkOf(s.index(n, n, 1)), layout.firstOfPlane(2) - 1);
    }
  }
}

TEST(ChunkRanges, FindTheEntriesOfEachChunkAndPlane) {
  const BlockShape s(12);
  const ChunkLayout layout(s, 8);  // rows of 12: a chunk of 8 and one of 4
  struct Entry {
    int block;
    std::ptrdiff_t index;
  };
  std::vector<Entry> entries;
  for (int b = 0; b < 2; ++b)
    for (int z = 1; z <= 12; z += 5)
      for (int y = 1; y <= 12; y += 3)
        for (int x : {1, 7, 9, 12}) entries.push_back({b, s.index(x, y, z)});
  const ChunkRanges ranges(layout, 2, entries.size(), [&](std::size_t k) { return entries[k].block; },
                           [&](std::size_t k) { return entries[k].index; });
  std::set<std::size_t> found;
  for (int b = 0; b < 2; ++b)
    for (std::size_t c = 0; c < layout.perBlock(); ++c)
      for (std::size_t k = ranges.begin(b, c); k < ranges.end(b, c); ++k) {
        EXPECT_EQ(entries[k].block, b);
        EXPECT_EQ(layout.chunkOf(entries[k].index), c);
        found.insert(k);
      }
  EXPECT_EQ(found.size(), entries.size());
  // Plane 6 of block 1: 4 rows of 4 entries.
  EXPECT_EQ(ranges.end(1, layout.firstOfPlane(7) - 1) - ranges.begin(1, layout.firstOfPlane(6)), 16u);
  // Entries out of order are refused.
  std::swap(entries[0], entries[5]);
  EXPECT_THROW(ChunkRanges(layout, 2, entries.size(), [&](std::size_t k) { return entries[k].block; },
                           [&](std::size_t k) { return entries[k].index; }),
               std::logic_error);
}
