#pragma once
// The block forest: a box of equal cubic blocks, only those holding fluid are
// allocated, distributed over MPI ranks in contiguous pieces of a Morton
// (Z-order) curve so each rank's blocks are compact and neighbours mostly local.
#include <mpi.h>

#include <array>
#include <functional>
#include <optional>
#include <vector>

namespace velarium::lbm {

struct DomainSpec {
  std::array<int, 3> blocks{1, 1, 1};  // blocks per axis
  int blockSize = 32;                  // cells per block edge
  std::array<bool, 3> periodic{false, false, false};
};

struct BlockInfo {
  int globalId = -1;                 // position along the Morton curve among allocated blocks
  std::array<int, 3> coord{0, 0, 0};  // block coordinates
  int rank = 0;
};

class Domain {
 public:
  // blockHasFluid decides which blocks are allocated (all when empty).
  Domain(const DomainSpec& spec, MPI_Comm comm,
         const std::function<bool(const std::array<int, 3>&)>& blockHasFluid = {});

  const DomainSpec& spec() const { return spec_; }
  MPI_Comm comm() const { return comm_; }
  int rank() const { return rank_; }
  int ranks() const { return ranks_; }
  std::array<long, 3> cells() const {
    return {long(spec_.blocks[0]) * spec_.blockSize, long(spec_.blocks[1]) * spec_.blockSize,
            long(spec_.blocks[2]) * spec_.blockSize};
  }
  long allocatedCells() const;

  const std::vector<BlockInfo>& allBlocks() const { return all_; }
  const std::vector<int>& localBlocks() const { return local_; }  // global ids owned here
  const BlockInfo& block(int globalId) const { return all_[globalId]; }

  // The allocated block next to `coord` in direction `dir` (each component in
  // -1..1), with periodic wrap; none at a non-periodic edge or unallocated block.
  std::optional<int> neighbor(const std::array<int, 3>& coord, const std::array<int, 3>& dir) const;
  // Global cell coordinate with periodic axes wrapped into the domain.
  std::array<long, 3> wrap(std::array<long, 3> cell) const;

 private:
  DomainSpec spec_;
  MPI_Comm comm_;
  int rank_ = 0, ranks_ = 1;
  std::vector<BlockInfo> all_;
  std::vector<int> local_;
  std::vector<int> idAt_;  // block coordinate (linear) -> global id or -1
};

}  // namespace velarium::lbm
