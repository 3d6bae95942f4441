#pragma once
// timeseries.csv: one column per named monitor, one row per output time.
//
// Consistency without a rename at the end: a long run's series should be
// readable (tail, plot) while it runs and must survive a crash. So the
// header appears atomically (AtomicFile) when the writer opens, and each row
// is then appended with a single write(2) of the complete line, so the file
// always ends with a whole row. resume() for a restarted run first cuts the
// rows after the checkpoint's time (again through AtomicFile), so the series
// of an interrupted and restarted run equals that of an uninterrupted one.
//
// Numbers are written in the shortest form that reads back exactly.
#include <filesystem>
#include <string>
#include <vector>

namespace velarium::io {

class TimeSeriesWriter {
 public:
  // Starts a new file (replacing an old one) with header "time,<columns...>".
  TimeSeriesWriter(std::filesystem::path file, std::vector<std::string> columns);
  // Continues an existing file after a restart: keeps the rows with time <=
  // lastTime and refuses a file whose header differs from the columns.
  static TimeSeriesWriter resume(std::filesystem::path file, std::vector<std::string> columns, double lastTime);
  ~TimeSeriesWriter();
  TimeSeriesWriter(TimeSeriesWriter&& other) noexcept;
  TimeSeriesWriter& operator=(TimeSeriesWriter&&) = delete;
  TimeSeriesWriter(const TimeSeriesWriter&) = delete;

  // values must match the columns in number (std::invalid_argument otherwise).
  void row(double time, const std::vector<double>& values);

  const std::vector<std::string>& columns() const { return columns_; }
  const std::filesystem::path& file() const { return file_; }
  // "time,a,b" with CSV quoting where a name needs it.
  static std::string header(const std::vector<std::string>& columns);

 private:
  struct Resume {};
  TimeSeriesWriter(Resume, std::filesystem::path file, std::vector<std::string> columns);
  void openForAppend();

  std::filesystem::path file_;
  std::vector<std::string> columns_;
  int fd_ = -1;
};

}  // namespace velarium::io
