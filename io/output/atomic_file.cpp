#include "io/output/atomic_file.hpp"

#include <fcntl.h>
#include <unistd.h>

#include <cerrno>
#include <cstring>
#include <stdexcept>
#include <string>

namespace velarium::io {

namespace {

std::runtime_error systemError(const std::string& what, const std::filesystem::path& path) {
  return std::runtime_error(what + " " + path.string() + ": " + std::strerror(errno));
}

void syncPath(const std::filesystem::path& path, int flags) {
  const int fd = ::open(path.c_str(), flags);
  if (fd < 0) throw systemError("cannot open", path);
  const int rc = ::fsync(fd);
  ::close(fd);
  if (rc != 0) throw systemError("cannot fsync", path);
}

}  // namespace

std::filesystem::path AtomicFile::temporaryName(const std::filesystem::path& target) {
  std::filesystem::path name = target;
  name += ".tmp." + std::to_string(::getpid());
  return name;
}

void AtomicFile::publish(const std::filesystem::path& temporary, const std::filesystem::path& target) {
  syncPath(temporary, O_RDONLY);
  if (std::rename(temporary.c_str(), target.c_str()) != 0) throw systemError("cannot rename into", target);
  // The rename itself lives in the folder; sync it too so it survives a power cut.
  const auto folder = target.has_parent_path() ? target.parent_path() : std::filesystem::path(".");
  syncPath(folder, O_RDONLY | O_DIRECTORY);
}

AtomicFile::AtomicFile(std::filesystem::path target, std::ios::openmode mode)
    : target_(std::move(target)), temporary_(temporaryName(target_)) {
  out_.open(temporary_, mode | std::ios::out | std::ios::trunc);
  if (!out_) throw systemError("cannot create", temporary_);
}

AtomicFile::~AtomicFile() {
  if (committed_) return;
  out_.close();
  std::error_code ignored;  // a destructor must not throw; the temporary is garbage either way
  std::filesystem::remove(temporary_, ignored);
}

AtomicFile& AtomicFile::operator<<(std::string_view text) {
  out_ << text;
  return *this;
}

void AtomicFile::commit() {
  if (committed_) return;
  out_.flush();
  const bool good = out_.good();
  out_.close();
  if (!good || out_.fail()) throw std::runtime_error("cannot write " + temporary_.string());
  publish(temporary_, target_);
  committed_ = true;
}

}  // namespace velarium::io
