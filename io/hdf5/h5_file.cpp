#include "io/hdf5/h5_file.hpp"

#include "io/output/atomic_file.hpp"

#include <unistd.h>

#include <algorithm>
#include <functional>
#include <numeric>
#include <stdexcept>

namespace velarium::io {

namespace {

// Closes an HDF5 identifier when it goes out of scope.
struct Id {
  hid_t id;
  herr_t (*closer)(hid_t);
  Id(hid_t i, herr_t (*c)(hid_t)) : id(i), closer(c) {}
  ~Id() {
    if (id >= 0) closer(id);
  }
  Id(const Id&) = delete;
  Id& operator=(const Id&) = delete;
  operator hid_t() const { return id; }
};

template <class T>
hid_t memoryType();
template <>
hid_t memoryType<double>() { return H5T_NATIVE_DOUBLE; }
template <>
hid_t memoryType<float>() { return H5T_NATIVE_FLOAT; }
template <>
hid_t memoryType<std::uint8_t>() { return H5T_NATIVE_UINT8; }
template <>
hid_t memoryType<std::int64_t>() { return H5T_NATIVE_INT64; }

// Fixed little-endian types on disk, so files read the same everywhere.
template <class T>
hid_t fileType();
template <>
hid_t fileType<double>() { return H5T_IEEE_F64LE; }
template <>
hid_t fileType<float>() { return H5T_IEEE_F32LE; }
template <>
hid_t fileType<std::uint8_t>() { return H5T_STD_U8LE; }
template <>
hid_t fileType<std::int64_t>() { return H5T_STD_I64LE; }

std::uint64_t product(const std::vector<std::uint64_t>& v) {
  return std::accumulate(v.begin(), v.end(), std::uint64_t{1}, std::multiplies<>());
}

void quietHdf5() { H5Eset_auto2(H5E_DEFAULT, nullptr, nullptr); }

}  // namespace

H5File::H5File(std::filesystem::path target, std::filesystem::path temporary, MPI_Comm comm, hid_t file)
    : target_(std::move(target)), temporary_(std::move(temporary)), comm_(comm), file_(file) {}

H5File::H5File(H5File&& other) noexcept
    : target_(std::move(other.target_)), temporary_(std::move(other.temporary_)), comm_(other.comm_),
      file_(other.file_) {
  other.file_ = -1;
  other.temporary_.clear();
}

H5File H5File::create(const std::filesystem::path& file, MPI_Comm comm) {
  quietHdf5();
  // All ranks must open the same temporary: rank 0's pid names it.
  int rank = 0;
  MPI_Comm_rank(comm, &rank);
  long pid = ::getpid();
  MPI_Bcast(&pid, 1, MPI_LONG, 0, comm);
  std::filesystem::path temporary = file;
  temporary += ".tmp." + std::to_string(pid);
  Id access(H5Pcreate(H5P_FILE_ACCESS), H5Pclose);
  H5Pset_fapl_mpio(access, comm, MPI_INFO_NULL);
  const hid_t id = H5Fcreate(temporary.c_str(), H5F_ACC_TRUNC, H5P_DEFAULT, access);
  if (id < 0) throw std::runtime_error("cannot create HDF5 file " + temporary.string());
  return H5File(file, temporary, comm, id);
}

H5File H5File::open(const std::filesystem::path& file, MPI_Comm comm) {
  quietHdf5();
  Id access(H5Pcreate(H5P_FILE_ACCESS), H5Pclose);
  H5Pset_fapl_mpio(access, comm, MPI_INFO_NULL);
  const hid_t id = H5Fopen(file.c_str(), H5F_ACC_RDONLY, access);
  if (id < 0) throw std::runtime_error("cannot open HDF5 file " + file.string());
  return H5File(file, {}, comm, id);
}

H5File::~H5File() {
  if (file_ >= 0) H5Fclose(file_);
  if (!temporary_.empty()) {
    // Never closed properly: the temporary is incomplete and must go.
    int rank = 0;
    MPI_Comm_rank(comm_, &rank);
    std::error_code ignored;
    if (rank == 0) std::filesystem::remove(temporary_, ignored);
  }
}

void H5File::close() {
  if (file_ < 0) return;
  const herr_t closed = H5Fclose(file_);
  file_ = -1;
  if (closed < 0) fail("cannot close");
  if (temporary_.empty()) return;
  int rank = 0;
  MPI_Comm_rank(comm_, &rank);
  int ok = 1;
  std::string error;
  if (rank == 0) {
    try {
      AtomicFile::publish(temporary_, target_);
    } catch (const std::exception& e) {
      ok = 0;
      error = e.what();
    }
  }
  MPI_Bcast(&ok, 1, MPI_INT, 0, comm_);  // every rank learns whether the file is in place
  if (!ok) {
    if (rank == 0) std::filesystem::remove(temporary_);
    temporary_.clear();
    throw std::runtime_error(error.empty() ? "cannot publish " + target_.string() : error);
  }
  temporary_.clear();
}

void H5File::fail(const std::string& what) const { throw std::runtime_error(target_.string() + ": " + what); }

void H5File::createGroup(const std::string& path) {
  Id links(H5Pcreate(H5P_LINK_CREATE), H5Pclose);
  H5Pset_create_intermediate_group(links, 1);
  Id group(H5Gcreate2(file_, path.c_str(), links, H5P_DEFAULT, H5P_DEFAULT), H5Gclose);
  if (group < 0) fail("cannot create group '" + path + "'");
}

bool H5File::exists(const std::string& path) const {
  // H5Lexists needs each parent to exist; walk down.
  std::size_t pos = 0;
  while (true) {
    pos = path.find('/', pos + 1);
    const std::string part = path.substr(0, pos);
    if (!part.empty() && part != "/" && H5Lexists(file_, part.c_str(), H5P_DEFAULT) <= 0) return false;
    if (pos == std::string::npos) return true;
  }
}

template <class T>
void H5File::write(const std::string& name, std::span<const T> local, const std::vector<std::uint64_t>& rowShape) {
  const std::uint64_t rowSize = product(rowShape);
  if (rowSize == 0 || local.size() % rowSize != 0)
    fail("dataset '" + name + "': " + std::to_string(local.size()) + " values are not whole rows of " +
         std::to_string(rowSize));
  unsigned long long rows = local.size() / rowSize, offset = 0, total = 0;
  MPI_Exscan(&rows, &offset, 1, MPI_UNSIGNED_LONG_LONG, MPI_SUM, comm_);
  int rank = 0;
  MPI_Comm_rank(comm_, &rank);
  if (rank == 0) offset = 0;  // MPI_Exscan leaves rank 0's result undefined
  MPI_Allreduce(&rows, &total, 1, MPI_UNSIGNED_LONG_LONG, MPI_SUM, comm_);

  std::vector<hsize_t> dims{total}, start{offset}, count{rows};
  for (auto d : rowShape) {
    dims.push_back(d);
    start.push_back(0);
    count.push_back(d);
  }
  const int rank_ = static_cast<int>(dims.size());
  Id fileSpace(H5Screate_simple(rank_, dims.data(), nullptr), H5Sclose);
  Id create(H5Pcreate(H5P_DATASET_CREATE), H5Pclose);
  H5Pset_fill_time(create, H5D_FILL_TIME_NEVER);  // every value is written below
  Id dataset(H5Dcreate2(file_, name.c_str(), fileType<T>(), fileSpace, H5P_DEFAULT, create, H5P_DEFAULT),
             H5Dclose);
  if (dataset < 0) fail("cannot create dataset '" + name + "'");
  Id memSpace(H5Screate_simple(rank_, count.data(), nullptr), H5Sclose);
  if (rows > 0) {
    H5Sselect_hyperslab(fileSpace, H5S_SELECT_SET, start.data(), nullptr, count.data(), nullptr);
  } else {
    H5Sselect_none(fileSpace);
    H5Sselect_none(memSpace);
  }
  Id transfer(H5Pcreate(H5P_DATASET_XFER), H5Pclose);
  H5Pset_dxpl_mpio(transfer, H5FD_MPIO_COLLECTIVE);
  static const T dummy{};  // HDF5 wants a buffer even for an empty selection
  const T* data = local.empty() ? &dummy : local.data();
  if (H5Dwrite(dataset, memoryType<T>(), memSpace, fileSpace, transfer, data) < 0)
    fail("cannot write dataset '" + name + "'");
}

std::vector<std::uint64_t> H5File::shape(const std::string& name) const {
  Id dataset(H5Dopen2(file_, name.c_str(), H5P_DEFAULT), H5Dclose);
  if (dataset < 0) fail("no dataset '" + name + "'");
  Id space(H5Dget_space(dataset), H5Sclose);
  std::vector<hsize_t> dims(H5Sget_simple_extent_ndims(space));
  H5Sget_simple_extent_dims(space, dims.data(), nullptr);
  return {dims.begin(), dims.end()};
}

template <class T>
std::vector<T> H5File::read(const std::string& name, std::uint64_t firstRow, std::uint64_t rowCount) const {
  Id dataset(H5Dopen2(file_, name.c_str(), H5P_DEFAULT), H5Dclose);
  if (dataset < 0) fail("no dataset '" + name + "'");
  Id fileSpace(H5Dget_space(dataset), H5Sclose);
  std::vector<hsize_t> dims(H5Sget_simple_extent_ndims(fileSpace));
  H5Sget_simple_extent_dims(fileSpace, dims.data(), nullptr);
  if (dims.empty() || firstRow + rowCount > dims[0])
    fail("dataset '" + name + "' has " + std::to_string(dims.empty() ? 0 : dims[0]) + " rows, asked for " +
         std::to_string(firstRow) + "+" + std::to_string(rowCount));
  std::vector<hsize_t> start(dims.size(), 0), count = dims;
  start[0] = firstRow;
  count[0] = rowCount;
  std::uint64_t values = 1;
  for (auto c : count) values *= c;
  std::vector<T> out(values);
  Id memSpace(H5Screate_simple(static_cast<int>(count.size()), count.data(), nullptr), H5Sclose);
  if (rowCount > 0) {
    H5Sselect_hyperslab(fileSpace, H5S_SELECT_SET, start.data(), nullptr, count.data(), nullptr);
  } else {
    H5Sselect_none(fileSpace);
    H5Sselect_none(memSpace);
  }
  T dummy{};
  if (H5Dread(dataset, memoryType<T>(), memSpace, fileSpace, H5P_DEFAULT, out.empty() ? &dummy : out.data()) < 0)
    fail("cannot read dataset '" + name + "'");
  return out;
}

template <class T>
std::vector<T> H5File::readMine(const std::string& name, std::uint64_t rowCount) const {
  unsigned long long rows = rowCount, offset = 0;
  MPI_Exscan(&rows, &offset, 1, MPI_UNSIGNED_LONG_LONG, MPI_SUM, comm_);
  int rank = 0;
  MPI_Comm_rank(comm_, &rank);
  if (rank == 0) offset = 0;
  return read<T>(name, offset, rowCount);
}

template <class T>
std::vector<T> H5File::readRows(const std::string& name, const std::vector<std::uint64_t>& rows) const {
  const auto dims = shape(name);
  std::uint64_t rowSize = 1;
  for (std::size_t d = 1; d < dims.size(); ++d) rowSize *= dims[d];
  std::vector<T> out(rows.size() * rowSize);
  // Runs of consecutive rows are read in one go; most restarts own runs.
  for (std::size_t i = 0; i < rows.size();) {
    std::size_t j = i + 1;
    while (j < rows.size() && rows[j] == rows[j - 1] + 1) ++j;
    const auto part = read<T>(name, rows[i], j - i);
    std::copy(part.begin(), part.end(), out.begin() + static_cast<std::ptrdiff_t>(i * rowSize));
    i = j;
  }
  return out;
}

template <class T>
std::vector<T> H5File::readAll(const std::string& name) const {
  return read<T>(name, 0, shape(name).at(0));
}

void H5File::writeAttribute(const std::string& object, const std::string& name, hid_t type, const void* value) {
  Id space(H5Screate(H5S_SCALAR), H5Sclose);
  if (H5Aexists_by_name(file_, object.c_str(), name.c_str(), H5P_DEFAULT) > 0)
    H5Adelete_by_name(file_, object.c_str(), name.c_str(), H5P_DEFAULT);
  Id attribute(H5Acreate_by_name(file_, object.c_str(), name.c_str(), type, space, H5P_DEFAULT, H5P_DEFAULT,
                                 H5P_DEFAULT),
               H5Aclose);
  if (attribute < 0 || H5Awrite(attribute, type, value) < 0)
    fail("cannot write attribute '" + name + "' of '" + object + "'");
}

void H5File::readAttribute(const std::string& object, const std::string& name, hid_t type, void* value) const {
  Id attribute(H5Aopen_by_name(file_, object.c_str(), name.c_str(), H5P_DEFAULT, H5P_DEFAULT), H5Aclose);
  if (attribute < 0 || H5Aread(attribute, type, value) < 0)
    fail("cannot read attribute '" + name + "' of '" + object + "'");
}

void H5File::setAttribute(const std::string& object, const std::string& name, double value) {
  writeAttribute(object, name, H5T_NATIVE_DOUBLE, &value);
}
void H5File::setAttribute(const std::string& object, const std::string& name, std::int64_t value) {
  writeAttribute(object, name, H5T_NATIVE_INT64, &value);
}
void H5File::setAttribute(const std::string& object, const std::string& name, const std::string& value) {
  Id type(H5Tcopy(H5T_C_S1), H5Tclose);
  H5Tset_size(type, value.size() + 1);
  H5Tset_strpad(type, H5T_STR_NULLTERM);
  writeAttribute(object, name, type, value.c_str());
}

double H5File::realAttribute(const std::string& object, const std::string& name) const {
  double value = 0;
  readAttribute(object, name, H5T_NATIVE_DOUBLE, &value);
  return value;
}
std::int64_t H5File::integerAttribute(const std::string& object, const std::string& name) const {
  std::int64_t value = 0;
  readAttribute(object, name, H5T_NATIVE_INT64, &value);
  return value;
}
std::string H5File::stringAttribute(const std::string& object, const std::string& name) const {
  Id attribute(H5Aopen_by_name(file_, object.c_str(), name.c_str(), H5P_DEFAULT, H5P_DEFAULT), H5Aclose);
  if (attribute < 0) fail("no attribute '" + name + "' of '" + object + "'");
  Id stored(H5Aget_type(attribute), H5Tclose);
  const std::size_t size = H5Tget_size(stored);
  Id type(H5Tcopy(H5T_C_S1), H5Tclose);
  H5Tset_size(type, size);
  std::string value(size, '\0');
  if (H5Aread(attribute, type, value.data()) < 0) fail("cannot read attribute '" + name + "'");
  value.resize(value.find('\0') == std::string::npos ? size : value.find('\0'));
  return value;
}

#define VELARIUM_H5_TYPE(T)                                                                                   \
  template void H5File::write<T>(const std::string&, std::span<const T>, const std::vector<std::uint64_t>&); \
  template std::vector<T> H5File::read<T>(const std::string&, std::uint64_t, std::uint64_t) const;           \
  template std::vector<T> H5File::readMine<T>(const std::string&, std::uint64_t) const;                      \
  template std::vector<T> H5File::readAll<T>(const std::string&) const;                                       \
  template std::vector<T> H5File::readRows<T>(const std::string&, const std::vector<std::uint64_t>&) const;
VELARIUM_H5_TYPE(double)
VELARIUM_H5_TYPE(float)
VELARIUM_H5_TYPE(std::uint8_t)
VELARIUM_H5_TYPE(std::int64_t)
#undef VELARIUM_H5_TYPE

}  // namespace velarium::io
