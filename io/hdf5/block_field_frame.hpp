#pragma once
// One output time of the fluid fields, made by BlockFieldWriter::frame():
// one parallel HDF5 file plus its .xmf (layout in block_field_writer.hpp).
#include "io/hdf5/block_layout.hpp"
#include "io/hdf5/h5_file.hpp"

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

}  // namespace velarium::io
