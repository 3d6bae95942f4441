#pragma once
// What the field writer needs to know about this rank's share of the fluid:
// equal cubic blocks of n^3 cells, each placed by its minimum corner.
#include <array>
#include <vector>

namespace velarium::io {

struct BlockLayout {
  int cells = 0;    // n, cells along each block edge
  double dx = 0;    // cell edge length, m
  std::vector<std::array<double, 3>> origins;  // this rank's blocks: minimum corner (x, y, z), m
};

}  // namespace velarium::io
