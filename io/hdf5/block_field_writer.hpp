#pragma once
// Fluid fields for ParaView. Each output time is one HDF5 file, written in
// parallel, with datasets [blocks][n][n][n] (scalars) and [blocks][n][n][n][3]
// (vectors) over all ranks' blocks, x fastest, plus "origins" [blocks][3];
// beside it an .xmf with a spatial collection of one 3DCoRectMesh per block
// whose attributes are HyperSlabs of those datasets. Values are cell data on
// (n+1)^3 corner points, so blocks tile the domain without gaps.
// NAME.xmf collects the times (XdmfTimeSeries).
#include "io/hdf5/block_layout.hpp"
#include "io/hdf5/h5_file.hpp"
#include "io/hdf5/xdmf_time_series.hpp"

#include <mpi.h>

#include <cstdint>
#include <filesystem>
#include <span>
#include <string>
#include <vector>

namespace velarium::io {

class BlockFieldWriter;

// One output time being written; all calls collective.
class BlockFieldFrame {
 public:
  // data: this rank's blocks in layout order, each [z][y][x] (x fastest);
  // T: double, float, uint8_t (flags), int64_t.
  template <class T>
  void scalar(const std::string& name, std::span<const T> data);
  // data: [block][z][y][x][3]
  template <class T>
  void vector(const std::string& name, std::span<const T> data);
  // Publishes the .h5, then the .xmf, then the series entry.
  void close();

  const std::filesystem::path& h5Path() const { return file_.path(); }
  std::filesystem::path xmfPath() const;

 private:
  friend class BlockFieldWriter;
  BlockFieldFrame(BlockFieldWriter& writer, std::string stem, std::int64_t step, double time, const BlockLayout& layout);
  template <class T>
  void field(const std::string& name, std::span<const T> data, int components);

  struct Field {
    std::string name;
    std::string numberType;
    int components;
  };
  BlockFieldWriter& writer_;
  std::string stem_;
  std::int64_t step_;
  double time_;
  int cells_;
  double dx_;
  std::uint64_t localBlocks_;
  H5File file_;
  std::vector<std::array<double, 3>> allOrigins_;  // rank 0 only, for the .xmf
  std::vector<Field> fields_;
};

class BlockFieldWriter {
 public:
  // Files go to folder/NAME_<step>.h5 and .xmf; the series is folder/NAME.xmf.
  BlockFieldWriter(std::filesystem::path folder, std::string name, MPI_Comm comm);

  BlockFieldFrame frame(std::int64_t step, double time, const BlockLayout& layout);
  // After a restart: keep the series' frames up to lastTime.
  void resume(double lastTime);

  const std::filesystem::path& folder() const { return folder_; }
  const std::filesystem::path seriesPath() const { return series_.file(); }

 private:
  friend class BlockFieldFrame;
  std::filesystem::path folder_;
  std::string name_;
  MPI_Comm comm_;
  int rank_ = 0;
  XdmfTimeSeries series_;
};

}  // namespace velarium::io
