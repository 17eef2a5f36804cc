// `simchair compare A B --out DIR` as a report (issue 29), on two coarse runs
// of the reference (tests/pipeline/coarse_installation.h) that differ in one
// key read by simulate alone (liner.swing_damping 1500 -> 1000 N m s/rad):
// B is a copy of A rerun with the changed file, so only its passages and
// its fatigue stage rerun (~7 s for both runs).
//
// - The report names that key alone, with both values; the governing case
//   comes before the case table; the fatigue life of both designs is given;
//   its numbers are those of the two summary.csv and fatigue.json files
//   (comparison.csv exactly, the page to its 6 printed digits).
// - Two runs of the same file: "no input differs", no changes.
// - Runs of different load cases and speeds are refused, naming them;
//   --common-only compares the cases both have.
// - The page renders in headless Chromium and its screenshot is not blank.
#include <gmock/gmock.h>
#include <gtest/gtest.h>
#include <unistd.h>

#include <cmath>
#include <cstdio>
#include <filesystem>
#include <nlohmann/json.hpp>
#include <sstream>

#include "core/spring_table.h"
#include "pipeline/peak_summary.h"
#include "tests/pipeline/coarse_installation.h"
#include "tests/pipeline/command_runner.h"

namespace simchair {
namespace {

namespace fs = std::filesystem;
using ::testing::AllOf;
using ::testing::HasSubstr;
using ::testing::Not;
using testing::Concat;
using testing::ReadTextFile;
using testing::RunShell;
using testing::RunSimchair;

const std::pair<std::string, std::string> kLessSwingDamping = {
    "swing_damping = 1.5e3", "swing_damping = 1.0e3"};

class CompareReport : public ::testing::Test {
 protected:
  static void SetUpTestSuite() {
    root_ = fs::temp_directory_path() / Concat("simchair_compare_report_", ::getpid());
    fs::remove_all(root_);
    const fs::path file_a = testing::WriteCoarseInstallation(root_ / "a");
    const fs::path file_b = testing::WriteCoarseInstallation(root_ / "b", {kLessSwingDamping});
    run_a_ = RunSimchair(Concat("-q run ", file_a, " --out ", root_ / "a" / "run", " --jobs 2"));
    fs::copy(root_ / "a" / "run", root_ / "b" / "run", fs::copy_options::recursive);
    run_b_ = RunSimchair(Concat("-q run ", file_b, " --out ", root_ / "b" / "run", " --jobs 2"));
  }
  static void TearDownTestSuite() { fs::remove_all(root_); }
  void SetUp() override {
    ASSERT_TRUE(testing::RunWroteItsResults(run_a_.exit_code)) << run_a_.output;
    ASSERT_TRUE(testing::RunWroteItsResults(run_b_.exit_code)) << run_b_.output;
  }
  static fs::path A() { return root_ / "a" / "run"; }
  static fs::path B() { return root_ / "b" / "run"; }

  static inline fs::path root_;
  static inline testing::CommandResult run_a_, run_b_;
};

double YearsToDamage1(const fs::path& run) {
  std::ifstream in(run / "fatigue" / "fatigue.json");
  return nlohmann::json::parse(in).at("years_to_damage_1").get<double>();
}

std::string G6(double v) {
  char text[32];
  std::snprintf(text, sizeof(text), "%.6g", v);
  return text;
}

TEST_F(CompareReport, OneKeyDiffersAndTheReportNamesItAloneWithBothValues) {
  const fs::path out = root_ / "report_ab";
  const auto r = RunSimchair(Concat("compare ", A(), " ", B(), " --out ", out));
  ASSERT_EQ(r.exit_code, 0) << r.output;
  EXPECT_THAT(r.output, AllOf(HasSubstr("inputs that differ (1):\n  liner.swing_damping: A 1500.0, B 1000.0\n"),
                              HasSubstr("governing case"), HasSubstr("fatigue life (years to D = 1): A ")));
  // The verdict is the first line; the governing case before the case table.
  EXPECT_EQ(r.output.find("B raises the governing |C| by "), 0u) << r.output;
  EXPECT_LT(r.output.find("governing case"), r.output.find("load cases and speeds, largest change")) << r.output;
  const std::string html = ReadTextFile(out / "index.html");
  EXPECT_THAT(html, AllOf(HasSubstr("<code>liner.swing_damping</code></td><td class=\"key\">1500.0</td><td "
                                    "class=\"key\">1000.0</td>"),
                          Not(HasSubstr("no-input-differs"))));
  std::size_t rows = 0;
  for (std::size_t at = html.find("<td class=\"key\"><code>"); at != std::string::npos;
       at = html.find("<td class=\"key\"><code>", at + 1))
    ++rows;
  EXPECT_EQ(rows, 1u) << "one differing key";
  EXPECT_LT(html.find("id=\"verdict\""), html.find("Inputs that differ"));
  EXPECT_LT(html.find("id=\"governing\""), html.find("id=\"cases\""));
  // The fatigue life of both, as fatigue.json gives it.
  const double years_a = YearsToDamage1(A()), years_b = YearsToDamage1(B());
  EXPECT_NE(years_a, years_b);
  EXPECT_THAT(html, AllOf(HasSubstr("<td>" + G6(years_a) + "</td>"), HasSubstr("<td>" + G6(years_b) + "</td>")));
  for (const char* svg : {"overlay_phi.svg", "overlay_MC.svg", "overlay_guide_ring_force.svg",
                          "overlay_hold_down_moment.svg"})
    EXPECT_TRUE(fs::exists(out / svg)) << svg;
}

// comparison.csv holds both summaries' values exactly (the double each
// summary.csv reads as); the page prints the governing ones to 6 digits.
TEST_F(CompareReport, ItsNumbersAreThoseOfTheTwoSummaries) {
  const fs::path out = root_ / "report_numbers";
  ASSERT_EQ(RunSimchair(Concat("-q compare ", A(), " ", B(), " --out ", out)).exit_code, 0);
  TableReadOptions options;
  options.layout = TableLayout::kFree;
  options.minimum_rows = 1;
  const SpringTable table = ReadSpringTable(out / "comparison.csv", options);
  const std::vector<SummaryRow> sa = ReadSummaryTable(A() / "summary.csv"), sb = ReadSummaryTable(B() / "summary.csv");
  ASSERT_EQ(table.values.rows(), static_cast<Eigen::Index>(sa.size()));
  const auto& names = SummaryPeakNames();
  const auto peak = [&](const SummaryRow& row, const std::string& name) {
    return std::abs(row.peaks[static_cast<std::size_t>(std::find(names.begin(), names.end(), name) - names.begin())].value);
  };
  const std::string html = ReadTextFile(out / "index.html");
  double largest_c_a = 0.0;
  for (Eigen::Index r = 0; r < table.values.rows(); ++r) {
    const int id = static_cast<int>(table.values(r, table.ColumnIndex("load_case_id")));
    const double v = table.values(r, table.ColumnIndex("speed_m_per_s"));
    const auto match = [&](const SummaryRow& row) { return row.load_case_id == id && row.speed_m_per_s == v; };
    const auto a = std::find_if(sa.begin(), sa.end(), match), b = std::find_if(sb.begin(), sb.end(), match);
    ASSERT_TRUE(a != sa.end() && b != sb.end()) << "LC" << id << " " << v;
    for (const char* name : {"C_abs_N", "MC_abs_Nm", "hold_down_M_Nm", "guide_ring_F_N"}) {
      EXPECT_EQ(table.values(r, table.ColumnIndex(Concat("A_", name))), peak(*a, name)) << name << " LC" << id;
      EXPECT_EQ(table.values(r, table.ColumnIndex(Concat("B_", name))), peak(*b, name)) << name << " LC" << id;
    }
    EXPECT_THAT(html, HasSubstr("<td>" + G6(peak(*a, "MC_abs_Nm")) + "</td>"));
    EXPECT_THAT(html, HasSubstr("<td>" + G6(peak(*b, "MC_abs_Nm")) + "</td>"));
    largest_c_a = std::max(largest_c_a, peak(*a, "C_abs_N"));
  }
  EXPECT_THAT(html, HasSubstr("<td>" + G6(largest_c_a * 1e-3) + "</td>")) << "the governing |C| in kN";
  // Ordered by the size of the change, the cases whose passage left a table
  // (in A or B: issue 27) ranked apart after those within their curves.
  const Eigen::VectorXd weight = table.Column("change_weight");
  const Eigen::VectorXd within = table.Column("A_within_curves").cwiseMin(table.Column("B_within_curves"));
  for (Eigen::Index r = 1; r < weight.size(); ++r) {
    EXPECT_GE(within(r - 1), within(r)) << "row " << r << ": a case within its curves after one ranked apart";
    if (within(r - 1) == within(r)) {
      EXPECT_GE(weight(r - 1), weight(r)) << "row " << r;
    }
  }
  EXPECT_GT(weight.maxCoeff(), 0.0);
}

TEST_F(CompareReport, TwoRunsOfTheSameFileDifferInNothing) {
  const fs::path copy = root_ / "a_again";
  fs::copy(A(), copy, fs::copy_options::recursive);
  const fs::path out = root_ / "report_same";
  const auto r = RunSimchair(Concat("compare ", A(), " ", copy, " --out ", out));
  ASSERT_EQ(r.exit_code, 0) << r.output;
  EXPECT_THAT(r.output, AllOf(HasSubstr("B gives the same loads as A: no input differs"), HasSubstr("no input differs\n"),
                              HasSubstr("no changes: all "), Not(HasSubstr("peaks changed"))));
  const std::string html = ReadTextFile(out / "index.html");
  EXPECT_THAT(html, AllOf(HasSubstr("id=\"no-input-differs\""), HasSubstr("id=\"no-changes\""),
                          Not(HasSubstr("id=\"cases\""))));
}

TEST_F(CompareReport, RunsOfDifferentLoadCasesAreRefusedNamingThem) {
  const fs::path c = root_ / "lc6_only";
  fs::copy(A(), c, fs::copy_options::recursive);
  ASSERT_TRUE(testing::RunWroteItsResults(RunSimchair(Concat("-q run ", root_ / "a" / "installation.toml", " --out ", c,
                                                    " --load-cases 6 --speeds 2.6")).exit_code));
  const fs::path out = root_ / "report_refused";
  const auto r = RunSimchair(Concat("compare ", A(), " ", c, " --out ", out));
  EXPECT_EQ(r.exit_code, 2) << r.output;
  EXPECT_THAT(r.output, AllOf(HasSubstr("different load cases or speeds"), HasSubstr("LC1 2.20 m/s"),
                              HasSubstr("LC5 2.20 m/s"), HasSubstr(Concat("only in ", c.string(), ": none")),
                              HasSubstr("--common-only")));
  EXPECT_FALSE(fs::exists(out)) << "nothing written";
  const auto common = RunSimchair(Concat("compare ", A(), " ", c, " --common-only"));
  EXPECT_EQ(common.exit_code, 0) << common.output;
  // The one case both have is the same passage; B's run left out the spectrum, so it has no fatigue life.
  EXPECT_THAT(common.output, AllOf(HasSubstr("only in A (not compared): LC1 2.20 m/s"), HasSubstr("0 of 14 peaks changed"),
                                   HasSubstr("fatigue life not assessed in B")));
}

// Headless Chromium draws the page (tables and the overlay SVGs it loads
// beside it); a blank page is one colour, white.
TEST_F(CompareReport, TheReportRendersInHeadlessChromium) {
  if (!fs::exists("/usr/bin/chromium")) GTEST_SKIP() << "/usr/bin/chromium is not installed";
  const fs::path out = root_ / "report_chromium";
  ASSERT_EQ(RunSimchair(Concat("-q compare ", A(), " ", B(), " --out ", out)).exit_code, 0);
  const fs::path png = root_ / "screenshot.png";
  const auto shot = RunShell(Concat("/usr/bin/chromium --headless --no-sandbox --disable-gpu "
                                    "--disable-background-networking --no-first-run --user-data-dir=",
                                    root_ / "chromium-profile", " --window-size=1280,1600 --screenshot=", png,
                                    " file://", out / "index.html"));
  ASSERT_TRUE(fs::exists(png)) << shot.output;
  const auto stats = RunShell(Concat("/usr/bin/python3 ", testing::SourcePath("tests/tools/png_colours.py"), " ", png));
  ASSERT_EQ(stats.exit_code, 0) << stats.output;
  std::istringstream in(stats.output);
  int width = 0, height = 0, colours = 0;
  double non_white = 0.0;
  in >> width >> height >> colours >> non_white;
  EXPECT_EQ(width, 1280);
  EXPECT_EQ(height, 1600);
  // Text, table borders and the blue and red curves: hundreds of colours
  // (anti-aliasing), a few per cent of the pixels not white.
  EXPECT_GT(colours, 50) << stats.output;
  EXPECT_GT(non_white, 0.01) << stats.output;
}

}  // namespace
}  // namespace simchair
