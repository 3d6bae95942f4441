#include "io/hdf5/block_field_frame.hpp"

#include "io/case/text.hpp"
#include "io/hdf5/block_field_writer.hpp"
#include "io/hdf5/xdmf_data_item.hpp"
#include "io/output/atomic_file.hpp"

#include <stdexcept>

namespace velarium::io {

BlockFieldFrame::BlockFieldFrame(BlockFieldWriter& writer, std::string stem, std::int64_t step, double time,
                                 const BlockLayout& layout)
    : writer_(writer), stem_(std::move(stem)), step_(step), time_(time), cells_(layout.cells), dx_(layout.dx),
      localBlocks_(layout.origins.size()),
      file_(H5File::create(writer.folder_ / (stem_ + ".h5"), writer.comm_)) {
  if (cells_ <= 0 || !(dx_ > 0)) throw std::invalid_argument("BlockLayout needs cells > 0 and dx > 0");
  std::vector<double> flat;
  for (const auto& o : layout.origins) flat.insert(flat.end(), o.begin(), o.end());
  file_.write<double>("origins", flat, {3});
  file_.setAttribute("/", "time", time_);
  file_.setAttribute("/", "step", step_);
  file_.setAttribute("/", "cells_per_block_edge", std::int64_t{cells_});
  file_.setAttribute("/", "dx", dx_);

  // Rank 0 writes the .xmf and needs every block's corner.
  int size = 1;
  MPI_Comm_size(writer.comm_, &size);
  const int mine = static_cast<int>(flat.size());
  std::vector<int> counts(size), displs(size, 0);
  MPI_Gather(&mine, 1, MPI_INT, counts.data(), 1, MPI_INT, 0, writer.comm_);
  int total = 0;
  for (int r = 0; r < size; ++r) {
    displs[r] = total;
    total += counts[r];
  }
  std::vector<double> all(writer.rank_ == 0 ? total : 0);
  MPI_Gatherv(flat.data(), mine, MPI_DOUBLE, all.data(), counts.data(), displs.data(), MPI_DOUBLE, 0, writer.comm_);
  for (std::size_t i = 0; i + 2 < all.size(); i += 3) allOrigins_.push_back({all[i], all[i + 1], all[i + 2]});
}

template <class T>
void BlockFieldFrame::field(const std::string& name, std::span<const T> data, int components) {
  const std::uint64_t n = static_cast<std::uint64_t>(cells_);
  const std::uint64_t expected = localBlocks_ * n * n * n * static_cast<std::uint64_t>(components);
  if (data.size() != expected)
    throw std::invalid_argument("field '" + name + "': " + std::to_string(data.size()) + " values, expected " +
                                std::to_string(expected) + " (" + std::to_string(localBlocks_) + " blocks of " +
                                std::to_string(n) + "^3 cells x " + std::to_string(components) + ")");
  std::vector<std::uint64_t> row{n, n, n};
  if (components > 1) row.push_back(static_cast<std::uint64_t>(components));
  file_.write<T>(name, data, row);
  fields_.push_back({name, xdmfNumberType<T>(), components});
}

template <class T>
void BlockFieldFrame::scalar(const std::string& name, std::span<const T> data) {
  field<T>(name, data, 1);
}

template <class T>
void BlockFieldFrame::vector(const std::string& name, std::span<const T> data) {
  field<T>(name, data, 3);
}

std::filesystem::path BlockFieldFrame::xmfPath() const { return writer_.folder_ / (stem_ + ".xmf"); }

void BlockFieldFrame::close() {
  file_.close();
  if (writer_.rank_ != 0) {
    MPI_Barrier(writer_.comm_);  // the files exist when close() returns on any rank
    return;
  }
  const std::uint64_t n = static_cast<std::uint64_t>(cells_), blocks = allOrigins_.size();
  const std::string h5 = stem_ + ".h5", corners = std::to_string(n + 1);
  AtomicFile out(xmfPath());
  out << "<?xml version=\"1.0\" ?>\n<Xdmf Version=\"2.0\">\n  <Domain>\n"
      << "    <Grid Name=\"" << stem_ << "\" GridType=\"Collection\" CollectionType=\"Spatial\">\n"
      << "      <Time Value=\"" << formatReal(time_) << "\"/>\n";
  for (std::uint64_t b = 0; b < blocks; ++b) {
    const auto& o = allOrigins_[b];
    // 3DCoRectMesh lists dimensions, origin and spacing slowest first: z y x.
    out << "      <Grid Name=\"block" << std::to_string(b) << "\" GridType=\"Uniform\">\n"
        << "        <Topology TopologyType=\"3DCoRectMesh\" Dimensions=\"" << corners << " " << corners << " "
        << corners << "\"/>\n"
        << "        <Geometry GeometryType=\"ORIGIN_DXDYDZ\">\n"
        << "          <DataItem Format=\"XML\" NumberType=\"Float\" Precision=\"8\" Dimensions=\"3\">"
        << formatReal(o[2]) << " " << formatReal(o[1]) << " " << formatReal(o[0]) << "</DataItem>\n"
        << "          <DataItem Format=\"XML\" NumberType=\"Float\" Precision=\"8\" Dimensions=\"3\">"
        << formatReal(dx_) << " " << formatReal(dx_) << " " << formatReal(dx_) << "</DataItem>\n"
        << "        </Geometry>\n";
    for (const auto& f : fields_) {
      std::vector<std::uint64_t> dims{blocks, n, n, n};
      if (f.components > 1) dims.push_back(static_cast<std::uint64_t>(f.components));
      out << "        <Attribute Name=\"" << f.name << "\" AttributeType=\""
          << (f.components == 3 ? "Vector" : "Scalar") << "\" Center=\"Cell\">\n"
          << xdmfRowSlab(f.numberType, dims, b, h5, f.name, "          ") << "        </Attribute>\n";
    }
    out << "      </Grid>\n";
  }
  out << "    </Grid>\n  </Domain>\n</Xdmf>\n";
  out.commit();
  writer_.series_.add(time_, stem_ + ".xmf");
  MPI_Barrier(writer_.comm_);
}

#define VELARIUM_BLOCK_FIELD(T)                                                          \
  template void BlockFieldFrame::scalar<T>(const std::string&, std::span<const T>);     \
  template void BlockFieldFrame::vector<T>(const std::string&, std::span<const T>);
VELARIUM_BLOCK_FIELD(double)
VELARIUM_BLOCK_FIELD(float)
VELARIUM_BLOCK_FIELD(std::uint8_t)
VELARIUM_BLOCK_FIELD(std::int64_t)
#undef VELARIUM_BLOCK_FIELD

}  // namespace velarium::io
