// --timeseries-format on the command line of `simchair simulate` and
// `simchair run`: the file it names is what is written, and a value other
// than csv, csv.gz or mat exits 2 naming option and value before anything is
// written. (The formats' contents: tests/stages/timeseries_format_test.cpp.)
#include <gmock/gmock.h>
#include <gtest/gtest.h>
#include <unistd.h>

#include <filesystem>

#include "tests/pipeline/coarse_installation.h"
#include "tests/pipeline/command_runner.h"

namespace simchair::timeseries_format_command_test {
namespace {

namespace fs = std::filesystem;
using testing::Concat;
using testing::RunSimchair;
using testing::SourcePath;
using ::testing::HasSubstr;

class TimeseriesFormatCommand : public ::testing::Test {
 protected:
  void SetUp() override {
    root_ = testing::FreshTestDirectory("simchair_timeseries_format_command");
  }
  void TearDown() override { fs::remove_all(root_); }
  std::string Simulate(const fs::path& out, const std::string& format) const {
    return Concat("--quiet simulate ", SourcePath("data/reference/saloberkopf-like.toml"),
                  " --load-case 6 --speed 2.6 --no-plot --tables ", SourcePath("tests/dynamics/reference_tables"),
                  " --out ", out.string(), " --timeseries-format ", format);
  }
  fs::path root_;
};

TEST_F(TimeseriesFormatCommand, SimulateWritesTheFileTheFormatNames) {
  for (const std::string format : {"csv", "csv.gz", "mat"}) {
    const fs::path out = root_ / format;
    const auto r = RunSimchair(Simulate(out, format));
    ASSERT_EQ(r.exit_code, 0) << r.output;
    for (const std::string name : {"timeseries.csv", "timeseries.csv.gz", "timeseries.mat"})
      EXPECT_EQ(fs::exists(out / name), name == "timeseries." + format) << format << ": " << name;
  }
}

TEST_F(TimeseriesFormatCommand, AnyOtherValueExits2BeforeAnythingIsWritten) {
  const auto simulate = RunSimchair(Simulate(root_ / "simulate", "xlsx"));
  EXPECT_EQ(simulate.exit_code, 2) << simulate.output;
  EXPECT_THAT(simulate.output, HasSubstr("--timeseries-format: got 'xlsx', expected csv, csv.gz or mat"));
  EXPECT_FALSE(fs::exists(root_ / "simulate"));
  const fs::path file = testing::WriteCoarseInstallation(root_ / "design");
  const auto run = RunSimchair(Concat("--quiet run ", file.string(), " --out ", (root_ / "run").string(),
                                      " --timeseries-format MAT"));
  EXPECT_EQ(run.exit_code, 2) << run.output;
  EXPECT_THAT(run.output, HasSubstr("--timeseries-format: got 'MAT', expected csv, csv.gz or mat"));
  EXPECT_FALSE(fs::exists(root_ / "run"));
}

}  // namespace
}  // namespace simchair::timeseries_format_command_test
