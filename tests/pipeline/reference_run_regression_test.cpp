// `simchair run` on the bundled reference installation exactly as the
// README's first command runs it (every stage at its real settings, 30
// passages): what the run directory holds and how big it is (issue 15: under
// 30 MB by default, without losing a peak).
//
// - The whole directory is under 30 MB (30e6 bytes); the largest parts are
//   printed, so a change that grows the run shows where.
// - No peak is lost by writing fewer rows: a peak of a passage's
//   summary.json taken on the 1 ms sample grid is the extreme of its
//   timeseries.csv column, equal to the column's 6 printed significant digits
//   (relative 5e-6; absolute 1e-9 for quantities that are zero up to
//   rounding, e.g. 1e-12 N m of a moment that vanishes by symmetry). A peak
//   at an event instant (a contact's onset, a phase switch: summary.json
//   also evaluates the dense output on both sides of every event) lies
//   between samples, in no time series, and is at least the column's
//   extreme; how far it exceeds it is printed.
#include <gtest/gtest.h>

#include <algorithm>
#include <cmath>
#include <cstdint>
#include <filesystem>
#include <fstream>
#include <map>
#include <nlohmann/json.hpp>
#include <sstream>
#include <string>
#include <unistd.h>
#include <vector>

#include "tests/pipeline/command_runner.h"

namespace simchair {
namespace {

namespace fs = std::filesystem;
using testing::RunSimchair;
using testing::SourcePath;

constexpr std::uintmax_t kRunSizeLimit_bytes = 30'000'000;

class ReferenceRun : public ::testing::Test {
 protected:
  static void SetUpTestSuite() {
    out_ = fs::temp_directory_path() / ("simchair_reference_run_" + std::to_string(::getpid()));
    fs::remove_all(out_);
    result_ = RunSimchair("run " + SourcePath("data/reference/saloberkopf-like.toml") + " --out " + out_.string() +
                          " --jobs 2");
  }
  static void TearDownTestSuite() { fs::remove_all(out_); }
  static fs::path out_;
  static testing::CommandResult result_;
};
fs::path ReferenceRun::out_;
testing::CommandResult ReferenceRun::result_;

std::uintmax_t SizeOf(const fs::path& p) {
  if (fs::is_regular_file(p)) return fs::file_size(p);
  std::uintmax_t total = 0;
  for (const auto& e : fs::recursive_directory_iterator(p))
    if (e.is_regular_file()) total += e.file_size();
  return total;
}

TEST_F(ReferenceRun, TheRunDirectoryIsUnder30MegabytesByDefault) {
  ASSERT_EQ(result_.exit_code, 0) << result_.output;
  std::vector<std::pair<std::uintmax_t, std::string>> parts;
  for (const auto& e : fs::directory_iterator(out_)) parts.emplace_back(SizeOf(e.path()), e.path().filename().string());
  std::sort(parts.rbegin(), parts.rend());
  std::uintmax_t total = 0;
  for (const auto& [bytes, name] : parts) {
    std::printf("  %-12s %8.2f MB\n", name.c_str(), 1e-6 * static_cast<double>(bytes));
    total += bytes;
  }
  std::printf("  total        %8.2f MB (limit %.0f MB)\n", 1e-6 * static_cast<double>(total),
              1e-6 * static_cast<double>(kRunSizeLimit_bytes));
  EXPECT_LT(total, kRunSizeLimit_bytes);
}

// The column of `name` in a timeseries.csv (comment lines start with '#').
std::map<std::string, std::vector<double>> ReadColumns(const fs::path& file) {
  std::ifstream in(file);
  std::string line;
  std::vector<std::string> names;
  std::map<std::string, std::vector<double>> columns;
  while (std::getline(in, line)) {
    if (line.empty() || line[0] == '#') continue;
    std::istringstream cells(line);
    std::string cell;
    if (names.empty()) {
      while (std::getline(cells, cell, ',')) names.push_back(cell);
      continue;
    }
    for (std::size_t i = 0; std::getline(cells, cell, ','); ++i) columns[names.at(i)].push_back(std::stod(cell));
  }
  return columns;
}

TEST_F(ReferenceRun, EveryPeakOfEveryPassageIsInItsTimeseries) {
  ASSERT_EQ(result_.exit_code, 0) << result_.output;
  int passages = 0, peaks = 0, event_peaks = 0;
  double largest_event_excess = 0.0;
  for (const auto& run : fs::directory_iterator(out_ / "simulate")) {
    if (!fs::is_regular_file(run.path() / "summary.json")) continue;
    ++passages;
    std::ifstream in(run.path() / "summary.json");
    const nlohmann::json summary = nlohmann::json::parse(in);
    const auto columns = ReadColumns(run.path() / "timeseries.csv");
    for (const auto& [name, peak] : summary.at("peaks").items()) {
      const auto column = columns.find(name);
      if (column == columns.end()) continue;  // |C|, |M_C|: magnitudes, not columns
      const double value = peak.at("value").get<double>();
      const double t_ms = 1e3 * peak.at("t_s").get<double>();
      double extreme = 0.0;
      for (double v : column->second)
        if (std::abs(v) > std::abs(extreme)) extreme = v;
      const double rounding = 5e-6 * std::abs(value) + 1e-9;
      if (std::abs(t_ms - std::round(t_ms)) < 1e-6) {
        EXPECT_NEAR(extreme, value, rounding) << run.path().filename() << " " << name;
        ++peaks;
      } else {
        EXPECT_LE(std::abs(extreme), std::abs(value) + rounding) << run.path().filename() << " " << name;
        if (std::abs(value) > 1e-6)
          largest_event_excess = std::max(largest_event_excess, std::abs(value) / std::abs(extreme) - 1.0);
        ++event_peaks;
      }
    }
  }
  EXPECT_EQ(passages, 30);
  // 29 of the summary's peaks are columns of the timeseries (|C| and |M_C|
  // are not); most fall on the output grid, the rest at contact onsets and
  // phase switches, which the integrator stops at but the grid does not hold.
  EXPECT_GE(peaks + event_peaks, 30 * 29);
  EXPECT_GT(peaks, 10 * event_peaks);
  std::printf("  %d peaks on the sample grid of %d passages found in their timeseries.csv; %d at events, up to "
              "%.2f %% above the column's extreme\n",
              peaks, passages, event_peaks, 100.0 * largest_event_excess);
}

}  // namespace
}  // namespace simchair
