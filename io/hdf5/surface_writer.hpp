#pragma once
// Unstructured surfaces for ParaView: the membrane (triangles or quads),
// cables (2-node lines) or immersed-boundary markers (1-node points). Each
// output time is one HDF5 file ("points" [N][3], "cells" [M][k] of global
// point indices, point and cell data) plus an .xmf; NAME.xmf collects the
// times. Collective: a replicated mesh is passed whole on rank 0 and empty
// on the others; a distributed one in parts, ordered by rank, with cell
// indices already global.
#include "io/hdf5/h5_file.hpp"
#include "io/hdf5/xdmf_time_series.hpp"

#include <mpi.h>

#include <cstdint>
#include <filesystem>
#include <span>
#include <string>
#include <vector>

namespace velarium::io {

struct SurfaceMesh {
  std::span<const double> points;       // x y z per point, m
  std::span<const std::int64_t> cells;  // pointsPerCell global point indices per cell
  int pointsPerCell = 3;                // 1 point markers, 2 lines, 3 triangles, 4 quads
};

class SurfaceWriter;

class SurfaceFrame {
 public:
  // components: 1 (scalar) or 3 (vector); T: double, float, uint8_t, int64_t.
  template <class T>
  void pointData(const std::string& name, std::span<const T> data, int components = 1);
  template <class T>
  void cellData(const std::string& name, std::span<const T> data, int components = 1);
  void close();

  const std::filesystem::path& h5Path() const { return file_.path(); }
  std::filesystem::path xmfPath() const;

 private:
  friend class SurfaceWriter;
  SurfaceFrame(SurfaceWriter& writer, std::string stem, double time, const SurfaceMesh& mesh);
  template <class T>
  void data(const std::string& name, std::span<const T> values, int components, bool cellCentred);

  struct Field {
    std::string name;
    std::string numberType;
    int components;
    bool cell;
  };
  SurfaceWriter& writer_;
  std::string stem_;
  double time_;
  int pointsPerCell_;
  std::uint64_t localPoints_, localCells_;
  std::uint64_t globalPoints_ = 0, globalCells_ = 0;
  H5File file_;
  std::vector<Field> fields_;
};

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
