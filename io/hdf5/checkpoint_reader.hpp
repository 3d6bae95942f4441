#pragma once
// Reads a CheckpointWriter file back; collective open, independent reads.
#include "io/hdf5/h5_file.hpp"

#include <cstdint>
#include <filesystem>
#include <span>
#include <string>
#include <vector>

namespace velarium::io {

class CheckpointReader {
 public:
  // Throws InputError when the file is missing or not a velarium checkpoint,
  // since it is named by the user (--restart).
  CheckpointReader(const std::filesystem::path& file, MPI_Comm comm);

  std::int64_t step() const { return step_; }
  double time() const { return time_; }
  const std::string& caseYaml() const { return caseYaml_; }
  // All block ids in the file.
  const std::vector<std::int64_t>& blockIds() const { return ids_; }

  // The rows of the given blocks, in the order given (any distribution);
  // throws std::runtime_error if one is not in the file.
  template <class T>
  std::vector<T> blocks(const std::string& name, std::span<const std::int64_t> ids) const;
  template <class T>
  std::vector<T> replicated(const std::string& name) const;

 private:
  H5File file_;
  std::int64_t step_ = 0;
  double time_ = 0;
  std::string caseYaml_;
  std::vector<std::int64_t> ids_;
};

}  // namespace velarium::io
