#include "io/hdf5/block_field_writer.hpp"

#include <cstdio>

namespace velarium::io {

namespace {

std::string frameStem(const std::string& name, std::int64_t step) {
  char buffer[32];
  std::snprintf(buffer, sizeof buffer, "_%08lld", static_cast<long long>(step));
  return name + buffer;
}

}  // namespace

BlockFieldWriter::BlockFieldWriter(std::filesystem::path folder, std::string name, MPI_Comm comm)
    : folder_(std::move(folder)), name_(std::move(name)), comm_(comm), series_(folder_ / (name_ + ".xmf"), name_) {
  MPI_Comm_rank(comm_, &rank_);
}

BlockFieldFrame BlockFieldWriter::frame(std::int64_t step, double time, const BlockLayout& layout) {
  return BlockFieldFrame(*this, frameStem(name_, step), step, time, layout);
}

void BlockFieldWriter::resume(double lastTime) {
  if (rank_ == 0) series_.resume(lastTime);
}

}  // namespace velarium::io
