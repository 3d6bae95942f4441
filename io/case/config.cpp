#include "io/case/config.hpp"

#include "io/case/text.hpp"
#include "io/input_error.hpp"

#include <yaml-cpp/yaml.h>

#include <stdexcept>

namespace velarium::io {

namespace {

std::string describe(const ConfigTree& tree, std::string_view key) {
  return tree.path.empty() ? std::string(key) : tree.path + "." + std::string(key);
}

void emitTree(YAML::Emitter& out, const ConfigTree& tree);

void emitEntry(YAML::Emitter& out, const ConfigEntry& e) {
  struct Visitor {
    YAML::Emitter& out;
    void operator()(double v) { out << formatReal(v); }
    void operator()(std::int64_t v) { out << v; }
    void operator()(bool v) { out << (v ? "true" : "false"); }
    void operator()(const std::string& v) { out << v; }
    void operator()(const std::array<double, 3>& v) {
      out << YAML::Flow << YAML::BeginSeq;
      for (double x : v) out << formatReal(x);
      out << YAML::EndSeq;
    }
    void operator()(const std::vector<double>& v) {
      out << YAML::Flow << YAML::BeginSeq;
      for (double x : v) out << formatReal(x);
      out << YAML::EndSeq;
    }
    void operator()(const std::filesystem::path& v) { out << v.string(); }
    void operator()(const std::shared_ptr<const ConfigTree>& v) { emitTree(out, *v); }
    void operator()(const std::vector<std::shared_ptr<const ConfigTree>>& v) {
      out << YAML::BeginSeq;
      for (const auto& item : v) emitTree(out, *item);
      out << YAML::EndSeq;
    }
  };
  std::visit(Visitor{out}, e.value);
}

void emitTree(YAML::Emitter& out, const ConfigTree& tree) {
  out << YAML::BeginMap;
  for (const auto& e : tree.entries) {
    out << YAML::Key << e.name << YAML::Value;
    emitEntry(out, e);
  }
  out << YAML::EndMap;
}

}  // namespace

Config::Config(std::shared_ptr<const ConfigTree> tree) : tree_(std::move(tree)) {}

const ConfigEntry& Config::entry(std::string_view key) const {
  const ConfigEntry* e = tree_->find(key);
  if (!e) {
    throw std::logic_error("config: '" + describe(*tree_, key) +
                           "' is absent (undeclared, or optional: ask has() first)");
  }
  return *e;
}

const ConfigEntry& Config::entry(std::string_view key, KeyType expected) const {
  const ConfigEntry& e = entry(key);
  const bool stringLike = expected == KeyType::String && e.type == KeyType::Choice;
  if (e.type != expected && !stringLike) {
    throw std::logic_error("config: '" + e.path + "' is a " + typeName(e.type) + ", not a " +
                           typeName(expected));
  }
  return e;
}

Config Config::section(std::string_view key) const {
  return Config(std::get<std::shared_ptr<const ConfigTree>>(entry(key, KeyType::Section).value));
}

std::vector<Config> Config::list(std::string_view key) const {
  std::vector<Config> items;
  for (const auto& t :
       std::get<std::vector<std::shared_ptr<const ConfigTree>>>(entry(key, KeyType::SectionList).value))
    items.emplace_back(t);
  return items;
}

bool Config::has(std::string_view key) const { return tree_->find(key) != nullptr; }

double Config::real(std::string_view key) const { return std::get<double>(entry(key, KeyType::Real).value); }
std::int64_t Config::integer(std::string_view key) const {
  return std::get<std::int64_t>(entry(key, KeyType::Integer).value);
}
bool Config::boolean(std::string_view key) const { return std::get<bool>(entry(key, KeyType::Boolean).value); }
const std::string& Config::string(std::string_view key) const {
  return std::get<std::string>(entry(key, KeyType::String).value);
}
std::array<double, 3> Config::vector3(std::string_view key) const {
  return std::get<std::array<double, 3>>(entry(key, KeyType::Vector3).value);
}
const std::vector<double>& Config::realList(std::string_view key) const {
  return std::get<std::vector<double>>(entry(key, KeyType::RealList).value);
}
const std::filesystem::path& Config::path(std::string_view key) const {
  return std::get<std::filesystem::path>(entry(key, KeyType::File).value);
}

std::vector<std::string> Config::keys() const {
  std::vector<std::string> names;
  for (const auto& e : tree_->entries) names.push_back(e.name);
  return names;
}

const std::string& Config::where(std::string_view key) const { return entry(key).where; }

void Config::fail(std::string_view key, std::string_view reason) const {
  const ConfigEntry& e = entry(key);
  std::string message = e.where + ": " + e.path;
  if (!e.shown.empty()) message += " = " + e.shown;
  throw InputError(message + ": " + std::string(reason));
}

void Config::fail(std::string_view reason) const {
  const std::string what = tree_->path.empty() ? "" : tree_->path + ": ";
  throw InputError(tree_->where + ": " + what + std::string(reason));
}

std::string Config::toYaml() const {
  YAML::Emitter out;
  emitTree(out, *tree_);
  return std::string(out.c_str()) + "\n";
}

}  // namespace velarium::io
