// `simchair rainflow FILE --column NAME [--out F]` (issue 18): the ASTM
// E1049-85 example through the command, the unit carried into the header,
// and clear errors (exit 2, file and column named) for a missing or
// non-numeric column; nothing written on failure.
#include <gmock/gmock.h>
#include <gtest/gtest.h>

#include <filesystem>
#include <fstream>
#include <unistd.h>

#include "core/spring_table.h"
#include "stages/timeseries_file.h"
#include "tests/pipeline/command_runner.h"

namespace simchair::rainflow_command_test {
namespace {

namespace fs = std::filesystem;
using ::testing::HasSubstr;
using testing::RunSimchair;

class RainflowCommand : public ::testing::Test {
 protected:
  void SetUp() override {
    dir_ = fs::temp_directory_path() / ("simchair_rainflow_" + std::to_string(::getpid()));
    fs::remove_all(dir_);
    fs::create_directories(dir_);
    std::ofstream out(dir_ / "history.csv"), bad(dir_ / "bad.csv");
    out << "# simchair table\n# producer: test\nt_s,sigma_MPa\n";
    bad << "# simchair table\n# producer: test\nt_s,sigma_MPa\n";
    const double history[] = {-2, 1, -3, 5, -1, 3, -4, 4, -2};
    for (int i = 0; i < 9; ++i) {
      out << i << "," << history[i] << "\n";
      bad << i << "," << (i == 4 ? "x" : "1") << "\n";
    }
  }
  void TearDown() override { fs::remove_all(dir_); }
  fs::path dir_;
};

TEST_F(RainflowCommand, AstmExampleWithTheUnitInTheHeader) {
  const auto result = RunSimchair("rainflow " + (dir_ / "history.csv").string() + " --column sigma_MPa --out " +
                                  (dir_ / "cycles.csv").string());
  ASSERT_EQ(result.exit_code, 0) << result.output;
  TableReadOptions read;
  read.layout = TableLayout::kFree;
  const SpringTable t = ReadSpringTable(dir_ / "cycles.csv", read);
  EXPECT_EQ(t.columns, (std::vector<std::string>{"range_sigma_MPa", "mean_sigma_MPa", "count_cycles"}));
  // Merged and sorted: 9 (0.5, mean 0.5), 8 (0.5, mean 0), 8 (0.5, mean 1), 6, 4 (0.5, mean -1), 4 (1, mean 1), 3.
  Eigen::MatrixXd expected(7, 3);
  expected << 9, 0.5, 0.5, 8, 0, 0.5, 8, 1, 0.5, 6, 1, 0.5, 4, -1, 0.5, 4, 1, 1, 3, -0.5, 0.5;
  EXPECT_EQ(t.values, expected);
  // To standard output without --out.
  const auto printed = RunSimchair("rainflow " + (dir_ / "history.csv").string() + " --column sigma_MPa");
  EXPECT_EQ(printed.exit_code, 0);
  EXPECT_THAT(printed.output, HasSubstr("range_sigma_MPa,mean_sigma_MPa,count_cycles\n9,0.5,0.5\n"));
}

// Issue 25 item 4: on timeseries.csv.gz the "column" name was raw gzip
// bytes; on timeseries.mat, "1 cells, expected 2". simchair's own formats
// now give the cycles the CSV gives; a cut-short gzip file is a plain error.
TEST_F(RainflowCommand, ReadsItsOwnTimeseriesFormats) {
  TableReadOptions read;
  read.layout = TableLayout::kFree;
  const SpringTable history = ReadSpringTable(dir_ / "history.csv", read);
  const auto expected = RunSimchair("rainflow " + (dir_ / "history.csv").string() + " --column sigma_MPa");
  ASSERT_EQ(expected.exit_code, 0) << expected.output;
  for (const TimeseriesFormat format : {TimeseriesFormat::kCsvGz, TimeseriesFormat::kMat}) {
    const fs::path dir = dir_ / TimeseriesFormatName(format);
    const fs::path file = WriteTimeseriesFile(dir, history, format, 6);
    const auto r = RunSimchair("rainflow " + file.string() + " --column sigma_MPa");
    EXPECT_EQ(r.exit_code, 0) << file << "\n" << r.output;
    const auto cycles = [](const std::string& out) { return out.substr(out.find("range_sigma_MPa")); };
    EXPECT_EQ(cycles(r.output), cycles(expected.output)) << file;
  }
  const std::string gz = testing::ReadTextFile(dir_ / "csv.gz" / "timeseries.csv.gz");
  std::ofstream(dir_ / "cut.csv.gz") << gz.substr(0, gz.size() / 2);
  const auto cut = RunSimchair("rainflow " + (dir_ / "cut.csv.gz").string() + " --column sigma_MPa");
  EXPECT_EQ(cut.exit_code, 2) << cut.output;
  EXPECT_THAT(cut.output, HasSubstr((dir_ / "cut.csv.gz").string() + ": not a complete gzip stream"));
}

TEST_F(RainflowCommand, MissingOrNonNumericColumnIsAClearError) {
  const std::string file = (dir_ / "history.csv").string();
  const auto missing = RunSimchair("rainflow " + file + " --column tau_MPa --out " + (dir_ / "c.csv").string());
  EXPECT_EQ(missing.exit_code, 2) << missing.output;
  EXPECT_THAT(missing.output, HasSubstr(file));
  EXPECT_THAT(missing.output, HasSubstr("'tau_MPa'"));
  const std::string bad = (dir_ / "bad.csv").string();
  const auto text = RunSimchair("rainflow " + bad + " --column sigma_MPa --out " + (dir_ / "c.csv").string());
  EXPECT_EQ(text.exit_code, 2) << text.output;
  EXPECT_THAT(text.output, HasSubstr(bad + ":8:2: column sigma_MPa: got 'x', expected a number"));  // line, column
  EXPECT_FALSE(fs::exists(dir_ / "c.csv"));
  const auto no_file = RunSimchair("rainflow " + (dir_ / "none.csv").string() + " --column sigma_MPa");
  EXPECT_EQ(no_file.exit_code, 2) << no_file.output;
}

}  // namespace
}  // namespace simchair::rainflow_command_test
