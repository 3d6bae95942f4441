#pragma once
// A surface as the writer takes it: views of the caller's arrays, no copy.
#include <cstdint>
#include <span>

namespace velarium::io {

struct SurfaceMesh {
  std::span<const double> points;       // x y z per point, m
  std::span<const std::int64_t> cells;  // pointsPerCell global point indices per cell
  int pointsPerCell = 3;                // 1 point markers, 2 lines, 3 triangles, 4 quads
};

}  // namespace velarium::io
