#pragma once
// Fluid fields for ParaView. Each output time is one HDF5 file, written in
// parallel, with datasets [blocks][n][n][n] (scalars) and [blocks][n][n][n][3]
// (vectors) over all ranks' blocks, x fastest, plus "origins" [blocks][3];
// beside it an .xmf with a spatial collection of one 3DCoRectMesh per block
// whose attributes are HyperSlabs of those datasets. Values are cell data on
// (n+1)^3 corner points, so blocks tile the domain without gaps.
// NAME.xmf collects the times (XdmfTimeSeries).
#include "io/hdf5/block_field_frame.hpp"
#include "io/hdf5/block_layout.hpp"
#include "io/hdf5/xdmf_time_series.hpp"

#include <mpi.h>

#include <cstdint>
#include <filesystem>
#include <string>

namespace velarium::io {

class BlockFieldWriter {
 public:
  // Files go to folder/NAME_<step>.h5 and .xmf; the series is folder/NAME.xmf.
  BlockFieldWriter(std::filesystem::path folder, std::string name, MPI_Comm comm);

  BlockFieldFrame frame(std::int64_t step, double time, const BlockLayout& layout);
  // After a restart: keep the series' frames up to lastTime.
  void resume(double lastTime);

  const std::filesystem::path& folder() const { return folder_; }
  const std::filesystem::path& seriesPath() const { return series_.file(); }

 private:
  friend class BlockFieldFrame;
  std::filesystem::path folder_;
  std::string name_;
  MPI_Comm comm_;
  int rank_ = 0;
  XdmfTimeSeries series_;
};

}  // namespace velarium::io
