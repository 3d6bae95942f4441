#pragma once
// Index arithmetic of one cubic block of n^3 cells with one ghost layer.
// x is innermost (contiguous), so a row in x is one SIMD stream. Rows are
// padded to a multiple of 8 and shifted by kLead so the first interior cell
// (x = 1) of every row starts a 64-byte line in double.
#include <array>
#include <cstddef>
#include <cstdint>

namespace velarium::lbm {

struct BlockShape {
  static constexpr int kLead = 7;
  int n = 0;            // interior cells per edge
  int rowStride = 0;    // >= n + 2, multiple of 8
  int planeStride = 0;  // rowStride * (n + 2)
  std::size_t cells = 0;  // allocated cells including ghosts and padding

  BlockShape() = default;
  explicit BlockShape(int edge)
      : n(edge),
        rowStride((edge + 2 + kLead + 7) / 8 * 8),
        planeStride(rowStride * (edge + 2)),
        cells(std::size_t(planeStride) * std::size_t(edge + 2) + 8) {}

  // Local coordinates run 0..n+1; 1..n is the interior.
  std::ptrdiff_t index(int x, int y, int z) const {
    return std::ptrdiff_t(z) * planeStride + std::ptrdiff_t(y) * rowStride + x + kLead;
  }
  // The inverse of index(): local (x, y, z) of a cell index.
  std::array<int, 3> coordinates(std::ptrdiff_t idx) const {
    const std::ptrdiff_t r = idx - kLead;
    return {int(r % rowStride), int(r % planeStride / rowStride), int(r / planeStride)};
  }
  std::ptrdiff_t offset(int cx, int cy, int cz) const {
    return std::ptrdiff_t(cz) * planeStride + std::ptrdiff_t(cy) * rowStride + cx;
  }
  bool interior(int x, int y, int z) const {
    return x >= 1 && x <= n && y >= 1 && y <= n && z >= 1 && z <= n;
  }
};

}  // namespace velarium::lbm
