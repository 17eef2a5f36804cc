// The stresses at A-A in the simulate stage (issue 18): columns beside the
// loads equal to Navier's formula on the section forces, the rainflow cycles
// of each point, the section in the stage's input hash (and [fatigue] not),
// the position-only form writing no stresses, a bad designation writing nothing.
#include "dynamics/section_stress_history.h"

#include <gmock/gmock.h>
#include <gtest/gtest.h>

#include <cmath>
#include <fstream>
#include <numbers>
#include <unistd.h>

#include "core/error.h"
#include "stages/simulate_stage.h"
#include "tests/dynamics/dynamics_test_support.h"

namespace simchair::section_stress_history_test {
namespace {

namespace fs = std::filesystem;
using testing::ReferenceInstallationFile;
using testing::WithReferenceTables;

std::string ReferenceText() {
  std::ifstream in(ReferenceInstallationFile());
  return {std::istreambuf_iterator<char>(in), std::istreambuf_iterator<char>()};
}

Installation Edited(const std::string& from, const std::string& to) {
  std::string text = ReferenceText();
  const auto at = text.find(from);
  EXPECT_NE(at, std::string::npos) << from;
  if (at != std::string::npos) text.replace(at, from.size(), to);
  return ParseInstallation(text, ReferenceInstallationFile());
}

int StressColumns(const SpringTable& table) {
  int n = 0;
  for (const std::string& c : table.columns)
    n += c.starts_with("sigma_AA_") || c.starts_with("tau_AA_") || c.starts_with("vm_AA_");
  return n;
}

SimulateOptions Lc6() {
  SimulateOptions options = WithReferenceTables(SimulateOptions{});
  options.load_case_id = 6;
  options.speed_m_per_s = 2.6;
  options.write_plots = false;
  options.output_interval_s = 0.005;  // a coarser series: the test checks formulas, not the dynamics
  return options;
}

class SectionStressStage : public ::testing::Test {
 protected:
  void SetUp() override {
    dir_ = fs::temp_directory_path() / ("simchair_aa_" + std::to_string(::getpid()));
    fs::remove_all(dir_);
  }
  void TearDown() override { fs::remove_all(dir_); }
  fs::path dir_;
};

TEST_F(SectionStressStage, ColumnsAreNavierOnTheSectionForces) {
  const Installation inst = LoadInstallation(ReferenceInstallationFile());
  RunSimulateStage(inst, Lc6(), dir_, Log(Log::Level::kQuiet));
  TableReadOptions read;
  read.layout = TableLayout::kFree;
  const SpringTable ts = ReadSpringTable(dir_ / "timeseries.csv", read);
  // ROUND 70, K_t 1.6 / 1.3: at +x1, sigma = K (N/A - Mb_y/W), tau = K_s (T/W_t + 4/3 Q_y/A).
  const double d = 0.070, A = std::numbers::pi * d * d / 4, W = std::numbers::pi * d * d * d / 32;
  const Eigen::VectorXd N = ts.Column("N_AA_N"), My = ts.Column("Mb_AA_y_Nm"), Mx = ts.Column("Mb_AA_x_Nm");
  const Eigen::VectorXd T = ts.Column("T_AA_Nm"), Qy = ts.Column("Q_AA_y_N");
  const Eigen::VectorXd sx = ts.Column("sigma_AA_xp_MPa"), tx = ts.Column("tau_AA_xp_MPa");
  const Eigen::VectorXd sy = ts.Column("sigma_AA_ym_MPa"), vm = ts.Column("vm_AA_max_MPa");
  // Every number in the file is rounded to kTimeseriesSignificantDigits: the
  // stresses recomputed from the rounded forces differ from the written ones
  // by at most that rounding of each term and of the result (plus 1e-9 MPa).
  const double r = 0.5 * std::pow(10.0, 1 - kTimeseriesSignificantDigits);
  auto rounding = [r](double terms, double result) { return r * (terms + std::abs(result)) + 1e-9; };
  double peak = 0.0;
  for (Eigen::Index i = 0; i < ts.values.rows(); ++i) {
    const double sigma = 1.6 * (N(i) / A - My(i) / W) / 1e6;
    EXPECT_NEAR(sx(i), sigma, rounding(1.6 * (std::abs(N(i) / A) + std::abs(My(i) / W)) / 1e6, sigma));
    const double sigma_y = 1.6 * (N(i) / A - Mx(i) / W) / 1e6;
    EXPECT_NEAR(sy(i), sigma_y, rounding(1.6 * (std::abs(N(i) / A) + std::abs(Mx(i) / W)) / 1e6, sigma_y));
    const double tau = 1.3 * (T(i) / (2 * W) + 4.0 / 3.0 * Qy(i) / A) / 1e6;
    EXPECT_NEAR(tx(i), tau, rounding(1.3 * (std::abs(T(i) / (2 * W)) + std::abs(4.0 / 3.0 * Qy(i) / A)) / 1e6, tau));
    EXPECT_GE(vm(i), std::sqrt(sigma * sigma + 3 * tau * tau) * (1 - 4 * r) - 1e-6);  // the largest of the points
    double largest = 0.0;
    for (const char* p : {"xp", "xpyp", "yp", "xmyp", "xm", "xmym", "ym", "xpym"}) {
      const double s = ts.values(i, ts.ColumnIndex(std::string("sigma_AA_") + p + "_MPa"));
      const double t = ts.values(i, ts.ColumnIndex(std::string("tau_AA_") + p + "_MPa"));
      largest = std::max(largest, std::sqrt(s * s + 3 * t * t));
    }
    EXPECT_NEAR(vm(i), largest, 4 * r * largest + 1e-9);
    peak = std::max(peak, std::abs(sigma));
  }
  EXPECT_GT(peak, 50.0);  // LC6 loads the shank: tens of MPa, not round-off
  EXPECT_EQ(StressColumns(ts), 17);
}

TEST_F(SectionStressStage, CyclesAreTheRainflowOfEachPointsStress) {
  const Installation inst = LoadInstallation(ReferenceInstallationFile());
  SimulateOptions every_sample = Lc6();
  every_sample.full_timeseries = true;  // the cycles are counted on every sample; compare with all of them
  RunSimulateStage(inst, every_sample, dir_, Log(Log::Level::kQuiet));
  TableReadOptions read;
  read.layout = TableLayout::kFree;
  read.minimum_rows = 0;
  const SpringTable ts = ReadSpringTable(dir_ / "timeseries.csv", read);
  const SpringTable cycles = ReadSpringTable(dir_ / kSectionCyclesFile, read);
  ASSERT_NE(cycles.metadata.Find("points"), nullptr);
  EXPECT_EQ(*cycles.metadata.Find("points"), "0=xp 1=xpyp 2=yp 3=xmyp 4=xm 5=xmym 6=ym 7=xpym");
  // Point 6 (ym): the sum of 2 n r is the series' total variation; the
  // largest range its max - min. The cycles are counted on the unrounded
  // samples, the file holds them rounded to kTimeseriesSignificantDigits
  // (relative r each): the bounds below are that rounding summed over the
  // terms (1e-9 MPa for the cycle table's own digits).
  const double r = 0.5 * std::pow(10.0, 1 - kTimeseriesSignificantDigits);
  const Eigen::VectorXd sigma = ts.Column("sigma_AA_ym_MPa");
  double variation = 0.0, variation_rounding = 0.0;
  for (Eigen::Index i = 1; i < sigma.size(); ++i) {
    variation += std::abs(sigma(i) - sigma(i - 1));
    variation_rounding += r * (std::abs(sigma(i)) + std::abs(sigma(i - 1)));
  }
  double counted = 0.0, largest = 0.0;
  for (Eigen::Index row = 0; row < cycles.values.rows(); ++row) {
    if (cycles.values(row, 0) != 6) continue;
    counted += 2 * cycles.values(row, 3) * cycles.values(row, 1);
    largest = std::max(largest, cycles.values(row, 1));
  }
  EXPECT_NEAR(counted, variation, variation_rounding + 1e-9);
  EXPECT_NEAR(largest, sigma.maxCoeff() - sigma.minCoeff(),
              r * (std::abs(sigma.maxCoeff()) + std::abs(sigma.minCoeff())) + 1e-9);
  // The bounds must stay meaningful: the variation's is about 0.1 % of it
  // (its samples are large against their steps), the range's 1e-5.
  EXPECT_LT(variation_rounding, 2e-3 * variation);
}

TEST_F(SectionStressStage, TheSectionReachesTheInputHashAndFatigueDoesNot) {
  const Installation reference = LoadInstallation(ReferenceInstallationFile());
  const std::string base = SimulateStageInputHash(reference, Lc6());
  EXPECT_NE(SimulateStageInputHash(Edited("K_t_normal = 1.6", "K_t_normal = 1.7"), Lc6()), base);
  EXPECT_NE(SimulateStageInputHash(Edited("K_t_shear = 1.3", "K_t_shear = 1.0"), Lc6()), base);
  EXPECT_NE(SimulateStageInputHash(Edited("\"ROUND 70\"", "\"CHS 70x10\""), Lc6()), base);
  EXPECT_EQ(SimulateStageInputHash(Edited("partial_factor = 1.35", "partial_factor = 1.2"), Lc6()), base);
  EXPECT_EQ(SimulateStageInputHash(Edited("hours_per_year = 1500.0", "hours_per_year = 2000.0"), Lc6()), base);
}

TEST_F(SectionStressStage, PositionOnlyFormWritesNoStresses) {
  std::string text = ReferenceText();
  text = text.substr(0, text.find("# Fatigue of section A-A"));
  for (const auto& [from, to] : std::vector<std::pair<std::string, std::string>>{
           {"[grip.section_aa]", ""}, {"centre = [0.05, 0.0, -0.06]", "section_aa = [0.05, 0.0, -0.06]"},
           {"designation = \"ROUND 70\"", ""}, {"K_t_normal = 1.6", ""}, {"K_t_shear = 1.3", ""}})
    text.replace(text.find(from), from.size(), to);
  const Installation inst = ParseInstallation(text, ReferenceInstallationFile());
  RunSimulateStage(inst, Lc6(), dir_, Log(Log::Level::kQuiet));
  EXPECT_FALSE(fs::exists(dir_ / kSectionCyclesFile));
  TableReadOptions read;
  read.layout = TableLayout::kFree;
  EXPECT_EQ(StressColumns(ReadSpringTable(dir_ / "timeseries.csv", read)), 0);
}

TEST_F(SectionStressStage, BadDesignationWritesNothing) {
  const Installation inst = Edited("\"ROUND 70\"", "\"HEB 200\"");
  try {
    RunSimulateStage(inst, Lc6(), dir_, Log(Log::Level::kQuiet));
    FAIL() << "expected InputError";
  } catch (const InputError& e) {
    EXPECT_THAT(e.what(), ::testing::HasSubstr("saloberkopf-like.toml: grip.section_aa.designation: designation \"HEB 200\""));
  }
  EXPECT_FALSE(fs::exists(dir_ / "timeseries.csv"));
}

}  // namespace
}  // namespace simchair::section_stress_history_test
