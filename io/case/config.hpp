#pragma once
// Typed, read-only view of one validated section of a case. Cheap to copy
// (shares the tree). Defaults are already filled in, so only keys declared
// optional without a default (and optional sections) can be absent: has().
//
// Asking for an undeclared key or with the wrong type is a program bug and
// throws std::logic_error; fail() is for input the user must change.
#include "io/case/config_tree.hpp"

#include <array>
#include <cstdint>
#include <filesystem>
#include <memory>
#include <string>
#include <string_view>
#include <vector>

namespace velarium::io {

class Config {
 public:
  explicit Config(std::shared_ptr<const ConfigTree> tree);

  Config section(std::string_view key) const;
  std::vector<Config> list(std::string_view key) const;
  bool has(std::string_view key) const;

  double real(std::string_view key) const;
  std::int64_t integer(std::string_view key) const;
  bool boolean(std::string_view key) const;
  const std::string& string(std::string_view key) const;  // strings and choices
  std::array<double, 3> vector3(std::string_view key) const;
  const std::vector<double>& realList(std::string_view key) const;
  const std::filesystem::path& path(std::string_view key) const;  // resolved, existing

  // "" for the root, "fluid", "monitors[1]": for messages about the section.
  const std::string& name() const { return tree_->path; }
  // The key names present, in schema order.
  std::vector<std::string> keys() const;

  // "cases/roof.yaml:12" (or "--set fluid.dx=0.5") for the key, or the section.
  const std::string& where(std::string_view key) const;
  const std::string& where() const { return tree_->where; }

  // For checks across keys that the schema cannot express:
  //   cfg.fail("dx", "gives lattice Mach 0.31 (> 0.2): reduce dx or lower fluid.mach")
  // throws InputError "cases/roof.yaml:12: fluid.dx = 0.5: gives lattice Mach ...".
  [[noreturn]] void fail(std::string_view key, std::string_view reason) const;
  // The same, about the whole section.
  [[noreturn]] void fail(std::string_view reason) const;

  // The effective case (defaults and overrides applied) as YAML, to store
  // beside the results so a run can be repeated.
  std::string toYaml() const;

 private:
  const ConfigEntry& entry(std::string_view key, KeyType expected) const;
  const ConfigEntry& entry(std::string_view key) const;

  std::shared_ptr<const ConfigTree> tree_;
};

}  // namespace velarium::io
