#pragma once
// A checkpoint: everything a run needs to continue bitwise identically, in
// one HDF5 file published atomically on close() (the last good checkpoint
// survives a crash while the next is written). Block data is stored with
// the blocks' global ids, so a restart may distribute blocks differently
// (another rank count); replicated state (the membrane) is stored once.
//
//   CheckpointWriter cp(dir / "checkpoint.h5", comm, step, time, config.toYaml());
//   cp.blockIds(ids);                                  // this rank's blocks
//   cp.blocks<double>("populations", f, {19, n, n, n});
//   cp.replicated<double>("membrane/displacement", u);
//   cp.close();
#include "io/hdf5/h5_file.hpp"

#include <cstdint>
#include <filesystem>
#include <span>
#include <string>
#include <vector>

namespace velarium::io {

class CheckpointWriter {
 public:
  CheckpointWriter(const std::filesystem::path& file, MPI_Comm comm, std::int64_t step, double time,
                   const std::string& caseYaml);

  // Global ids of this rank's blocks, in the order of the data to follow.
  void blockIds(std::span<const std::int64_t> ids);
  // [local blocks][rowShape...] in blockIds() order.
  template <class T>
  void blocks(const std::string& name, std::span<const T> data, const std::vector<std::uint64_t>& rowShape);
  // The same on every rank; stored once (from rank 0).
  template <class T>
  void replicated(const std::string& name, std::span<const T> data);
  void close();

 private:
  H5File file_;
  int rank_ = 0;
  std::uint64_t localBlocks_ = 0;
  bool haveIds_ = false;
};

}  // namespace velarium::io
