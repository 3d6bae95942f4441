#pragma once
// Unstructured surfaces for ParaView: the membrane (triangles or quads),
// cables (2-node lines) or immersed-boundary markers (1-node points). Each
// output time is one HDF5 file ("points" [N][3], "cells" [M][k] of global
// point indices, point and cell data) plus an .xmf; NAME.xmf collects the
// times. Collective: a replicated mesh is passed whole on rank 0 and empty
// on the others; a distributed one in parts, ordered by rank, with cell
// indices already global.
#include "io/hdf5/surface_frame.hpp"
#include "io/hdf5/xdmf_time_series.hpp"

#include <mpi.h>

#include <cstdint>
#include <filesystem>
#include <string>

namespace velarium::io {

class SurfaceWriter {
 public:
  SurfaceWriter(std::filesystem::path folder, std::string name, MPI_Comm comm);
  SurfaceFrame frame(std::int64_t step, double time, const SurfaceMesh& mesh);
  void resume(double lastTime);
  std::filesystem::path seriesPath() const { return series_.file(); }

 private:
  friend class SurfaceFrame;
  std::filesystem::path folder_;
  std::string name_;
  MPI_Comm comm_;
  int rank_ = 0;
  XdmfTimeSeries series_;
};

}  // namespace velarium::io
