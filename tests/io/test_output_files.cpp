// Output files: atomic publication, the output folder, summary.json,
// timeseries.csv (including resume after a restart), progress lines.
#include "io/input_error.hpp"
#include "io/output/atomic_file.hpp"
#include "io/output/output_directory.hpp"
#include "io/output/progress.hpp"
#include "io/output/summary_json.hpp"
#include "io/output/time_series_writer.hpp"

#include <gmock/gmock.h>
#include <gtest/gtest.h>
#include <nlohmann/json.hpp>
#include <unistd.h>

#include <cmath>
#include <fstream>
#include <sstream>

using ::testing::HasSubstr;

namespace velarium::io::test {

namespace {

std::filesystem::path folder() {
  const auto* info = ::testing::UnitTest::GetInstance()->current_test_info();
  auto dir = std::filesystem::current_path() / "io_output_tmp" /
             (std::string(info->test_suite_name()) + "." + info->name());
  std::filesystem::remove_all(dir);
  std::filesystem::create_directories(dir);
  return dir;
}

std::string slurp(const std::filesystem::path& file) {
  std::ifstream in(file);
  std::ostringstream s;
  s << in.rdbuf();
  return s.str();
}

}  // namespace

TEST(AtomicFile, AppearsOnlyOnCommit) {
  const auto target = folder() / "summary.json";
  AtomicFile file(target);
  file << "{}\n";
  EXPECT_FALSE(std::filesystem::exists(target));
  EXPECT_TRUE(std::filesystem::exists(file.temporary()));
  EXPECT_THAT(file.temporary().string(), HasSubstr("summary.json.tmp." + std::to_string(::getpid())));
  file.commit();
  EXPECT_TRUE(std::filesystem::exists(target));
  EXPECT_FALSE(std::filesystem::exists(file.temporary()));
  EXPECT_EQ(slurp(target), "{}\n");
}

TEST(AtomicFile, AbandonedWriteKeepsTheOldFileAndLeavesNoTemporary) {
  const auto target = folder() / "data.txt";
  std::ofstream(target) << "old\n";
  std::filesystem::path temporary;
  try {
    AtomicFile file(target);
    temporary = file.temporary();
    file << "half of the new con";
    throw std::runtime_error("interrupted");
  } catch (const std::runtime_error&) {
  }
  EXPECT_EQ(slurp(target), "old\n");
  EXPECT_FALSE(std::filesystem::exists(temporary));
}

TEST(OutputDirectory, CreatesNestedFoldersAndRefusesAFile) {
  const auto base = folder();
  const OutputDirectory out(base / "a" / "b");
  EXPECT_TRUE(std::filesystem::is_directory(base / "a" / "b"));
  EXPECT_EQ(out.file("summary.json"), base / "a" / "b" / "summary.json");
  EXPECT_TRUE(std::filesystem::is_directory(out.folder("fields")));
  std::ofstream(base / "plain") << "x";
  EXPECT_THROW(OutputDirectory(base / "plain"), InputError);
}

TEST(SummaryJson, NestsDottedKeysAndKeepsOrder) {
  const auto file = folder() / "summary.json";
  SummaryJson summary;
  summary.set("case", "roof.yaml").set("cells", std::int64_t{1} << 40).set("mlups", 123.5);
  summary.set("monitors.lift", 1.25).set("monitors.tip_u", NAN).set("converged", true);
  summary.set("profile", std::vector<double>{1, 2});
  summary.write(file);
  const auto json = nlohmann::json::parse(slurp(file));
  EXPECT_EQ(json["case"], "roof.yaml");
  EXPECT_EQ(json["cells"].get<std::int64_t>(), std::int64_t{1} << 40);
  EXPECT_DOUBLE_EQ(json["monitors"]["lift"].get<double>(), 1.25);
  EXPECT_TRUE(json["monitors"]["tip_u"].is_null());
  EXPECT_EQ(json["profile"].size(), 2u);
  EXPECT_LT(summary.text().find("\"case\""), summary.text().find("\"mlups\""));
}

TEST(TimeSeriesWriter, HeaderThenOneExactRowPerCall) {
  const auto file = folder() / "timeseries.csv";
  {
    TimeSeriesWriter series(file, {"lift", "tip,u"});
    series.row(0.1, {1.0 / 3.0, -2});
    EXPECT_EQ(slurp(file), "time,lift,\"tip,u\"\n0.1,0.3333333333333333,-2\n");  // visible at once
    series.row(0.2, {4, 5});
    EXPECT_THROW(series.row(0.3, {1}), std::invalid_argument);
  }
  EXPECT_EQ(slurp(file), "time,lift,\"tip,u\"\n0.1,0.3333333333333333,-2\n0.2,4,5\n");
}

TEST(TimeSeriesWriter, ResumeDropsRowsAfterTheCheckpointAndAHalfRow) {
  const auto file = folder() / "timeseries.csv";
  std::ofstream(file) << "time,lift\n0.1,1\n0.2,2\n0.3,3\n0.4,4";
  {
    auto series = TimeSeriesWriter::resume(file, {"lift"}, 0.2);
    series.row(0.3, {30});
  }
  EXPECT_EQ(slurp(file), "time,lift\n0.1,1\n0.2,2\n0.3,30\n");
  EXPECT_THROW(TimeSeriesWriter::resume(file, {"drag"}, 0.2), std::runtime_error);
}

TEST(Progress, LogLinesAreThrottled) {
  std::ostringstream out;
  double now = 0;
  ProgressOptions options;
  options.totalSteps = 100;
  options.cellsPerStep = 1e6;
  options.out = &out;
  options.terminal = 0;
  options.clock = [&] { return now; };
  Progress progress(options);
  for (int step = 1; step <= 100; ++step) {
    now = (step - 1) * 0.5;  // 2 steps per second of wall time
    progress.update(step, step * 1e-3, {Progress::field("iterations", 3)});
  }
  progress.finish(100, 0.1);
  const std::string text = out.str();
  // First step, then every 5 s (10 steps), and the last: 11 lines plus the summary.
  EXPECT_EQ(std::count(text.begin(), text.end(), '\n'), 12);
  EXPECT_EQ(text.find('\r'), std::string::npos);
  EXPECT_THAT(text, HasSubstr("step 11/100 (11.0%)  t = 0.011 s  wall 0:05  ETA 0:45  2.0 MLUPS  iterations 3\n"));
  EXPECT_THAT(text, HasSubstr("done: 100 steps"));
}

TEST(Progress, TerminalRewritesOneLine) {
  std::ostringstream out;
  double now = 0;
  ProgressOptions options;
  options.totalSteps = 10;
  options.out = &out;
  options.terminal = 1;
  options.clock = [&] { return now; };
  Progress progress(options);
  for (int step = 1; step <= 10; ++step) {
    now = step * 0.1;
    progress.update(step, step);
  }
  progress.finish(10, 10);
  const std::string text = out.str();
  EXPECT_EQ(std::count(text.begin(), text.end(), '\r'), 4);  // steps 1, 4, 7 (0.25 s apart) and the last
  EXPECT_EQ(std::count(text.begin(), text.end(), '\n'), 2);
}

TEST(Progress, Durations) {
  EXPECT_EQ(Progress::duration(65), "1:05");
  EXPECT_EQ(Progress::duration(3723), "1:02:03");
  EXPECT_EQ(Progress::duration(2 * 86400 + 3600), "2 d 01:00");
  EXPECT_EQ(Progress::duration(NAN), "--:--");
}

}  // namespace velarium::io::test
