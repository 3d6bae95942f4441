#pragma once
// An HDF5 file opened by all ranks of a communicator (MPI-IO driver). Every
// call is collective: all ranks call it in the same order with the same
// names. Datasets are global arrays [rows][rowShape...] of which each rank
// writes its own contiguous run of rows, placed after those of lower ranks
// (offsets by MPI_Exscan), so the file does not depend on the rank count.
//
// A created file is written under NAME.tmp.<pid> and renamed on close(); if
// the object dies without close() (an exception), the temporary is removed.
// HDF5's own error printing is switched off: failures throw
// std::runtime_error naming the file and the object. Closing is collective
// too (also in the destructor): an error must unwind on all ranks, or on
// none (then MPI_Abort), never on one rank alone.
#include <hdf5.h>
#include <mpi.h>

#include <cstdint>
#include <filesystem>
#include <span>
#include <string>
#include <vector>

namespace velarium::io {

class H5File {
 public:
  static H5File create(const std::filesystem::path& file, MPI_Comm comm);
  static H5File open(const std::filesystem::path& file, MPI_Comm comm);  // read-only
  ~H5File();
  H5File(H5File&& other) noexcept;
  H5File& operator=(H5File&&) = delete;
  H5File(const H5File&) = delete;

  // Closes the file and, for a created one, gives it its final name.
  void close();

  // Creates a group (and missing parents), e.g. "fields/fluid".
  void createGroup(const std::string& path);
  bool exists(const std::string& path) const;

  // Writes dataset `name` of shape [sum of rows][rowShape...]; this rank's
  // rows are local.size() / product(rowShape). T: double, float, uint8_t, int64_t.
  template <class T>
  void write(const std::string& name, std::span<const T> local, const std::vector<std::uint64_t>& rowShape = {});
  // Reads rows [firstRow, firstRow + rowCount) (independent: any rank, any rows).
  template <class T>
  std::vector<T> read(const std::string& name, std::uint64_t firstRow, std::uint64_t rowCount) const;
  // Collective mirror of write(): this rank's rowCount rows, after those of lower ranks.
  template <class T>
  std::vector<T> readMine(const std::string& name, std::uint64_t rowCount) const;
  // Any rows, in the order asked (independent): a restart that owns other
  // blocks than the run that wrote the file.
  template <class T>
  std::vector<T> readRows(const std::string& name, const std::vector<std::uint64_t>& rows) const;
  // The whole dataset, on every rank (for small data).
  template <class T>
  std::vector<T> readAll(const std::string& name) const;
  std::vector<std::uint64_t> shape(const std::string& name) const;

  // Attributes on a group or dataset ("/" for the file); same value on all ranks.
  void setAttribute(const std::string& object, const std::string& name, double value);
  void setAttribute(const std::string& object, const std::string& name, std::int64_t value);
  void setAttribute(const std::string& object, const std::string& name, const std::string& value);
  double realAttribute(const std::string& object, const std::string& name) const;
  std::int64_t integerAttribute(const std::string& object, const std::string& name) const;
  std::string stringAttribute(const std::string& object, const std::string& name) const;

  const std::filesystem::path& path() const { return target_; }
  MPI_Comm comm() const { return comm_; }
  hid_t id() const { return file_; }

 private:
  H5File(std::filesystem::path target, std::filesystem::path temporary, MPI_Comm comm, hid_t file);
  [[noreturn]] void fail(const std::string& what) const;
  void writeAttribute(const std::string& object, const std::string& name, hid_t type, const void* value);
  void readAttribute(const std::string& object, const std::string& name, hid_t type, void* value) const;

  std::filesystem::path target_;
  std::filesystem::path temporary_;  // empty for a file opened for reading
  MPI_Comm comm_;
  hid_t file_ = -1;
};

}  // namespace velarium::io
