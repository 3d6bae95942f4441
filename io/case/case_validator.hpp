#pragma once
// Checks a parsed YAML document against a Schema and builds the ConfigTree.
// Stops at the first problem with a one-line InputError naming the place
// (file:line, or the --set that introduced the value), the key, the value
// and what would be valid. Unknown keys are reported before anything else in
// their section, since a typo usually also makes a required key "missing".
#include "io/case/config_tree.hpp"
#include "io/case/schema.hpp"

#include <yaml-cpp/yaml.h>

#include <filesystem>
#include <map>
#include <memory>
#include <string>

namespace velarium::io {

class CaseValidator {
 public:
  // label: how messages name the file ("cases/roof.yaml"); baseDir: where
  // relative file names are looked up; overrides: dotted key -> "--set k=v",
  // so values that came from the command line are blamed on it.
  CaseValidator(std::string label, std::filesystem::path baseDir,
                std::map<std::string, std::string> overrides);

  std::shared_ptr<const ConfigTree> validate(const YAML::Node& root, const Schema& schema) const;

 private:
  struct Place {
    std::string path;    // "monitors[0].x"
    std::string dotted;  // "monitors.0.x", as --set spells it
    std::string where;   // "file:line"
  };

  std::shared_ptr<ConfigTree> section(const YAML::Node& node, const SectionSchema& schema,
                                      const Place& place) const;
  ConfigEntry value(const YAML::Node& node, const KeySpec& key, const Place& place, bool isDefault) const;
  double number(const YAML::Node& node, const KeySpec& key, const Place& place, const std::string& shown,
                bool integral) const;
  Place child(const Place& parent, const std::string& name, const YAML::Mark& mark) const;
  std::string where(const std::string& dotted, const YAML::Mark& mark) const;
  [[noreturn]] void fail(const Place& place, const std::string& shown, const std::string& reason) const;

  // Where else in the schema a key of this name lives ("fluid.dx"), "" if nowhere.
  std::string elsewhere(const std::string& name) const;

  std::string label_;
  std::filesystem::path baseDir_;
  mutable const SectionSchema* root_ = nullptr;  // set by validate(), for elsewhere()
  std::map<std::string, std::string> overrides_;
};

}  // namespace velarium::io
