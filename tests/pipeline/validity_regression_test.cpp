// Validity as a result (issue 27): a passage that leaves a table's computed
// range (here the liner's, which load case 6 at 12 m/s swings past; since
// issue 26 the rings' curves continue on the steel and are not left, so the
// empty chair LC1 is on the hold-down ring's steel but within its curves,
// and the run is told not to extend the rubber) carries the flag in all four
// outputs -- summary.json (the passage's within_curves, each peak's
// within_curves and tables_left), summary.csv (within_curves,
// P_within_curves, hold_down_ring_beyond_m / _time_s), sweep.csv (the same
// columns) and `simchair compare` (such peaks ranked apart, marked A / B) --
// and `simchair run` exits with kExitBeyondCurves (5), its results written
// and the report's row marked. A run that stays inside its curves exits 0.
#include <gmock/gmock.h>
#include <gtest/gtest.h>

#include <filesystem>
#include <fstream>
#include <nlohmann/json.hpp>
#include <unistd.h>

#include "core/spring_table.h"
#include "pipeline/end_to_end_run.h"
#include "pipeline/peak_summary.h"
#include "tests/pipeline/coarse_installation.h"
#include "tests/pipeline/command_runner.h"

namespace simchair {
namespace {

namespace fs = std::filesystem;
using ::testing::HasSubstr;
using testing::ReadTextFile;
using testing::RunSimchair;

const char* const kRunArguments = " --load-cases 1 6 --speeds 12 --jobs 2 --no-extend-rubber";

class Validity : public ::testing::Test {
 protected:
  static void SetUpTestSuite() {
    root_ = fs::temp_directory_path() / ("simchair_validity_" + std::to_string(::getpid()));
    fs::remove_all(root_);
    file_ = testing::WriteCoarseInstallation(root_ / "design");
    run_ = RunSimchair("run " + file_.string() + " --out " + (root_ / "out").string() + kRunArguments);
  }
  static void TearDownTestSuite() { fs::remove_all(root_); }
  static fs::path root_, file_;
  static testing::CommandResult run_;
};
fs::path Validity::root_, Validity::file_;
testing::CommandResult Validity::run_;

TEST_F(Validity, RunExitsWithTheBeyondCurvesStatusWithItsResultsWritten) {
  EXPECT_EQ(run_.exit_code, kExitBeyondCurves) << run_.output;
  EXPECT_THAT(run_.output, HasSubstr("LC6 at 12.00 m/s: liner"));
  EXPECT_TRUE(fs::is_regular_file(root_ / "out" / "summary.csv"));
  EXPECT_TRUE(fs::is_regular_file(root_ / "out" / "report" / "index.html"));
  EXPECT_FALSE(fs::exists(root_ / "out" / kRunIncompleteFile));
  EXPECT_THAT(ReadTextFile(root_ / "out" / "report" / "index.html"), HasSubstr("class=\"beyond\""));
}

TEST_F(Validity, SummaryJsonSaysWhichPeaksCameAfterThePassageLeftTheTable) {
  std::ifstream in(root_ / "out" / "simulate" / "lc6_v12.00" / "summary.json");
  const nlohmann::json j = nlohmann::json::parse(in);
  EXPECT_FALSE(j.at("within_curves").get<bool>());
  double t_left = -1.0;
  for (const nlohmann::json& e : j.at("tables_beyond_range"))
    if (e.at("table") == "liner") t_left = e.at("first_t_s").get<double>();
  ASSERT_GT(t_left, 0.0);
  int after = 0;
  for (const auto& [name, peak] : j.at("peaks").items()) {
    const bool within = peak.at("within_curves").get<bool>();
    EXPECT_EQ(within, peak.at("t_s").get<double>() < t_left) << name;
    if (!within) {
      ++after;
      EXPECT_EQ(peak.at("tables_left"), nlohmann::json::array({"liner"})) << name;
    }
  }
  EXPECT_GT(after, 0);
  // The empty chair stays inside every table: on the hold-down ring's steel
  // (issue 26), a modelled force, said as such.
  std::ifstream in1(root_ / "out" / "simulate" / "lc1_v12.00" / "summary.json");
  const nlohmann::json j1 = nlohmann::json::parse(in1);
  EXPECT_TRUE(j1.at("within_curves").get<bool>());
  ASSERT_EQ(j1.at("on_the_steel").size(), 1u) << j1.at("on_the_steel");
  EXPECT_EQ(j1.at("on_the_steel")[0].at("ring"), "hold_down_ring");
  EXPECT_GT(j1.at("on_the_steel")[0].at("past_the_rubber_m").get<double>(), 0.0);
  EXPECT_TRUE(j1.at("peak_hold_down_moment_Nm").at("on_steel").get<bool>());
}

TEST_F(Validity, SummaryCsvMarksTheRowAndEachPeak) {
  const std::vector<SummaryRow> rows = ReadSummaryTable(root_ / "out" / "summary.csv");
  ASSERT_EQ(rows.size(), 2u);
  const SpringTable t = ReadSpringTable(root_ / "out" / "summary.csv", [] {
    TableReadOptions o;
    o.layout = TableLayout::kFree;
    o.required_columns = {"within_curves", "MC_abs_Nm_within_curves", "liner_beyond_rad", "liner_beyond_time_s",
                          "hold_down_M_Nm_on_steel", "hold_down_ring_on_steel_m"};
    return o;
  }());
  for (Eigen::Index r = 0; r < t.values.rows(); ++r) {
    const int lc = static_cast<int>(t.values(r, t.ColumnIndex("load_case_id")));
    const double within = t.values(r, t.ColumnIndex("within_curves"));
    EXPECT_EQ(within, lc == 1 ? 1.0 : 0.0) << lc;
    if (lc == 6) {
      EXPECT_GT(t.values(r, t.ColumnIndex("liner_beyond_rad")), 0.0);
      EXPECT_GT(t.values(r, t.ColumnIndex("liner_beyond_time_s")), 0.0);
    }
    EXPECT_GT(t.values(r, t.ColumnIndex("hold_down_ring_on_steel_m")), 0.0) << lc;
    EXPECT_EQ(t.values(r, t.ColumnIndex("hold_down_M_Nm_on_steel")), 1.0) << lc;
  }
  for (const SummaryRow& row : rows) EXPECT_EQ(row.WithinCurves(), row.load_case_id == 1);
}

TEST_F(Validity, SweepCsvCarriesTheSameFlags) {
  const fs::path grid = root_ / "grid.toml";
  std::ofstream(grid) << "[grid]\n\"rope.speeds\" = [12]\n[run]\nload_cases = [6]\n";
  const auto sweep = RunSimchair("sweep " + file_.string() + " --grid " + grid.string() + " --out " +
                                 (root_ / "sweep").string());
  ASSERT_EQ(sweep.exit_code, 0) << sweep.output;
  EXPECT_THAT(sweep.output, HasSubstr("rest on a table's linear extension"));
  TableReadOptions o;
  o.layout = TableLayout::kFree;
  o.required_columns = {"within_curves", "MC_abs_Nm", "MC_abs_Nm_within_curves", "liner_beyond_rad"};
  o.minimum_rows = 1;
  const SpringTable t = ReadSpringTable(root_ / "sweep" / "sweep.csv", o);
  ASSERT_EQ(t.values.rows(), 1);
  EXPECT_EQ(t.values(0, t.ColumnIndex("within_curves")), 0.0);
  EXPECT_GT(t.values(0, t.ColumnIndex("liner_beyond_rad")), 0.0);
}

TEST_F(Validity, CompareRanksPeaksOnAnExtensionApart) {
  // B: the coarse insert's curve to 30 % (A: 40 %); LC6's peaks after its passages left the liner's
  // table rest on the extension: ranked apart, marked.
  const fs::path dir = root_ / "shallower";
  const fs::path file = testing::WriteCoarseInstallation(
      dir, {{"model = { element_size = 0.0125,", "model = { max_depth_fraction = 0.3, element_size = 0.0125,"}});
  const auto b = RunSimchair("run " + file.string() + " --out " + (dir / "out").string() + kRunArguments);
  ASSERT_TRUE(b.exit_code == 0 || b.exit_code == kExitBeyondCurves) << b.output;
  const auto compare = RunSimchair("compare " + (root_ / "out").string() + " " + (dir / "out").string());
  ASSERT_EQ(compare.exit_code, 0) << compare.output;
  EXPECT_THAT(compare.output, HasSubstr("ranked apart"));
  const std::string apart = compare.output.substr(compare.output.find("ranked apart"));
  EXPECT_THAT(apart, HasSubstr("LC6 12.00 m/s"));
  // Above the line only peaks within their curves in both runs: no mark there.
  const std::string ranked = compare.output.substr(0, compare.output.find("ranked apart"));
  EXPECT_EQ(ranked.find("  A\n"), std::string::npos);
}

}  // namespace
}  // namespace simchair
