#pragma once
// The validated case as data: what Config hands out views of. Built only by
// CaseValidator; every entry already has its type checked and its default
// filled in, and remembers where it came from for later messages.
#include "io/case/key_spec.hpp"

#include <array>
#include <cstdint>
#include <filesystem>
#include <memory>
#include <string>
#include <variant>
#include <vector>

namespace velarium::io {

struct ConfigTree;

struct ConfigEntry {
  std::string name;   // key within its section, "dx"
  std::string path;   // as the user reads it, "fluid.dx", "monitors[0].x"
  std::string where;  // "cases/roof.yaml:12", "--set fluid.dx=0.5"
  std::string shown;  // the value as written, "-0.5", "1.5e-05 (default)"
  KeyType type;
  std::variant<double, std::int64_t, bool, std::string, std::array<double, 3>, std::vector<double>,
               std::filesystem::path, std::shared_ptr<const ConfigTree>,
               std::vector<std::shared_ptr<const ConfigTree>>>
      value;
};

struct ConfigTree {
  std::string path;   // "" for the root, "fluid", "monitors[1]"
  std::string where;  // where the section starts
  std::vector<ConfigEntry> entries;  // in schema order; absent optional keys left out

  const ConfigEntry* find(std::string_view name) const {
    for (const auto& e : entries)
      if (e.name == name) return &e;
    return nullptr;
  }
};

}  // namespace velarium::io
