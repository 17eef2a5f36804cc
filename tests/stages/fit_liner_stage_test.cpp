// The fit-liner stage on the bundled pull test: the files it writes, their
// metadata and sign, and that bad data writes nothing.
#include "stages/fit_liner_stage.h"

#include <gtest/gtest.h>

#include <fstream>
#include <nlohmann/json.hpp>
#include <sstream>
#include <string>
#include <vector>

#include <unistd.h>

#include "core/error.h"
#include "core/spring_table.h"

namespace simchair::fit_liner_stage_test {
namespace {

namespace fs = std::filesystem;
const fs::path kPullTestDir = fs::path(SIMCHAIR_SOURCE_DIR) / "data/reference/pulltest";

Installation BundledInstallation() {
  Installation installation;
  installation.source = fs::path(SIMCHAIR_SOURCE_DIR) / "data/reference/saloberkopf-like.toml";
  installation.rope.tension_N = 180e3;
  installation.liner.pulltest = kPullTestDir / "liner-pulltest.csv";
  installation.liner.pulltest_geometry = kPullTestDir / "pulltest-geometry.toml";
  return installation;
}

fs::path FreshDirectory(const std::string& name) {
  const fs::path dir = fs::temp_directory_path() / ("simchair_fit_liner_" + name + "_" + std::to_string(::getpid()));
  fs::remove_all(dir);
  return dir;
}

TEST(FitLinerStage, WritesTheCurveTheReportAndThePlot) {
  const Installation installation = BundledInstallation();
  const fs::path dir = FreshDirectory("bundled");
  std::ostringstream messages;
  const Log log(Log::Level::kNormal, messages, false);
  RunFitLinerStage(installation, dir, log);

  TableReadOptions options;
  options.required_columns = {"phi_rad", "M_Nm", "M_lo_Nm", "M_hi_Nm"};
  const SpringTable table = ReadSpringTable(dir / "liner_moment.csv", options);
  EXPECT_EQ(table.metadata.producer, "simchair fit-liner");
  EXPECT_EQ(table.metadata.input_hash, FitLinerStageInputHash(installation));
  ASSERT_NE(table.metadata.Find("out_of_range"), nullptr);
  EXPECT_EQ(*table.metadata.Find("out_of_range"), "linear_extension");
  EXPECT_EQ(table.metadata.Find("tension_extrapolated"), nullptr);
  const Eigen::VectorXd phi = table.Column("phi_rad"), M = table.Column("M_Nm");
  const Eigen::VectorXd lo = table.Column("M_lo_Nm"), hi = table.Column("M_hi_Nm");
  // The measured range without the two slipped readings: -14.32 .. 15.55 deg.
  EXPECT_NEAR(phi(0), -14.3224 * M_PI / 180, 1e-12);
  EXPECT_NEAR(phi(phi.size() - 1), 15.5497 * M_PI / 180, 1e-12);
  for (Eigen::Index i = 0; i < phi.size(); ++i) {
    if (std::abs(phi(i)) > 1e-4) {
      EXPECT_LT(M(i) * phi(i), 0.0) << "a righting moment, row " << i;
    }
    EXPECT_LE(lo(i), M(i));
    EXPECT_GE(hi(i), M(i));
  }

  std::ifstream json_file(dir / "liner_fit.json");
  const nlohmann::json report = nlohmann::json::parse(json_file);
  EXPECT_EQ(report["model_form"], "saturating");
  EXPECT_EQ(report["model_choice"]["chosen"], "saturating");
  EXPECT_EQ(report["model_choice"]["candidates"].size(), 2u);
  ASSERT_EQ(report["down_weighted_points"].size(), 2u);
  EXPECT_EQ(report["down_weighted_points"][0]["line"], 21);
  EXPECT_EQ(report["down_weighted_points"][1]["line"], 41);
  ASSERT_EQ(report["covariance"].size(), 6u);
  for (int r = 0; r < 6; ++r) {
    EXPECT_GT(report["covariance"][r][r].get<double>(), 0.0);
    for (int c = 0; c < 6; ++c) {
      EXPECT_NEAR(report["covariance"][r][c].get<double>(), report["covariance"][c][r].get<double>(),
                  1e-12 * std::abs(report["covariance"][r][r].get<double>()) + 1e-300);
    }
  }
  EXPECT_GT(report["residual_rms_Nm"].get<double>(), 10.0);
  EXPECT_LT(report["residual_rms_Nm"].get<double>(), 22.0);
  EXPECT_TRUE(fs::exists(dir / "liner_fit.svg"));
  EXPECT_NE(messages.str().find("line 21"), std::string::npos) << messages.str();
  fs::remove_all(dir);
}

TEST(FitLinerStage, TensionOutsideTheSeriesIsFlagged) {
  Installation installation = BundledInstallation();
  installation.rope.tension_N = 200e3;
  const fs::path dir = FreshDirectory("extrapolated");
  std::ostringstream messages;
  RunFitLinerStage(installation, dir, Log(Log::Level::kNormal, messages, false));
  const SpringTable table = ReadSpringTable(dir / "liner_moment.csv", {});
  EXPECT_NE(table.metadata.Find("tension_extrapolated"), nullptr);
  EXPECT_NE(messages.str().find("warning: fit-liner: rope.tension"), std::string::npos) << messages.str();
  fs::remove_all(dir);
}

TEST(FitLinerStage, InputHashFollowsTensionAndFiles) {
  const Installation a = BundledInstallation();
  // The hash follows the file's text of the keys fit-liner declares
  // (stages/stage_descriptor.h): a hand-made installation gives it as a file would.
  Installation b = a;
  b.rope.tension_N = 170e3;
  b.canonical_sections["rope.tension"] = "170000.0";
  EXPECT_NE(FitLinerStageInputHash(a), FitLinerStageInputHash(b));
  Installation c = a;
  c.liner.torsion_stiffness_Nm_per_rad = 1.0;  // not read by the fit
  c.canonical_sections["liner.torsion_stiffness"] = "1.0";
  EXPECT_EQ(FitLinerStageInputHash(a), FitLinerStageInputHash(c));
}

TEST(FitLinerStage, BadDataWritesNothing) {
  const fs::path dir = FreshDirectory("bad");
  fs::create_directories(dir);
  std::ifstream in(kPullTestDir / "liner-pulltest.csv");
  std::stringstream text;
  text << in.rdbuf();
  std::string csv = text.str();
  csv.replace(csv.find("-12.6014"), 8, "-12.6O14");  // letter O: line 3, column 24
  const fs::path bad = dir / "bad.csv";
  std::ofstream(bad) << csv;
  Installation installation = BundledInstallation();
  installation.liner.pulltest = bad;
  const fs::path out = dir / "out";
  try {
    RunFitLinerStage(installation, out, Log(Log::Level::kQuiet));
    FAIL() << "no error";
  } catch (const InputError& e) {
    EXPECT_NE(std::string(e.what()).find("bad.csv:3:24: column 'phi_deg' has '-12.6O14'"), std::string::npos)
        << e.what();
  }
  EXPECT_FALSE(fs::exists(out / "liner_moment.csv"));
  EXPECT_FALSE(fs::exists(out / "liner_fit.json"));
  fs::remove_all(dir);
}

// The bundled pull test with every F_pull_N negated (a pull test whose sign
// convention was flipped), written to `file`.
void WriteFlippedPullTest(const fs::path& file) {
  std::ifstream in(kPullTestDir / "liner-pulltest.csv");
  std::ofstream out(file);
  std::string line;
  std::getline(in, line);
  out << line << "\n";  // series,rope_tension_N,F_pull_N,...
  while (std::getline(in, line)) {
    std::vector<std::string> cells;
    std::stringstream row(line);
    for (std::string cell; std::getline(row, cell, ',');) cells.push_back(cell);
    if (cells.size() > 2) cells[2] = cells[2][0] == '-' ? cells[2].substr(1) : "-" + cells[2];
    for (std::size_t i = 0; i < cells.size(); ++i) out << (i ? "," : "") << cells[i];
    out << "\n";
  }
}

// Issue 25 item 8: F_pull with its sign flipped gave exit 0 and M(5 deg) =
// +1484 N m, a moment that tips the chair over; now refused, naming the
// pull-test file, and nothing written.
TEST(FitLinerStage, AFitThatDoesNotOpposeTheSwingIsRefused) {
  const fs::path dir = FreshDirectory("flipped");
  fs::create_directories(dir);
  const fs::path flipped = dir / "flipped.csv";
  WriteFlippedPullTest(flipped);
  Installation installation = BundledInstallation();
  installation.liner.pulltest = flipped;
  const fs::path out = dir / "out";
  try {
    RunFitLinerStage(installation, out, Log(Log::Level::kQuiet));
    FAIL() << "no error";
  } catch (const InputError& e) {
    const std::string what = e.what();
    EXPECT_NE(what.find(flipped.string() + ": the liner moment fitted to this pull test does not oppose the swing "
                                           "(M(5 deg) = +"),
              std::string::npos)
        << what;
    EXPECT_NE(what.find("is the sign of F_pull_N flipped?"), std::string::npos) << what;
  }
  EXPECT_FALSE(fs::exists(out / "liner_moment.csv"));
  fs::remove_all(dir);
}

// Issue 25 item 8: a pull test at 120 .. 180 kN used at 1 MN (the issue's
// was 20-30 kN used at 180 kN: M(5 deg) = -1.79e5 N m) only warned. Now
// refused beyond 1.25 x the range unless allowed; allowed, the table says so.
TEST(FitLinerStage, AFitFarOutsideThePullTestsTensionsNeedsTheFlag) {
  Installation installation = BundledInstallation();
  installation.rope.tension_N = 1.0e6;
  const fs::path dir = FreshDirectory("far");
  try {
    RunFitLinerStage(installation, dir, Log(Log::Level::kQuiet));
    FAIL() << "no error";
  } catch (const InputError& e) {
    const std::string what = e.what();
    EXPECT_NE(what.find("rope.tension = 1e+06 N lies far outside the tensions of the pull test " +
                        installation.liner.pulltest.string() + " (120000 .. 180000 N)"),
              std::string::npos)
        << what;
    EXPECT_NE(what.find("--allow-tension-extrapolation"), std::string::npos) << what;
  }
  EXPECT_FALSE(fs::exists(dir / "liner_moment.csv"));
  installation.rope.tension_N = 1.25 * 180e3;  // the edge: a warning only
  RunFitLinerStage(installation, dir, Log(Log::Level::kQuiet));
  installation.rope.tension_N = 0.9 * 120e3 / 1.25 * 1.0;  // under min / 1.25
  EXPECT_THROW(RunFitLinerStage(installation, dir, Log(Log::Level::kQuiet)), InputError);
  installation.rope.tension_N = 300e3;
  RunFitLinerStage(installation, dir, Log(Log::Level::kQuiet), {.allow_far_tension_extrapolation = true});
  const SpringTable table = ReadSpringTable(dir / "liner_moment.csv", {});
  EXPECT_NE(table.metadata.Find("tension_extrapolated"), nullptr);
  fs::remove_all(dir);
}

}  // namespace
}  // namespace simchair::fit_liner_stage_test
