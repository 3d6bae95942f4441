#include "io/output/time_series_writer.hpp"

#include "io/case/text.hpp"
#include "io/output/atomic_file.hpp"

#include <fcntl.h>
#include <unistd.h>

#include <cerrno>
#include <cmath>
#include <cstring>
#include <fstream>
#include <stdexcept>

namespace velarium::io {

namespace {

std::string quoted(const std::string& name) {
  if (name.find_first_of(",\"\n") == std::string::npos) return name;
  std::string out = "\"";
  for (char c : name) {
    if (c == '"') out += '"';
    out += c;
  }
  out += '"';
  return out;
}

std::string number(double v) { return std::isfinite(v) ? formatReal(v) : (std::isnan(v) ? "nan" : (v > 0 ? "inf" : "-inf")); }

}  // namespace

std::string TimeSeriesWriter::header(const std::vector<std::string>& columns) {
  std::string line = "time";
  for (const auto& c : columns) {
    line += ',';
    line += quoted(c);
  }
  return line;
}

TimeSeriesWriter::TimeSeriesWriter(std::filesystem::path file, std::vector<std::string> columns)
    : file_(std::move(file)), columns_(std::move(columns)) {
  AtomicFile out(file_);
  out << header(columns_) << "\n";
  out.commit();
  openForAppend();
}

TimeSeriesWriter::TimeSeriesWriter(Resume, std::filesystem::path file, std::vector<std::string> columns)
    : file_(std::move(file)), columns_(std::move(columns)) {}

TimeSeriesWriter TimeSeriesWriter::resume(std::filesystem::path file, std::vector<std::string> columns,
                                          double lastTime) {
  std::ifstream in(file);
  if (!in) return TimeSeriesWriter(std::move(file), std::move(columns));  // nothing to continue
  std::string line;
  std::getline(in, line);
  if (line != header(columns))
    throw std::runtime_error(file.string() + ": columns differ from this run's monitors (file has '" + line +
                             "', run has '" + header(columns) + "'); use a new output folder");
  AtomicFile out(file);
  out << line << "\n";
  while (std::getline(in, line)) {
    // A row without its newline (a crash mid-write) or past the checkpoint goes.
    if (in.eof()) break;
    const double t = std::strtod(line.c_str(), nullptr);
    if (t > lastTime) break;
    out << line << "\n";
  }
  in.close();
  out.commit();
  TimeSeriesWriter writer(Resume{}, std::move(file), std::move(columns));
  writer.openForAppend();
  return writer;
}

void TimeSeriesWriter::openForAppend() {
  fd_ = ::open(file_.c_str(), O_WRONLY | O_APPEND | O_CLOEXEC);
  if (fd_ < 0) throw std::runtime_error("cannot open " + file_.string() + ": " + std::strerror(errno));
}

TimeSeriesWriter::~TimeSeriesWriter() {
  if (fd_ >= 0) ::close(fd_);
}

TimeSeriesWriter::TimeSeriesWriter(TimeSeriesWriter&& other) noexcept
    : file_(std::move(other.file_)), columns_(std::move(other.columns_)), fd_(other.fd_) {
  other.fd_ = -1;
}

void TimeSeriesWriter::row(double time, const std::vector<double>& values) {
  if (values.size() != columns_.size())
    throw std::invalid_argument("timeseries: " + std::to_string(values.size()) + " values for " +
                                std::to_string(columns_.size()) + " columns");
  std::string line = number(time);
  for (double v : values) {
    line += ',';
    line += number(v);
  }
  line += '\n';
  // One write of the whole line: readers never see half a row.
  std::size_t done = 0;
  while (done < line.size()) {
    const ssize_t n = ::write(fd_, line.data() + done, line.size() - done);
    if (n < 0 && errno == EINTR) continue;
    if (n < 0) throw std::runtime_error("cannot write " + file_.string() + ": " + std::strerror(errno));
    done += static_cast<std::size_t>(n);
  }
}

}  // namespace velarium::io
