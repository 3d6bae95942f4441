#include "io/output/summary_json.hpp"

#include "io/output/atomic_file.hpp"

#include <nlohmann/json.hpp>

#include <cmath>

namespace velarium::io {

// ordered_json keeps keys in the order they were set, which reads better
// than alphabetical (case first, then sizes, then results).
struct SummaryJson::Impl {
  nlohmann::ordered_json root = nlohmann::ordered_json::object();

  nlohmann::ordered_json& at(std::string_view key) {
    nlohmann::ordered_json* node = &root;
    std::size_t start = 0;
    for (std::size_t dot; (dot = key.find('.', start)) != std::string_view::npos; start = dot + 1) {
      auto& next = (*node)[std::string(key.substr(start, dot - start))];
      if (!next.is_object()) next = nlohmann::ordered_json::object();
      node = &next;
    }
    return (*node)[std::string(key.substr(start))];
  }
};

SummaryJson::SummaryJson() : impl_(std::make_unique<Impl>()) {}
SummaryJson::~SummaryJson() = default;
SummaryJson::SummaryJson(SummaryJson&&) noexcept = default;
SummaryJson& SummaryJson::operator=(SummaryJson&&) noexcept = default;

SummaryJson& SummaryJson::set(std::string_view key, double value) {
  if (std::isfinite(value)) impl_->at(key) = value;
  else impl_->at(key) = nullptr;
  return *this;
}
SummaryJson& SummaryJson::set(std::string_view key, std::int64_t value) {
  impl_->at(key) = value;
  return *this;
}
SummaryJson& SummaryJson::set(std::string_view key, bool value) {
  impl_->at(key) = value;
  return *this;
}
SummaryJson& SummaryJson::set(std::string_view key, std::string_view value) {
  impl_->at(key) = std::string(value);
  return *this;
}
SummaryJson& SummaryJson::set(std::string_view key, const std::vector<double>& values) {
  auto array = nlohmann::ordered_json::array();
  for (double v : values) {
    if (std::isfinite(v)) array.push_back(v);
    else array.push_back(nullptr);
  }
  impl_->at(key) = std::move(array);
  return *this;
}

std::string SummaryJson::text() const { return impl_->root.dump(2) + "\n"; }

void SummaryJson::write(const std::filesystem::path& file) const {
  AtomicFile out(file);
  out << text();
  out.commit();
}

}  // namespace velarium::io
