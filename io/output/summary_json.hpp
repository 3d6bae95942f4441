#pragma once
// summary.json: the run's headline numbers (case, cells, steps, wall time,
// MLUPS, final monitor values) for scripts and CI to read. Keys with dots
// nest: set("monitors.lift", 1.2) gives {"monitors": {"lift": 1.2}}.
// The JSON library stays inside the .cpp, out of every includer's compile.
#include <cstdint>
#include <filesystem>
#include <memory>
#include <string>
#include <string_view>
#include <vector>

namespace velarium::io {

class SummaryJson {
 public:
  SummaryJson();
  ~SummaryJson();
  SummaryJson(SummaryJson&&) noexcept;
  SummaryJson& operator=(SummaryJson&&) noexcept;

  // A later set() of the same key replaces the value. Non-finite reals are
  // written as null: JSON has no NaN, and a diverged run must still report.
  SummaryJson& set(std::string_view key, double value);
  SummaryJson& set(std::string_view key, std::int64_t value);
  SummaryJson& set(std::string_view key, int value) { return set(key, std::int64_t{value}); }
  SummaryJson& set(std::string_view key, bool value);
  SummaryJson& set(std::string_view key, std::string_view value);
  SummaryJson& set(std::string_view key, const char* value) { return set(key, std::string_view(value)); }
  SummaryJson& set(std::string_view key, const std::vector<double>& values);

  std::string text() const;  // pretty-printed, keys in the order first set
  // Written through AtomicFile; call on one rank only.
  void write(const std::filesystem::path& file) const;

 private:
  struct Impl;
  std::unique_ptr<Impl> impl_;
};

}  // namespace velarium::io
