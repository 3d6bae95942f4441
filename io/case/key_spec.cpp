#include "io/case/key_spec.hpp"

#include "io/case/section_schema.hpp"
#include "io/case/text.hpp"

#include <stdexcept>

namespace velarium::io {

std::string typeName(KeyType type) {
  switch (type) {
    case KeyType::Real: return "real";
    case KeyType::Integer: return "integer";
    case KeyType::Boolean: return "boolean";
    case KeyType::String: return "string";
    case KeyType::Choice: return "choice";
    case KeyType::Vector3: return "vector3";
    case KeyType::RealList: return "real list";
    case KeyType::File: return "file";
    case KeyType::Section: return "section";
    case KeyType::SectionList: return "list of sections";
  }
  return "?";
}

KeySpec::KeySpec(std::string name, KeyType type, std::string unit, std::string doc)
    : name_(std::move(name)), type_(type), unit_(std::move(unit)), doc_(std::move(doc)) {}

KeySpec::~KeySpec() = default;

KeySpec& KeySpec::required() {
  if (defaultNode_) throw std::logic_error("schema: key '" + name_ + "' cannot be required and have a default");
  required_ = true;
  return *this;
}

KeySpec& KeySpec::setDefault(YAML::Node node, std::string text) {
  if (required_) throw std::logic_error("schema: key '" + name_ + "' cannot be required and have a default");
  defaultNode_ = std::move(node);
  defaultText_ = std::move(text);
  return *this;
}

KeySpec& KeySpec::defaultValue(double value) {
  // Through our own formatting so the page shows 1.5e-05, not 17 digits.
  const std::string text = formatReal(value);
  return setDefault(YAML::Node(text), text);
}
KeySpec& KeySpec::defaultValue(int value) { return defaultValue(std::int64_t{value}); }
KeySpec& KeySpec::defaultValue(std::int64_t value) {
  if (type_ == KeyType::Real) return defaultValue(static_cast<double>(value));
  return setDefault(YAML::Node(std::to_string(value)), std::to_string(value));
}
KeySpec& KeySpec::defaultValue(bool value) {
  return setDefault(YAML::Node(value ? "true" : "false"), value ? "true" : "false");
}
KeySpec& KeySpec::defaultValue(const char* value) { return defaultValue(std::string(value)); }
KeySpec& KeySpec::defaultValue(const std::string& value) { return setDefault(YAML::Node(value), value); }
KeySpec& KeySpec::defaultValue(std::initializer_list<double> values) {
  return defaultValue(std::vector<double>(values));
}
KeySpec& KeySpec::defaultValue(const std::array<double, 3>& values) {
  return defaultValue(std::vector<double>(values.begin(), values.end()));
}
KeySpec& KeySpec::defaultValue(const std::vector<double>& values) {
  YAML::Node node(YAML::NodeType::Sequence);
  std::vector<std::string> parts;
  for (double v : values) {
    parts.push_back(formatReal(v));
    node.push_back(parts.back());
  }
  std::string text = "[";
  text += joinNames(parts);
  text += "]";
  return setDefault(node, text);
}

KeySpec& KeySpec::greaterThan(double bound) {
  lower_ = bound;
  lowerOpen_ = true;
  return *this;
}
KeySpec& KeySpec::atLeast(double bound) {
  lower_ = bound;
  lowerOpen_ = false;
  return *this;
}
KeySpec& KeySpec::lessThan(double bound) {
  upper_ = bound;
  upperOpen_ = true;
  return *this;
}
KeySpec& KeySpec::atMost(double bound) {
  upper_ = bound;
  upperOpen_ = false;
  return *this;
}
KeySpec& KeySpec::minSize(std::size_t count) {
  minSize_ = count;
  return *this;
}

// Strings are built by appending: GCC 12 warns (falsely, -Wrestrict) on
// "literal" + std::string temporaries.
std::string KeySpec::rangeText() const {
  std::string out;
  if (lower_ && upper_) {
    out += lowerOpen_ ? "(" : "[";
    out += formatReal(*lower_);
    out += ", ";
    out += formatReal(*upper_);
    out += upperOpen_ ? ")" : "]";
  } else if (lower_) {
    out += lowerOpen_ ? "> " : ">= ";
    out += formatReal(*lower_);
  } else if (upper_) {
    out += upperOpen_ ? "< " : "<= ";
    out += formatReal(*upper_);
  }
  return out;
}

std::string KeySpec::checkRange(double value) const {
  const bool lowOk = !lower_ || (lowerOpen_ ? value > *lower_ : value >= *lower_);
  const bool highOk = !upper_ || (upperOpen_ ? value < *upper_ : value <= *upper_);
  if (lowOk && highOk) return "";
  std::string out = lower_ && upper_ ? "must be in " : "must be ";
  out += rangeText();
  if (!unit_.empty()) {
    out += ' ';
    out += unit_;
  }
  return out;
}

std::string KeySpec::expectation() const {
  std::string in;
  if (!unit_.empty()) {
    in = " in ";
    in += unit_;
  }
  std::string out;
  switch (type_) {
    case KeyType::Real: out = "a real number"; out += in; break;
    case KeyType::Integer: out = "an integer"; out += in; break;
    case KeyType::Boolean: out = "true or false"; break;
    case KeyType::String: out = "a string"; break;
    case KeyType::Choice: out = "one of "; out += joinNames(choices_); break;
    case KeyType::Vector3: out = "a list of 3 real numbers"; out += in; out += ", e.g. [0, 0, 1]"; break;
    case KeyType::RealList: out = "a list of real numbers"; out += in; out += ", e.g. [1, 2.5]"; break;
    case KeyType::File: out = "a file name (relative to the case file's folder)"; break;
    case KeyType::Section: out = "a section (a map of keys)"; break;
    case KeyType::SectionList: out = "a list of sections (each item a map of keys, '- key: value')"; break;
  }
  return out;
}

}  // namespace velarium::io
