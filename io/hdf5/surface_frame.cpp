#include "io/hdf5/surface_frame.hpp"

#include "io/case/text.hpp"
#include "io/hdf5/surface_writer.hpp"
#include "io/hdf5/xdmf_data_item.hpp"
#include "io/output/atomic_file.hpp"

#include <stdexcept>

namespace velarium::io {

namespace {

std::string topologyType(int pointsPerCell) {
  switch (pointsPerCell) {
    case 1: return "Polyvertex";
    case 2: return "Polyline";
    case 3: return "Triangle";
    case 4: return "Quadrilateral";
  }
  throw std::invalid_argument("SurfaceMesh: pointsPerCell must be 1, 2, 3 or 4, not " + std::to_string(pointsPerCell));
}

std::uint64_t sum(std::uint64_t local, MPI_Comm comm) {
  unsigned long long mine = local, total = 0;
  MPI_Allreduce(&mine, &total, 1, MPI_UNSIGNED_LONG_LONG, MPI_SUM, comm);
  return total;
}

}  // namespace

SurfaceFrame::SurfaceFrame(SurfaceWriter& writer, std::string stem, double time, const SurfaceMesh& mesh)
    : writer_(writer), stem_(std::move(stem)), time_(time), pointsPerCell_(mesh.pointsPerCell),
      localPoints_(mesh.points.size() / 3), localCells_(0),
      file_(H5File::create(writer.folder_ / (stem_ + ".h5"), writer.comm_)) {
  topologyType(pointsPerCell_);  // refuses unknown kinds before anything is written
  if (mesh.points.size() % 3 != 0 || mesh.cells.size() % static_cast<std::size_t>(pointsPerCell_) != 0)
    throw std::invalid_argument("SurfaceMesh: points must be x y z triples, cells whole");
  localCells_ = mesh.cells.size() / static_cast<std::size_t>(pointsPerCell_);
  globalPoints_ = sum(localPoints_, writer.comm_);
  globalCells_ = sum(localCells_, writer.comm_);
  file_.write<double>("points", mesh.points, {3});
  file_.write<std::int64_t>("cells", mesh.cells, {static_cast<std::uint64_t>(pointsPerCell_)});
  file_.setAttribute("/", "time", time_);
}

template <class T>
void SurfaceFrame::data(const std::string& name, std::span<const T> values, int components, bool cellCentred) {
  if (components != 1 && components != 3) throw std::invalid_argument("surface data '" + name + "': 1 or 3 components");
  const std::uint64_t rows = cellCentred ? localCells_ : localPoints_;
  if (values.size() != rows * static_cast<std::uint64_t>(components))
    throw std::invalid_argument("surface data '" + name + "': " + std::to_string(values.size()) + " values for " +
                                std::to_string(rows) + (cellCentred ? " cells" : " points"));
  std::vector<std::uint64_t> row;
  if (components > 1) row.push_back(static_cast<std::uint64_t>(components));
  file_.write<T>(name, values, row);
  fields_.push_back({name, xdmfNumberType<T>(), components, cellCentred});
}

template <class T>
void SurfaceFrame::pointData(const std::string& name, std::span<const T> values, int components) {
  data<T>(name, values, components, false);
}

template <class T>
void SurfaceFrame::cellData(const std::string& name, std::span<const T> values, int components) {
  data<T>(name, values, components, true);
}

std::filesystem::path SurfaceFrame::xmfPath() const { return writer_.folder_ / (stem_ + ".xmf"); }

void SurfaceFrame::close() {
  file_.close();
  if (writer_.rank_ != 0) {
    MPI_Barrier(writer_.comm_);
    return;
  }
  const std::string h5 = stem_ + ".h5";
  const auto k = static_cast<std::uint64_t>(pointsPerCell_);
  AtomicFile out(xmfPath());
  out << "<?xml version=\"1.0\" ?>\n<Xdmf Version=\"2.0\">\n  <Domain>\n"
      << "    <Grid Name=\"" << stem_ << "\" GridType=\"Uniform\">\n"
      << "      <Time Value=\"" << formatReal(time_) << "\"/>\n"
      << "      <Topology TopologyType=\"" << topologyType(pointsPerCell_) << "\" NumberOfElements=\""
      << std::to_string(globalCells_) << "\" NodesPerElement=\"" << std::to_string(k) << "\">\n"
      << xdmfDataset(xdmfNumberType<std::int64_t>(), {globalCells_, k}, h5, "cells", "        ")
      << "      </Topology>\n"
      << "      <Geometry GeometryType=\"XYZ\">\n"
      << xdmfDataset(xdmfNumberType<double>(), {globalPoints_, 3}, h5, "points", "        ")
      << "      </Geometry>\n";
  for (const auto& f : fields_) {
    std::vector<std::uint64_t> dims{f.cell ? globalCells_ : globalPoints_};
    if (f.components > 1) dims.push_back(static_cast<std::uint64_t>(f.components));
    out << "      <Attribute Name=\"" << f.name << "\" AttributeType=\"" << (f.components == 3 ? "Vector" : "Scalar")
        << "\" Center=\"" << (f.cell ? "Cell" : "Node") << "\">\n"
        << xdmfDataset(f.numberType, dims, h5, f.name, "        ") << "      </Attribute>\n";
  }
  out << "    </Grid>\n  </Domain>\n</Xdmf>\n";
  out.commit();
  writer_.series_.add(time_, stem_ + ".xmf");
  MPI_Barrier(writer_.comm_);
}

#define VELARIUM_SURFACE_DATA(T)                                                                  \
  template void SurfaceFrame::pointData<T>(const std::string&, std::span<const T>, int);         \
  template void SurfaceFrame::cellData<T>(const std::string&, std::span<const T>, int);
VELARIUM_SURFACE_DATA(double)
VELARIUM_SURFACE_DATA(float)
VELARIUM_SURFACE_DATA(std::uint8_t)
VELARIUM_SURFACE_DATA(std::int64_t)
#undef VELARIUM_SURFACE_DATA

}  // namespace velarium::io
