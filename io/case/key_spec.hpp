#pragma once
// One documented key of a case-file section: its type, SI unit, allowed
// range, default (or required) and a doc string. The same object drives
// validation and the generated reference page, so the two cannot disagree.
#include <yaml-cpp/yaml.h>

#include <array>
#include <cstdint>
#include <initializer_list>
#include <memory>
#include <optional>
#include <string>
#include <vector>

namespace velarium::io {

class SectionSchema;

enum class KeyType { Real, Integer, Boolean, String, Choice, Vector3, RealList, File, Section, SectionList };

// "real", "integer", ... as the reference page and the messages say it.
std::string typeName(KeyType type);

class KeySpec {
 public:
  KeySpec(std::string name, KeyType type, std::string unit, std::string doc);
  ~KeySpec();
  KeySpec(const KeySpec&) = delete;
  KeySpec& operator=(const KeySpec&) = delete;

  // A key without required() and without a default is optional: Config::has()
  // tells whether the case gave it.
  KeySpec& required();
  KeySpec& defaultValue(double value);
  KeySpec& defaultValue(int value);
  KeySpec& defaultValue(std::int64_t value);
  KeySpec& defaultValue(bool value);
  KeySpec& defaultValue(const char* value);
  KeySpec& defaultValue(const std::string& value);
  KeySpec& defaultValue(std::initializer_list<double> values);
  KeySpec& defaultValue(const std::vector<double>& values);
  KeySpec& defaultValue(const std::array<double, 3>& values);

  // Bounds on numbers (each element for vector3 and real lists).
  KeySpec& greaterThan(double bound);
  KeySpec& atLeast(double bound);
  KeySpec& lessThan(double bound);
  KeySpec& atMost(double bound);
  // Lists: fewest elements accepted.
  KeySpec& minSize(std::size_t count);

  const std::string& name() const { return name_; }
  KeyType type() const { return type_; }
  const std::string& unit() const { return unit_; }
  const std::string& doc() const { return doc_; }
  bool isRequired() const { return required_; }
  bool hasDefault() const { return defaultNode_.has_value(); }
  const YAML::Node& defaultNode() const { return *defaultNode_; }
  const std::string& defaultText() const { return defaultText_; }
  const std::vector<std::string>& choices() const { return choices_; }
  std::size_t minimumSize() const { return minSize_; }

  // "" when the number is acceptable, else the reason, e.g. "must be > 0 m".
  std::string checkRange(double value) const;
  // "> 0", "[0, 1)", "" when unbounded.
  std::string rangeText() const;
  // "a real in m", "one of D3Q19, D3Q27", ... for messages.
  std::string expectation() const;

  // Sections and lists of sections carry the schema of their contents.
  SectionSchema& child() const { return *child_; }

 private:
  friend class SectionSchema;
  KeySpec& setDefault(YAML::Node node, std::string text);

  std::string name_;
  KeyType type_;
  std::string unit_;
  std::string doc_;
  bool required_ = false;
  std::optional<YAML::Node> defaultNode_;
  std::string defaultText_;
  std::optional<double> lower_, upper_;
  bool lowerOpen_ = false, upperOpen_ = false;
  std::size_t minSize_ = 0;
  std::vector<std::string> choices_;
  std::unique_ptr<SectionSchema> child_;
};

}  // namespace velarium::io
