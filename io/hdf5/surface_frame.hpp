#pragma once
// One output time of a surface, made by SurfaceWriter::frame(): one
// parallel HDF5 file plus its .xmf (layout in surface_writer.hpp).
#include "io/hdf5/h5_file.hpp"
#include "io/hdf5/surface_mesh.hpp"

#include <cstdint>
#include <filesystem>
#include <span>
#include <string>
#include <vector>

namespace velarium::io {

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

}  // namespace velarium::io
