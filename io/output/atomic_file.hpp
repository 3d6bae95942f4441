#pragma once
// A file that never appears half-written under its final name: the bytes go
// to `NAME.tmp.<pid>`, and commit() flushes, fsyncs and renames it into
// place (rename is atomic on POSIX). Destroyed without commit() (an
// exception, a crash in between), the temporary is removed and any older
// NAME is left untouched.
#include <filesystem>
#include <fstream>
#include <string_view>

namespace velarium::io {

class AtomicFile {
 public:
  explicit AtomicFile(std::filesystem::path target, std::ios::openmode mode = std::ios::out);
  ~AtomicFile();
  AtomicFile(const AtomicFile&) = delete;
  AtomicFile& operator=(const AtomicFile&) = delete;

  std::ostream& stream() { return out_; }
  AtomicFile& operator<<(std::string_view text);
  // Makes the file visible under its final name; throws std::runtime_error
  // if anything failed to reach the disk.
  void commit();

  const std::filesystem::path& target() const { return target_; }
  const std::filesystem::path& temporary() const { return temporary_; }
  bool committed() const { return committed_; }

  // The temporary name for `target`: NAME.tmp.<pid>. Also used by writers
  // that need a file name rather than a stream (HDF5).
  static std::filesystem::path temporaryName(const std::filesystem::path& target);
  // fsync + rename of an already closed temporary, for those writers.
  static void publish(const std::filesystem::path& temporary, const std::filesystem::path& target);

 private:
  std::filesystem::path target_;
  std::filesystem::path temporary_;
  std::ofstream out_;
  bool committed_ = false;
};

}  // namespace velarium::io
