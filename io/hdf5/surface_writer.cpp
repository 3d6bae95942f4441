#include "io/hdf5/surface_writer.hpp"

#include <cstdio>

namespace velarium::io {

SurfaceWriter::SurfaceWriter(std::filesystem::path folder, std::string name, MPI_Comm comm)
    : folder_(std::move(folder)), name_(std::move(name)), comm_(comm), series_(folder_ / (name_ + ".xmf"), name_) {
  MPI_Comm_rank(comm_, &rank_);
}

SurfaceFrame SurfaceWriter::frame(std::int64_t step, double time, const SurfaceMesh& mesh) {
  char buffer[32];
  std::snprintf(buffer, sizeof buffer, "_%08lld", static_cast<long long>(step));
  return SurfaceFrame(*this, name_ + buffer, time, mesh);
}

void SurfaceWriter::resume(double lastTime) {
  if (rank_ == 0) series_.resume(lastTime);
}

}  // namespace velarium::io
