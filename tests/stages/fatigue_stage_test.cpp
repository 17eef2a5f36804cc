// The fatigue stage (issue 18) on hand-made cycle tables for the reference
// spectrum: damage per passage, per year and years to D = 1 by hand; the
// summary column; the stage's input hash follows [fatigue] and the cycles;
// a spectrum passage that is missing is an error.
#include "stages/fatigue_stage.h"

#include <gmock/gmock.h>
#include <gtest/gtest.h>

#include <fstream>
#include <nlohmann/json.hpp>
#include <unistd.h>

#include "core/error.h"

namespace simchair::fatigue_stage_test {
namespace {

namespace fs = std::filesystem;

const fs::path kReference = fs::path(SIMCHAIR_SOURCE_DIR) / "data/reference/saloberkopf-like.toml";

std::string ReferenceText() {
  std::ifstream in(kReference);
  return {std::istreambuf_iterator<char>(in), std::istreambuf_iterator<char>()};
}

Installation Edited(const std::string& from, const std::string& to) {
  std::string text = ReferenceText();
  text.replace(text.find(from), from.size(), to);
  return ParseInstallation(text, kReference);
}

class FatigueStage : public ::testing::Test {
 protected:
  void SetUp() override {
    dir_ = fs::temp_directory_path() / ("simchair_fatigue_" + std::to_string(::getpid()));
    fs::remove_all(dir_);
    fs::create_directories(dir_ / "out");
    // The reference spectrum: LC 1, 3, 4, 5, 6 at 2.6 m/s. LC6 has one cycle
    // of 150 MPa at xp and half a cycle of 100 MPa at xm; the others none.
    for (const int id : {1, 3, 4, 5, 6}) {
      SpringTable t;
      t.metadata = NewTableMetadata("test", "0");
      t.metadata.entries.push_back({"points", "0=xp 1=xm"});
      t.columns = {"point_index", "range_MPa", "mean_MPa", "count_cycles"};
      if (id == 6) {
        t.values.resize(3, 4);
        t.values << 0, 150, 20, 1,  //
            0, 10, 0, 0.5,           // below the cut-off: no damage
            1, 100, -5, 0.5;
      } else {
        t.values.resize(0, 4);
      }
      const fs::path file = dir_ / ("lc" + std::to_string(id) + ".csv");
      WriteSpringTable(file, t);
      files_.push_back({id, 2.6, file});
    }
  }
  void TearDown() override { fs::remove_all(dir_); }
  fs::path dir_;
  std::vector<PassageCyclesFile> files_;
};

// By hand: Delta_sigma_C = 160 MPa, gamma_Mf = 1.35, gamma_Ff = 1.
//   xp: 1.35 x 150 = 202.5 MPa >= knee: D = (202.5/160)^3 / 2e6 = 1.013643e-6 per LC6 passage
//   xm: 1.35 x 100 = 135 MPa >= knee (117.9): D = 0.5 (135/160)^3 / 2e6 = 1.501694e-7
//   per year at xp: 9 x 1500 x 0.30 x 1.013643e-6 = 4.105255e-3 -> 243.590 years
//   over 40 years: D = 0.164210; Delta_sigma_E,2 = 160 x 0.164210^(1/3) / 1.35 = 64.901 MPa
TEST_F(FatigueStage, DamageTableByHand) {
  const Installation inst = LoadInstallation(kReference);
  GnuplotSession plotter(Log(Log::Level::kQuiet), GnuplotSession::Start::kAtFirstPlot);
  RunFatigueStage(inst, files_, dir_ / "out", plotter, Log(Log::Level::kQuiet));
  TableReadOptions read;
  read.layout = TableLayout::kFree;
  const SpringTable damage = ReadSpringTable(dir_ / "out" / "damage.csv", read);
  ASSERT_EQ(damage.values.rows(), 5);
  EXPECT_EQ(damage.values(4, damage.ColumnIndex("load_case_id")), 6);
  EXPECT_NEAR(damage.values(4, damage.ColumnIndex("damage_per_passage")), 1.013643e-6, 1e-12);
  EXPECT_NEAR(damage.values(4, damage.ColumnIndex("damage_per_year")), 4.105255e-3, 1e-9);
  EXPECT_EQ(damage.values(4, damage.ColumnIndex("damage_fraction")), 1.0);
  EXPECT_EQ(damage.values(4, damage.ColumnIndex("max_range_MPa")), 150.0);
  EXPECT_EQ(damage.values(4, damage.ColumnIndex("passages_per_year")), 9 * 1500 * 0.3);
  EXPECT_EQ(damage.values(0, damage.ColumnIndex("damage_per_year")), 0.0);
  std::ifstream in(dir_ / "out" / "fatigue.json");
  const nlohmann::json j = nlohmann::json::parse(in);
  EXPECT_EQ(j["governing_point"], "xp");
  EXPECT_NEAR(j["years_to_damage_1"].get<double>(), 243.590, 1e-3);
  EXPECT_NEAR(j["damage_per_year_by_point"]["xm"].get<double>(), 4050 * 1.501694e-7, 1e-9);  // 7 digits by hand
  EXPECT_NEAR(j["damage_over_design_life"].get<double>(), 0.164210, 1e-6);
  EXPECT_NEAR(j["equivalent_range_2e6_MPa"].get<double>(), 64.901, 1e-3);
  EXPECT_TRUE(fs::exists(dir_ / "out" / "section.html"));

  SpringTable summary;
  summary.columns = {"load_case_id", "speed_m_per_s"};
  summary.values.resize(2, 2);
  summary.values << 6, 2.6, 2, 2.6;
  AppendDamageColumn(dir_ / "out", &summary);
  EXPECT_EQ(summary.columns.back(), "damage_per_passage");
  EXPECT_NEAR(summary.values(0, 2), 1.013643e-6, 1e-12);
  EXPECT_EQ(summary.values(1, 2), 0.0);  // not simulated here
}

TEST_F(FatigueStage, InputHashFollowsFatigueAndTheCyclesOnly) {
  const Installation inst = LoadInstallation(kReference);
  const std::string base = FatigueStageInputHash(inst, files_);
  EXPECT_EQ(FatigueStageInputHash(inst, files_), base);
  EXPECT_NE(FatigueStageInputHash(Edited("partial_factor = 1.35", "partial_factor = 1.25"), files_), base);
  EXPECT_NE(FatigueStageInputHash(Edited("hours_per_year = 1500.0", "hours_per_year = 1600.0"), files_), base);
  EXPECT_NE(FatigueStageInputHash(Edited("delta_sigma_c = 160.0e6", "delta_sigma_c = 140.0e6"), files_), base);
  EXPECT_NE(FatigueStageInputHash(Edited("share = 0.40", "share = 0.30 }, { load_case = 2, speed = 2.6, share = 0.10"),
                                  files_), base);
  // Comments and other tables do not count (simulate's own hash takes those).
  EXPECT_EQ(FatigueStageInputHash(Edited("torsion_stiffness = 2.4e4", "torsion_stiffness = 2.5e4"), files_), base);
  EXPECT_EQ(FatigueStageInputHash(Edited("# gamma_Ff", "# the load factor"), files_), base);
  std::ofstream(files_[0].file, std::ios::app) << "0,1,0,0.5\n";
  EXPECT_NE(FatigueStageInputHash(inst, files_), base);
}

TEST_F(FatigueStage, MissingSpectrumPassageOrBadTableIsAnError) {
  const Installation inst = LoadInstallation(kReference);
  GnuplotSession plotter(Log(Log::Level::kQuiet), GnuplotSession::Start::kAtFirstPlot);
  std::vector<PassageCyclesFile> without_lc6(files_.begin(), files_.end() - 1);
  EXPECT_THROW(
      {
        try {
          RunFatigueStage(inst, without_lc6, dir_ / "out", plotter, Log(Log::Level::kQuiet));
        } catch (const InputError& e) {
          EXPECT_THAT(e.what(), ::testing::HasSubstr("fatigue.spectrum: load case 6 at 2.6 m/s was not simulated"));
          throw;
        }
      },
      InputError);
  std::ofstream(files_[0].file, std::ios::app) << "0,abc,0,0.5\n";
  EXPECT_THROW(RunFatigueStage(inst, files_, dir_ / "out", plotter, Log(Log::Level::kQuiet)), InputError);
  EXPECT_FALSE(fs::exists(dir_ / "out" / "damage.csv"));
}

}  // namespace
}  // namespace simchair::fatigue_stage_test
