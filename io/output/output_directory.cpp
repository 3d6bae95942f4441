#include "io/output/output_directory.hpp"

#include "io/input_error.hpp"

namespace velarium::io {

namespace {

void makeFolder(const std::filesystem::path& dir) {
  std::error_code ec;
  if (std::filesystem::exists(dir, ec) && !std::filesystem::is_directory(dir, ec))
    throw InputError(dir.string() + ": output folder exists and is not a folder; choose another --out");
  std::filesystem::create_directories(dir, ec);
  if (ec) throw InputError(dir.string() + ": cannot create the output folder: " + ec.message());
}

}  // namespace

OutputDirectory::OutputDirectory(std::filesystem::path dir) : dir_(std::move(dir)) { makeFolder(dir_); }

std::filesystem::path OutputDirectory::folder(std::string_view name) const {
  const auto sub = dir_ / name;
  makeFolder(sub);
  return sub;
}

}  // namespace velarium::io
