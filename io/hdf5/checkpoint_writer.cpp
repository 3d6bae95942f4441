#include "io/hdf5/checkpoint_writer.hpp"

#include <stdexcept>

namespace velarium::io {

CheckpointWriter::CheckpointWriter(const std::filesystem::path& file, MPI_Comm comm, std::int64_t step, double time,
                                   const std::string& caseYaml)
    : file_(H5File::create(file, comm)) {
  MPI_Comm_rank(comm, &rank_);
  file_.setAttribute("/", "format", std::string("velarium checkpoint 1"));
  file_.setAttribute("/", "step", step);
  file_.setAttribute("/", "time", time);
  file_.createGroup("blocks");
  file_.createGroup("replicated");
  // The case as bytes: an attribute would be limited to 64 KiB.
  const std::span<const std::uint8_t> bytes(reinterpret_cast<const std::uint8_t*>(caseYaml.data()), caseYaml.size());
  file_.write<std::uint8_t>("case", rank_ == 0 ? bytes : std::span<const std::uint8_t>());
}

void CheckpointWriter::blockIds(std::span<const std::int64_t> ids) {
  file_.write<std::int64_t>("blocks/ids", ids);
  localBlocks_ = ids.size();
  haveIds_ = true;
}

template <class T>
void CheckpointWriter::blocks(const std::string& name, std::span<const T> data,
                              const std::vector<std::uint64_t>& rowShape) {
  if (!haveIds_) throw std::logic_error("checkpoint: blockIds() before blocks('" + name + "')");
  std::uint64_t row = 1;
  for (auto d : rowShape) row *= d;
  if (data.size() != localBlocks_ * row)
    throw std::invalid_argument("checkpoint: '" + name + "' has " + std::to_string(data.size()) + " values for " +
                                std::to_string(localBlocks_) + " blocks of " + std::to_string(row));
  file_.write<T>("blocks/" + name, data, rowShape);
}

template <class T>
void CheckpointWriter::replicated(const std::string& name, std::span<const T> data) {
  const std::string path = "replicated/" + name;
  const auto slash = path.rfind('/');
  if (slash > std::string("replicated").size()) {
    const std::string group = path.substr(0, slash);
    if (!file_.exists(group)) file_.createGroup(group);
  }
  file_.write<T>(path, rank_ == 0 ? data : std::span<const T>());
}

void CheckpointWriter::close() { file_.close(); }

#define VELARIUM_CHECKPOINT(T)                                                                                  \
  template void CheckpointWriter::blocks<T>(const std::string&, std::span<const T>, const std::vector<std::uint64_t>&); \
  template void CheckpointWriter::replicated<T>(const std::string&, std::span<const T>);
VELARIUM_CHECKPOINT(double)
VELARIUM_CHECKPOINT(float)
VELARIUM_CHECKPOINT(std::uint8_t)
VELARIUM_CHECKPOINT(std::int64_t)
#undef VELARIUM_CHECKPOINT

}  // namespace velarium::io
