#pragma once
// Memory bandwidth measured in the same process and with the same threads as
// the kernel it bounds. The in-place sweep reads and writes Q arrays at the
// same addresses (no write-allocate), which is exactly the traffic of AA
// streaming; STREAM copy and triad are printed for reference only.
#include <cstddef>

namespace velarium::lbm {

struct BandwidthResult {
  double inPlaceGBs = 0;  // 2 * Q * N * sizeof(Real) bytes per sweep
  double copyGBs = 0;     // STREAM convention: 2 * N * 8 bytes
  double triadGBs = 0;    // STREAM convention: 3 * N * 8 bytes
};

// arrays: how many arrays the in-place sweep updates together (Q);
// elements: per array; realBytes: 4 or 8.
BandwidthResult measureBandwidth(int arrays, std::size_t elements, int realBytes, int repetitions = 10);

}  // namespace velarium::lbm
