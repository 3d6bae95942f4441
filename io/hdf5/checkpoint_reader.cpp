#include "io/hdf5/checkpoint_reader.hpp"

#include "io/input_error.hpp"

#include <algorithm>
#include <numeric>
#include <stdexcept>
#include <unordered_map>

namespace velarium::io {

namespace {

H5File openCheckpoint(const std::filesystem::path& file, MPI_Comm comm) {
  std::error_code ec;
  if (!std::filesystem::is_regular_file(file, ec))
    throw InputError(file.string() + ": checkpoint not found (give DIR/checkpoint.h5 of an earlier run)");
  try {
    return H5File::open(file, comm);
  } catch (const std::runtime_error&) {
    throw InputError(file.string() + ": not a readable HDF5 file; was the run interrupted while writing it?");
  }
}

}  // namespace

CheckpointReader::CheckpointReader(const std::filesystem::path& file, MPI_Comm comm)
    : file_(openCheckpoint(file, comm)) {
  try {
    if (file_.stringAttribute("/", "format").rfind("velarium checkpoint", 0) != 0) throw std::runtime_error("");
  } catch (const std::runtime_error&) {
    throw InputError(file.string() + ": not a velarium checkpoint");
  }
  step_ = file_.integerAttribute("/", "step");
  time_ = file_.realAttribute("/", "time");
  const auto bytes = file_.readAll<std::uint8_t>("case");
  caseYaml_.assign(bytes.begin(), bytes.end());
  if (file_.exists("blocks/ids")) ids_ = file_.readAll<std::int64_t>("blocks/ids");
}

template <class T>
std::vector<T> CheckpointReader::blocks(const std::string& name, std::span<const std::int64_t> ids) const {
  std::unordered_map<std::int64_t, std::uint64_t> rowOf;
  for (std::uint64_t r = 0; r < ids_.size(); ++r) rowOf[ids_[r]] = r;
  std::vector<std::uint64_t> rows;
  for (auto id : ids) {
    const auto it = rowOf.find(id);
    if (it == rowOf.end())
      throw std::runtime_error(file_.path().string() + ": block " + std::to_string(id) + " is not in the checkpoint");
    rows.push_back(it->second);
  }
  return file_.readRows<T>("blocks/" + name, rows);
}

template <class T>
std::vector<T> CheckpointReader::replicated(const std::string& name) const {
  return file_.readAll<T>("replicated/" + name);
}

#define VELARIUM_CHECKPOINT(T)                                                                                \
  template std::vector<T> CheckpointReader::blocks<T>(const std::string&, std::span<const std::int64_t>) const; \
  template std::vector<T> CheckpointReader::replicated<T>(const std::string&) const;
VELARIUM_CHECKPOINT(double)
VELARIUM_CHECKPOINT(float)
VELARIUM_CHECKPOINT(std::uint8_t)
VELARIUM_CHECKPOINT(std::int64_t)
#undef VELARIUM_CHECKPOINT

}  // namespace velarium::io
