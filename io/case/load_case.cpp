#include "io/case/load_case.hpp"

#include "io/case/case_validator.hpp"
#include "io/input_error.hpp"

#include <yaml-cpp/yaml.h>

#include <cerrno>
#include <cstring>
#include <fstream>
#include <map>
#include <sstream>

namespace velarium::io {

namespace {

std::vector<std::string> split(const std::string& text, char separator) {
  std::vector<std::string> parts;
  std::size_t start = 0;
  for (std::size_t pos; (pos = text.find(separator, start)) != std::string::npos; start = pos + 1)
    parts.push_back(text.substr(start, pos - start));
  parts.push_back(text.substr(start));
  return parts;
}

bool isIndex(const std::string& s) {
  return !s.empty() && s.find_first_not_of("0123456789") == std::string::npos;
}

// Puts one `key.path=value` into the document; returns the dotted key.
// Unknown keys are left to the validator, which reports them like any other.
std::string applyOverride(YAML::Node& root, const std::string& option) {
  const std::string blame = "--set " + option;
  const auto eq = option.find('=');
  if (eq == std::string::npos || eq == 0)
    throw InputError(blame + ": expected key.path=value, e.g. --set fluid.dx=0.01");
  const std::string key = option.substr(0, eq);
  YAML::Node value;
  try {
    value = YAML::Load(option.substr(eq + 1));
  } catch (const YAML::Exception& e) {
    throw InputError(blame + ": the value is not valid YAML: " + e.msg);
  }
  const auto parts = split(key, '.');
  YAML::Node current(root);  // reset() below rebinds; operator= would copy values
  std::string walked;
  for (std::size_t i = 0; i < parts.size(); ++i) {
    const std::string& part = parts[i];
    if (part.empty()) throw InputError(blame + ": empty name in key '" + key + "'");
    const bool last = i + 1 == parts.size();
    if (current.IsSequence()) {
      if (!isIndex(part) || std::stoul(part) >= current.size())
        throw InputError(blame + ": '" + walked + "' is a list of " + std::to_string(current.size()) +
                         " items; address one as " + walked + ".0 to " + walked + "." +
                         std::to_string(current.size() ? current.size() - 1 : 0));
      const std::size_t index = std::stoul(part);
      if (last) current[index] = value;
      else current.reset(current[index]);
    } else if (current.IsMap() || current.IsNull() || !current.IsDefined()) {
      if (last) current[part] = value;
      else current.reset(current[part]);
    } else {
      throw InputError(blame + ": '" + walked + "' is a value, not a section");
    }
    walked += (walked.empty() ? "" : ".") + part;
  }
  return key;
}

Config load(const std::string& text, const std::string& label, const Schema& schema,
            const std::vector<std::string>& overrides, const std::filesystem::path& baseDir) {
  YAML::Node root;
  try {
    root = YAML::Load(text);
  } catch (const YAML::ParserException& e) {
    throw InputError(label + ":" + std::to_string(e.mark.line + 1) + ": malformed YAML: " + e.msg);
  } catch (const YAML::Exception& e) {
    throw InputError(label + ": malformed YAML: " + e.msg);
  }
  if (root.IsDefined() && !root.IsNull() && !root.IsMap())
    throw InputError(label + ":1: a case file is a map of sections (fluid:, output:, ...)");
  std::map<std::string, std::string> blamed;
  for (const auto& option : overrides) blamed[applyOverride(root, option)] = "--set " + option;
  return Config(CaseValidator(label, baseDir, std::move(blamed)).validate(root, schema));
}

}  // namespace

Config loadCase(const std::filesystem::path& file, const Schema& schema,
                const std::vector<std::string>& overrides) {
  std::error_code ec;
  if (std::filesystem::is_directory(file, ec))
    throw InputError(file.string() + ": is a folder; give the case file (a .yaml) inside it");
  std::ifstream in(file);
  if (!in) throw InputError(file.string() + ": cannot read the case file: " + std::strerror(errno));
  std::ostringstream text;
  text << in.rdbuf();
  const std::filesystem::path base = file.has_parent_path() ? file.parent_path() : std::filesystem::path(".");
  return load(text.str(), file.string(), schema, overrides, base);
}

Config loadCaseText(std::string_view yaml, std::string_view label, const Schema& schema,
                    const std::vector<std::string>& overrides, const std::filesystem::path& baseDir) {
  return load(std::string(yaml), std::string(label), schema, overrides, baseDir);
}

}  // namespace velarium::io
