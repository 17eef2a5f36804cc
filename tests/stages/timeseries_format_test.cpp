// --timeseries-format csv|csv.gz|mat (stages/timeseries_file.h): each file
// read back by a reader that is not ours and compared with timeseries.csv.
//   csv.gz: zcat (GNU gzip, not zlib) gives timeseries.csv byte for byte.
//   mat:    h5py (tests/tools/read_mat_with_h5py.py) reads the full doubles;
//           each equals the csv's value at its kTimeseriesSignificantDigits
//           (6) digits to within half a unit of the last digit:
//           |mat - csv| <= 0.5 10^(1-digits) |csv|.
#include "stages/timeseries_file.h"

#include <gtest/gtest.h>
#include <sys/wait.h>
#include <unistd.h>

#include <algorithm>
#include <cmath>
#include <cstdio>
#include <fstream>
#include <map>
#include <sstream>

#include "core/error.h"
#include "stages/simulate_stage.h"
#include "tests/dynamics/dynamics_test_support.h"

namespace simchair::timeseries_format_test {
namespace {

namespace fs = std::filesystem;

std::string Slurp(const fs::path& file) {
  std::ifstream in(file, std::ios::binary);
  return {std::istreambuf_iterator<char>(in), std::istreambuf_iterator<char>()};
}

std::pair<int, std::string> Shell(const std::string& command) {
  std::string output;
  FILE* pipe = ::popen(command.c_str(), "r");
  if (pipe == nullptr) return {-1, ""};
  char buffer[4096];
  std::size_t n;
  while ((n = std::fread(buffer, 1, sizeof(buffer), pipe)) > 0) output.append(buffer, n);
  const int status = ::pclose(pipe);
  return {WIFEXITED(status) ? WEXITSTATUS(status) : -1, output};
}

std::vector<std::string> SplitCommas(const std::string& line) {
  std::vector<std::string> cells;
  std::stringstream s(line);
  for (std::string cell; std::getline(s, cell, ',');) cells.push_back(cell);
  return cells;
}

// Columns of a CSV-like text: "# key: value" lines into `metadata`, a header, numbers.
struct Columns {
  std::map<std::string, std::string> metadata;
  std::vector<std::string> names;
  std::vector<std::string> units;  // the reader's second line (MAT only)
  std::map<std::string, std::vector<double>> values;
};

Columns ParseColumns(const std::string& text, bool with_units) {
  Columns c;
  std::stringstream in(text);
  for (std::string line; std::getline(in, line);) {
    if (line.empty()) continue;
    if (line[0] == '#') {
      const auto colon = line.find(": ");
      if (colon != std::string::npos) c.metadata[line.substr(2, colon - 2)] = line.substr(colon + 2);
      continue;
    }
    const std::vector<std::string> cells = SplitCommas(line);
    if (c.names.empty()) {
      c.names = cells;
    } else if (with_units && c.units.empty()) {
      c.units = cells;
    } else {
      EXPECT_EQ(cells.size(), c.names.size()) << line;
      for (std::size_t i = 0; i < cells.size() && i < c.names.size(); ++i) c.values[c.names[i]].push_back(std::stod(cells[i]));
    }
  }
  return c;
}

class TimeseriesFormatTest : public ::testing::Test {
 protected:
  static void SetUpTestSuite() {
    dir_ = new fs::path(fs::temp_directory_path() / ("simchair_timeseries_format_" + std::to_string(::getpid())));
    fs::remove_all(*dir_);
    const Installation installation = LoadInstallation(testing::ReferenceInstallationFile());
    const Log log(Log::Level::kQuiet);
    for (const TimeseriesFormat format : {TimeseriesFormat::kCsv, TimeseriesFormat::kCsvGz, TimeseriesFormat::kMat}) {
      SimulateOptions options = testing::WithReferenceTables(SimulateOptions{});
      options.load_case_id = 6;
      options.speed_m_per_s = 2.6;
      options.write_plots = false;
      options.timeseries_format = format;
      RunSimulateStage(installation, options, *dir_ / TimeseriesFormatName(format), log);
    }
  }
  static void TearDownTestSuite() {
    fs::remove_all(*dir_);
    delete dir_;
  }
  static fs::path* dir_;
};
fs::path* TimeseriesFormatTest::dir_ = nullptr;

TEST_F(TimeseriesFormatTest, EachFormatWritesOnlyItsFile) {
  EXPECT_EQ(SimulateOptions{}.timeseries_format, TimeseriesFormat::kCsv);  // the default stays csv
  for (const char* format : {"csv", "csv.gz", "mat"}) {
    for (const char* name : {"timeseries.csv", "timeseries.csv.gz", "timeseries.mat"})
      EXPECT_EQ(fs::exists(*dir_ / format / name), std::string("timeseries.") + format == name) << format << " " << name;
    EXPECT_TRUE(fs::exists(*dir_ / format / "summary.json"));
    for (const auto& entry : fs::directory_iterator(*dir_ / format))  // no temporary left
      EXPECT_EQ(entry.path().filename().string().find(".tmp."), std::string::npos) << entry.path();
  }
}

TEST_F(TimeseriesFormatTest, CsvGzIsTheCsvTextByteForByte) {
  const auto [status, text] = Shell("zcat '" + (*dir_ / "csv.gz" / "timeseries.csv.gz").string() + "'");
  ASSERT_EQ(status, 0);
  const std::string csv = Slurp(*dir_ / "csv" / "timeseries.csv");
  ASSERT_GT(csv.size(), 1000u);
  EXPECT_TRUE(text == csv) << "zcat gave " << text.size() << " bytes, timeseries.csv has " << csv.size();
  EXPECT_LT(fs::file_size(*dir_ / "csv.gz" / "timeseries.csv.gz"), csv.size() / 2);
}

TEST_F(TimeseriesFormatTest, MatReadByH5pyEqualsTheCsv) {
  const auto [status, text] = Shell("/usr/bin/python3 '" SIMCHAIR_SOURCE_DIR "/tests/tools/read_mat_with_h5py.py' '" +
                                    (*dir_ / "mat" / "timeseries.mat").string() + "' 2>&1");
  ASSERT_EQ(status, 0) << "the h5py reader failed (python3-h5py is in scripts/install-deps.sh):\n" << text;
  const Columns mat = ParseColumns(text, true);
  const Columns csv = ParseColumns(Slurp(*dir_ / "csv" / "timeseries.csv"), false);
  EXPECT_EQ(mat.metadata.at("header").rfind("MATLAB 7.3 MAT-file", 0), 0u) << mat.metadata.at("header");
  EXPECT_EQ(mat.metadata.at("metadata.producer"), "simchair simulate");
  EXPECT_EQ(mat.metadata.at("metadata.input_hash"), csv.metadata.at("input_hash"));
  EXPECT_EQ(mat.metadata.at("metadata.load_case"), "6");
  EXPECT_EQ(mat.metadata.at("metadata.rows"), csv.metadata.at("rows"));
  // Issue 25 item 10: the MAT metadata said significant_digits 6 of full doubles.
  EXPECT_EQ(csv.metadata.count("significant_digits"), 1u);
  EXPECT_EQ(mat.metadata.count("metadata.significant_digits"), 0u);
  // Every csv column is one MAT variable, with the unit of its name.
  std::vector<std::string> a = mat.names, b = csv.names;
  std::sort(a.begin(), a.end());
  std::sort(b.begin(), b.end());
  ASSERT_EQ(a, b);
  ASSERT_EQ(mat.units.size(), mat.names.size());
  std::map<std::string, std::string> unit;
  for (std::size_t i = 0; i < mat.names.size(); ++i) unit[mat.names[i]] = mat.units[i];
  const std::map<std::string, std::string> expected = {
      {"t_s", "s"},          {"s_m", "m"},         {"phase", "1"},       {"phi_rad", "rad"},
      {"phi_dot_rad_s", "rad/s"}, {"phi_ddot_rad_s2", "rad/s^2"}, {"C_x_N", "N"}, {"MC_y_Nm", "N*m"},
      {"energy_J", "J"},     {"hold_down_contact", "1"}, {"guide_ring_depth_m", "m"}};
  for (const auto& [name, u] : expected) EXPECT_EQ(unit.at(name), u) << name;
  // The numbers: full doubles against the csv's rounded ones (half a unit of
  // the last digit, relative; 1e-12 of it for the decimal-to-binary step).
  const double half_unit = 0.5 * std::pow(10.0, 1 - kTimeseriesSignificantDigits) * (1.0 + 1e-12);
  const std::size_t rows = std::stoul(csv.metadata.at("rows"));
  std::size_t compared = 0, differing = 0;
  for (const std::string& name : csv.names) {
    const std::vector<double>& x = mat.values.at(name);
    const std::vector<double>& y = csv.values.at(name);
    ASSERT_EQ(x.size(), rows) << name;
    ASSERT_EQ(y.size(), rows) << name;
    for (std::size_t r = 0; r < rows; ++r) {
      ++compared;
      if (x[r] != y[r]) ++differing;
      EXPECT_LE(std::abs(x[r] - y[r]), half_unit * std::abs(y[r])) << name << " row " << r << ": mat " << x[r] << ", csv " << y[r];
    }
  }
  EXPECT_GT(compared, 1000u);
  // The MAT file holds more digits than the csv: some values differ in the 10th digit.
  EXPECT_GT(differing, 0u);
}

TEST(TimeseriesFormat, ParsesItsThreeNamesAndRefusesAnyOther) {
  EXPECT_EQ(ParseTimeseriesFormat("csv"), TimeseriesFormat::kCsv);
  EXPECT_EQ(ParseTimeseriesFormat("csv.gz"), TimeseriesFormat::kCsvGz);
  EXPECT_EQ(ParseTimeseriesFormat("mat"), TimeseriesFormat::kMat);
  for (const char* bad : {"", "CSV", "xlsx", "mat73", "gz"}) {
    try {
      ParseTimeseriesFormat(bad);
      ADD_FAILURE() << bad << " accepted";
    } catch (const InputError& e) {
      EXPECT_EQ(std::string(e.what()), std::string("--timeseries-format: got '") + bad + "', expected csv, csv.gz or mat");
    }
  }
  EXPECT_EQ(TimeseriesFileName(TimeseriesFormat::kCsvGz), "timeseries.csv.gz");
}

TEST(TimeseriesFormat, StageKeyIsTheInputHashForCsvOnly) {
  // A csv stage of before stays current; another format reruns it.
  EXPECT_EQ(SimulateStageKey("0123456789abcdef", TimeseriesFormat::kCsv), "0123456789abcdef");
  const std::string gz = SimulateStageKey("0123456789abcdef", TimeseriesFormat::kCsvGz);
  const std::string mat = SimulateStageKey("0123456789abcdef", TimeseriesFormat::kMat);
  EXPECT_NE(gz, "0123456789abcdef");
  EXPECT_NE(mat, gz);
  EXPECT_EQ(mat.size(), 16u);
}

}  // namespace
}  // namespace simchair::timeseries_format_test
