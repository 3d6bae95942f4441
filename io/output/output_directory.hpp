#pragma once
// The run's output folder (`--out DIR`): created with its parents on first
// use, and the one place that turns a file name into a path inside it.
#include <filesystem>
#include <string_view>

namespace velarium::io {

class OutputDirectory {
 public:
  // Creates DIR (and parents); throws InputError if DIR exists and is not a
  // folder, or cannot be created.
  explicit OutputDirectory(std::filesystem::path dir);

  const std::filesystem::path& path() const { return dir_; }
  std::filesystem::path file(std::string_view name) const { return dir_ / name; }
  // A sub-folder, e.g. "fields", created on demand.
  std::filesystem::path folder(std::string_view name) const;

 private:
  std::filesystem::path dir_;
};

}  // namespace velarium::io
