#pragma once
// Sums over the kernel supports of points, across ranks, that come out
// bitwise identical for any number of ranks.
//
// Why: a plain per-rank partial sum followed by MPI_Allreduce adds the same
// numbers in a different order on 1 and on 2 ranks, so results drift apart
// at round-off and a 1-vs-2-rank test cannot ask for equality. Here every
// entry of the reduced buffer has at most one non-zero contributor: a point
// whose support lies on one rank is summed there over its slots in a fixed
// order (the other ranks add exact zeros); a split point sends every slot
// separately and each rank sums the slots afterwards in the same fixed
// order. x + 0 = x exactly, so MPI's reduction order cannot matter, and the
// slot order is the same as on one rank. The price is `slots` values instead
// of one for the few points on a rank boundary.
#include "ibm/support.hpp"

#include <mpi.h>

#include <vector>

namespace velarium::ibm {

// value(cell, weight, out) writes C <= 8 numbers for one local fluid slot.
// Fills `result` with C sums per point (zeros for a point with no fluid
// cell); `buf` is scratch, passed in so its memory is reused.
template <class Value>
void reduceSupports(const Support& s, int C, MPI_Comm comm, int rank, std::vector<double>& buf,
                    std::vector<double>& result, Value&& value) {
  const int np = s.points();
  const int S = s.slots;
  buf.assign(s.units * C, 0.0);
  double tmp[8];
  for (int p = 0; p < np; ++p) {
    const std::size_t base = std::size_t(p) * S;
    double* out = buf.data() + s.offset[p] * C;
    if (s.split[p]) {
      for (int k = 0; k < S; ++k)
        if (s.cell[base + k] >= 0) value(s.cell[base + k], s.weight[base + k], out + std::size_t(k) * C);
    } else if (s.owner[p] == rank) {
      for (int k = 0; k < S; ++k)
        if (s.cell[base + k] >= 0) {
          value(s.cell[base + k], s.weight[base + k], tmp);
          for (int c = 0; c < C; ++c) out[c] += tmp[c];
        }
    }
  }
  int ranks = 1;
  MPI_Comm_size(comm, &ranks);
  if (ranks > 1) MPI_Allreduce(MPI_IN_PLACE, buf.data(), int(buf.size()), MPI_DOUBLE, MPI_SUM, comm);
  result.assign(std::size_t(np) * C, 0.0);
  for (int p = 0; p < np; ++p) {
    const double* in = buf.data() + s.offset[p] * C;
    double* out = result.data() + std::size_t(p) * C;
    if (s.split[p]) {
      for (int k = 0; k < S; ++k)
        for (int c = 0; c < C; ++c) out[c] += in[std::size_t(k) * C + c];
    } else {
      for (int c = 0; c < C; ++c) out[c] = in[c];
    }
  }
}

}  // namespace velarium::ibm
