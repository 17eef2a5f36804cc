// The simulate stage and `simchair simulate`: outputs, bad input, no partial output.
#include "stages/simulate_stage.h"

#include <gtest/gtest.h>

#include <cstdlib>
#include <fstream>
#include <nlohmann/json.hpp>
#include <sstream>

#include "core/error.h"
#include "core/table_provenance.h"
#include "tests/dynamics/dynamics_test_support.h"

namespace simchair::simulate_stage_test {
namespace {

namespace fs = std::filesystem;

SpringTable ReadTimeseries(const fs::path& file) {
  std::ifstream in(file);
  SpringTable t;
  std::string line;
  std::vector<std::vector<double>> rows;
  while (std::getline(in, line)) {
    if (line.empty()) continue;
    if (line[0] == '#') {
      if (line.rfind("# input_hash: ", 0) == 0) t.metadata.input_hash = line.substr(14);
      if (line.rfind("# significant_digits: ", 0) == 0) t.metadata.entries.push_back({"significant_digits", line.substr(22)});
      continue;
    }
    std::stringstream s(line);
    std::string cell;
    if (t.columns.empty()) {
      while (std::getline(s, cell, ',')) t.columns.push_back(cell);
      continue;
    }
    rows.emplace_back();
    while (std::getline(s, cell, ',')) rows.back().push_back(std::stod(cell));
  }
  t.values.resize(static_cast<Eigen::Index>(rows.size()), static_cast<Eigen::Index>(t.columns.size()));
  for (size_t i = 0; i < rows.size(); ++i)
    for (size_t j = 0; j < t.columns.size(); ++j) t.values(i, j) = rows[i].at(j);
  return t;
}

class SimulateStageTest : public ::testing::Test {
 protected:
  void SetUp() override {
    installation_ = LoadInstallation(testing::ReferenceInstallationFile());
    dir_ = fs::temp_directory_path() / ("simchair_simulate_test_" + std::to_string(::getpid()) + "_" +
                                        ::testing::UnitTest::GetInstance()->current_test_info()->name());
    fs::remove_all(dir_);
    fs::create_directories(dir_ / "tables");
    const PassageTables t = testing::SyntheticTables(installation_);
    WriteSpringTable(dir_ / "tables/liner_moment.csv", *t.liner);
    WriteSpringTable(dir_ / "tables/hold_down_ring.csv", *t.hold_down);
    WriteSpringTable(dir_ / "tables/guide_ring_effective_offsets.csv", *t.guide_ring);
  }
  void TearDown() override { fs::remove_all(dir_); }

  SimulateOptions Options(int load_case, double speed) const {
    SimulateOptions o;
    o.load_case_id = load_case;
    o.speed_m_per_s = speed;
    o.liner_table = dir_ / "tables/liner_moment.csv";
    o.hold_down_table = dir_ / "tables/hold_down_ring.csv";
    o.guide_ring_table = dir_ / "tables/guide_ring_effective_offsets.csv";
    o.output_interval_s = 0.01;
    return o;
  }

  static std::string ErrorOf(const std::function<void()>& f) {
    try {
      f();
    } catch (const InputError& e) {
      return e.what();
    }
    return "no InputError";
  }

  Installation installation_;
  fs::path dir_;
  Log log_{Log::Level::kQuiet};
};

TEST_F(SimulateStageTest, WritesTimeseriesSummaryAndPlotsConsistently) {
  const fs::path out = dir_ / "out";
  const PassageSummary summary = RunSimulateStage(installation_, Options(6, 2.6), out, log_);
  ASSERT_TRUE(fs::exists(out / "timeseries.csv"));
  ASSERT_TRUE(fs::exists(out / "summary.json"));
  // Issue 6 names the column "phase" (dimensionless), which core's table
  // reader refuses (it wants a unit suffix), so the test parses the CSV itself.
  const SpringTable ts = ReadTimeseries(out / "timeseries.csv");
  const std::vector<std::string> head = {"t_s", "s_m", "phase", "phi_rad", "beta_rad", "chi_rad", "phi_dot_rad_s",
                                         "beta_dot_rad_s", "chi_dot_rad_s", "C_x_N", "C_y_N", "C_z_N", "MC_x_Nm",
                                         "MC_y_Nm", "MC_z_Nm"};
  EXPECT_EQ(std::vector<std::string>(ts.columns.begin(), ts.columns.begin() + 15), head);
  for (const char* name : {"A_x_N", "MA_y_Nm", "N_AA_N", "Mb_AA_x_Nm", "T_AA_Nm", "C2_z_N", "guide_ring_F_h_N"})
    EXPECT_NO_THROW(ts.ColumnIndex(name)) << name;
  const double duration = summary.duration_s;
  EXPECT_EQ(ts.values.rows(), static_cast<Eigen::Index>(std::floor(duration / 0.01 + 1e-9)) + 2);
  // Written at kTimeseriesSignificantDigits (6): rounding <= 0.5e-5 relative.
  const double rounding = 0.5 * std::pow(10.0, 1 - kTimeseriesSignificantDigits);
  EXPECT_NEAR(ts.values(ts.values.rows() - 1, 0), duration, rounding * duration);
  ASSERT_NE(ts.metadata.Find("significant_digits"), nullptr);
  EXPECT_EQ(*ts.metadata.Find("significant_digits"), std::to_string(kTimeseriesSignificantDigits));
  EXPECT_EQ(ts.metadata.input_hash, SimulateStageInputHash(installation_, Options(6, 2.6)));
  // The summary's peak is the largest magnitude of the column (samples; the
  // boundary samples can only add to it).
  const Eigen::VectorXd mcy = ts.Column("MC_y_Nm");
  EXPECT_GE(std::abs(summary.Peak("MC_y_Nm").value), mcy.cwiseAbs().maxCoeff() * (1.0 - rounding));
  EXPECT_LE(summary.mc_pin_axis_ratio, 1e-12);
  EXPECT_LE(summary.ma_free_axes_ratio, 1e-12);
  std::ifstream in(out / "summary.json");
  const nlohmann::json j = nlohmann::json::parse(in);
  EXPECT_EQ(j["load_case"], 6);
  EXPECT_DOUBLE_EQ(j["peaks"]["MC_y_Nm"]["value"].get<double>(), summary.Peak("MC_y_Nm").value);
  EXPECT_GT(j["integrator"]["accepted_steps"].get<long>(), 10);
  EXPECT_GT(j["integrator"]["rhs_evaluations"].get<long>(), j["integrator"]["accepted_steps"].get<long>());
  EXPECT_TRUE(j.contains("ring_contacts"));
  EXPECT_TRUE(j["checks"]["max_abs_MC_x_over_max_abs_MC"].get<double>() < 1e-12);
  for (const char* name : {"C_x_N", "MC_z_Nm", "A_z_N", "N_AA_N", "Mb_AA_y_Nm", "C_abs_N"})
    EXPECT_TRUE(j["peaks"].contains(name)) << name;
}

TEST_F(SimulateStageTest, BadInputIsAClearErrorAndWritesNothing) {
  const fs::path out = dir_ / "out";
  EXPECT_NE(ErrorOf([&] { RunSimulateStage(installation_, Options(6, 0.0), out, log_); }).find("--speed = 0 m/s"),
            std::string::npos);
  EXPECT_NE(ErrorOf([&] { RunSimulateStage(installation_, Options(6, -2.6), out, log_); }).find("expected a rope speed of 0.2 .. 12 m/s"),
            std::string::npos);
  const std::string lc = ErrorOf([&] { RunSimulateStage(installation_, Options(9, 2.6), out, log_); });
  EXPECT_NE(lc.find("no load case with id 9"), std::string::npos) << lc;
  SimulateOptions missing = Options(6, 2.6);
  missing.guide_ring_table = dir_ / "tables/nope.csv";
  EXPECT_NE(ErrorOf([&] { RunSimulateStage(installation_, missing, out, log_); }).find("nope.csv: not found"),
            std::string::npos);
  // A liner table that the swing leaves (LC6 swings out beyond 0.1 rad).
  WriteSpringTable(dir_ / "tables/short_liner.csv", testing::SyntheticLinerTable(0.1));
  SimulateOptions short_liner = Options(6, 2.6);
  short_liner.liner_table = dir_ / "tables/short_liner.csv";
  const std::string range = ErrorOf([&] { RunSimulateStage(installation_, short_liner, out, log_); });
  EXPECT_NE(range.find("short_liner.csv"), std::string::npos) << range;
  EXPECT_NE(range.find("does not cover the motion"), std::string::npos) << range;
  EXPECT_FALSE(fs::exists(out)) << "no partial output";
}

TEST_F(SimulateStageTest, RingsAndLiftCanBeSwitchedOffOneAtATime) {
  SimulateOptions off = Options(6, 2.6);
  off.hold_down_ring_on = false;
  off.guide_ring_on = false;
  off.hold_down_table.clear();  // not read when off
  off.guide_ring_table.clear();
  const PassageSimulation s = SimulatePassage(installation_, off, ReadPassageTables(off));
  EXPECT_TRUE(s.summary.contacts.empty());
  EXPECT_EQ(s.summary.hold_down_moment_peak.value, 0.0);
  SimulateOptions no_lift = Options(6, 2.6);
  no_lift.lift_m = 0.0;
  const PassageSimulation a = SimulatePassage(installation_, no_lift, ReadPassageTables(no_lift));
  const PassageSimulation b = SimulatePassage(installation_, Options(6, 2.6), ReadPassageTables(Options(6, 2.6)));
  EXPECT_NE(a.summary.Peak("C_x_N").value, b.summary.Peak("C_x_N").value);
  EXPECT_NE(SimulateStageInputHash(installation_, no_lift), SimulateStageInputHash(installation_, Options(6, 2.6)));
  // The initial state overrides.
  SimulateOptions start = Options(6, 2.6);
  start.phi0_rad = 0.05;
  start.chi0_rad = -0.01;
  const PassageSimulation c = SimulatePassage(installation_, start, ReadPassageTables(start));
  // They hold where the chair reaches the wheel (the default "entry" state) ...
  int found = 0;
  for (const PassageSample& sample : c.result.boundary_samples) {
    if (sample.t_s != c.summary.t_initial_s) continue;
    EXPECT_EQ(sample.q, Eigen::Vector3d(0.05, 0.0, -0.01));
    ++found;
  }
  EXPECT_GE(found, 1);
  // ... or at the start of phase 1.
  Installation at_start = installation_;
  at_start.simulation.initial_state = SimulationControls::InitialState::kStart;
  const PassageSimulation d = SimulatePassage(at_start, start, ReadPassageTables(start));
  EXPECT_EQ(d.result.samples.front().q, Eigen::Vector3d(0.05, 0.0, -0.01));
}

// Issue 14: a ring table made for other installation values is refused,
// naming both values, unless passed on purpose.
TEST_F(SimulateStageTest, ARingTableMadeForAnotherDesignIsRefusedUnlessAccepted) {
  // The insert curve of a 25 mm insert under a file that says 30 mm.
  Installation other = installation_;
  other.hold_down_ring.insert_thickness_m = 0.025;
  installation_.hold_down_ring.insert_thickness_m = 0.030;
  SpringTable hold_down = testing::SyntheticHoldDownTable(other.hold_down_ring.contact_angle_rad);
  hold_down.metadata.entries.push_back({"out_of_range", "linear"});  // as combine writes it
  AddProvenance(HoldDownTableProvenance(other), &hold_down.metadata);
  WriteSpringTable(dir_ / "tables/hold_down_ring.csv", hold_down);
  SpringTable guide_ring = testing::SyntheticGuideRingTable();
  AddProvenance(GuideRingTableProvenance(installation_), &guide_ring.metadata);  // this one fits
  WriteSpringTable(dir_ / "tables/guide_ring_effective_offsets.csv", guide_ring);
  const fs::path out = dir_ / "out";
  const std::string error = ErrorOf([&] { RunSimulateStage(installation_, Options(5, 2.6), out, log_); });
  EXPECT_NE(error.find("hold_down_ring.csv"), std::string::npos) << error;
  // The value that differs, by name and both values; the rest (the hash of the rubber and FE controls) fits.
  EXPECT_NE(error.find("made_for.hold_down_ring.insert_thickness_m: the table was made for 0.025, the installation "
                       "has 0.03"),
            std::string::npos)
      << error;
  EXPECT_EQ(error.find("made_for.hold_down_ring.insert:"), std::string::npos) << error;
  EXPECT_EQ(error.find("guide_ring"), std::string::npos) << error;
  EXPECT_NE(error.find("--accept-table-mismatch"), std::string::npos) << error;
  EXPECT_FALSE(fs::exists(out));
  SimulateOptions on_purpose = Options(5, 2.6);
  on_purpose.accept_table_mismatch = true;
  on_purpose.write_plots = false;
  EXPECT_NO_THROW(RunSimulateStage(installation_, on_purpose, out, log_));
  EXPECT_TRUE(fs::exists(out / "summary.json"));
  // A table that makes no claim is not checked.
  WriteSpringTable(dir_ / "tables/hold_down_ring.csv",
                   testing::SyntheticHoldDownTable(installation_.hold_down_ring.contact_angle_rad));
  SimulateOptions unclaimed = Options(5, 2.6);
  unclaimed.write_plots = false;
  EXPECT_NO_THROW(RunSimulateStage(installation_, unclaimed, dir_ / "out2", log_));
}

// The liner table is evaluated at the rope tension fit-liner was given: one
// fitted at 180 kN under a file that says 220 kN is refused, naming both.
TEST_F(SimulateStageTest, ALinerTableFittedAtAnotherRopeTensionIsRefusedUnlessAccepted) {
  Installation at_180 = installation_;
  at_180.rope.tension_N = 180.0e3;
  installation_.rope.tension_N = 220.0e3;
  SpringTable liner = testing::SyntheticLinerTable();
  AddProvenance(LinerTableProvenance(at_180), &liner.metadata);
  WriteSpringTable(dir_ / "tables/liner_moment.csv", liner);
  const std::string error = ErrorOf([&] { RunSimulateStage(installation_, Options(6, 2.6), dir_ / "out", log_); });
  EXPECT_NE(error.find("liner_moment.csv: made for other installation values"), std::string::npos) << error;
  EXPECT_NE(error.find("made_for.rope.tension_N: the table was made for 180000, the installation has 220000"),
            std::string::npos)
      << error;
  EXPECT_EQ(error.find("liner.pull_test"), std::string::npos) << error;  // the same pull test
  SimulateOptions on_purpose = Options(6, 2.6);
  on_purpose.accept_table_mismatch = true;
  on_purpose.write_plots = false;
  EXPECT_NO_THROW(RunSimulateStage(installation_, on_purpose, dir_ / "out", log_));
  // The same tension: accepted without the flag.
  installation_.rope.tension_N = 180.0e3;
  SimulateOptions plain = Options(6, 2.6);
  plain.write_plots = false;
  EXPECT_NO_THROW(RunSimulateStage(installation_, plain, dir_ / "out2", log_));
}

// Every value the ring tables depend on is recorded by name (and the rest as a
// hash), each reading back as the installation's value.
TEST(TableProvenance, TheRingAndLinerTablesNameTheValuesTheyDependOn) {
  const Installation inst = LoadInstallation(testing::ReferenceInstallationFile());
  const auto has = [](const TableProvenance& p, const std::string& key, const std::string& value) {
    for (const auto& [k, v] : p)
      if (k == key) return value.empty() || v == value;
    return false;
  };
  const TableProvenance hd = HoldDownTableProvenance(inst);
  EXPECT_TRUE(has(hd, "hold_down_ring.insert_thickness_m", "0.025"));
  EXPECT_TRUE(has(hd, "hold_down_ring.head_radius_m", "0.03"));
  EXPECT_TRUE(has(hd, "hold_down_ring.insert", ""));
  const TableProvenance gr = GuideRingTableProvenance(inst);
  EXPECT_TRUE(has(gr, "guide_ring.steel.radius_m", "2.242328"));
  EXPECT_TRUE(has(gr, "guide_ring.position_deg", "15"));
  EXPECT_TRUE(has(gr, "guide_ring.arm_radius_m", "0.0445"));
  const TableProvenance li = LinerTableProvenance(inst);
  EXPECT_TRUE(has(li, "rope.tension_N", "180000"));
  EXPECT_TRUE(has(li, "liner.pull_test", ""));
  // The placement on the wheel is not a table's input: moving a ring changes no claim.
  Installation moved = inst;
  PlaceHoldDownInsertAt(&moved, testing::Deg(-6.0));
  moved.guide_ring.steel.height_m += 0.01;
  moved.hold_down_ring.lead_in_angle_rad = testing::Deg(10.0);
  EXPECT_EQ(HoldDownTableProvenance(moved), hd);
  EXPECT_EQ(GuideRingTableProvenance(moved), gr);
  // A different friction of the insert is.
  Installation softer = inst;
  softer.hold_down_ring.friction += 0.1;
  EXPECT_FALSE(HoldDownTableProvenance(softer) == hd);
}

TEST_F(SimulateStageTest, InputHashFollowsTableContents) {
  const std::string before = SimulateStageInputHash(installation_, Options(6, 2.6));
  WriteSpringTable(dir_ / "tables/liner_moment.csv", testing::SyntheticLinerTable(0.55));
  EXPECT_NE(SimulateStageInputHash(installation_, Options(6, 2.6)), before);
  EXPECT_NE(SimulateStageInputHash(installation_, Options(5, 2.6)), SimulateStageInputHash(installation_, Options(6, 2.6)));
}

int RunCommand(const std::string& command, std::string* output) {
  const std::string file = (fs::temp_directory_path() / ("simchair_cmd_" + std::to_string(::getpid()))).string();
  const int status = std::system((command + " > " + file + " 2>&1").c_str());
  std::ifstream in(file);
  std::stringstream s;
  s << in.rdbuf();
  *output = s.str();
  fs::remove(file);
  return WEXITSTATUS(status);
}

TEST_F(SimulateStageTest, CommandLine) {
  const std::string base = std::string(SIMCHAIR_BINARY) + " -q simulate " + testing::ReferenceInstallationFile().string();
  std::string output;
  EXPECT_EQ(RunCommand(base + " --load-case 1 --speed 2.6 --dt-out 0.01 --tables " + (dir_ / "tables").string() +
                           " --out " + (dir_ / "cli").string(),
                       &output),
            0)
      << output;
  EXPECT_TRUE(fs::exists(dir_ / "cli/timeseries.csv"));
  EXPECT_TRUE(fs::exists(dir_ / "cli/summary.json"));
  // Default table layout of `simchair run`: DIR/../fit-liner, DIR/../combine.
  fs::create_directories(dir_ / "run/fit-liner");
  fs::create_directories(dir_ / "run/combine");
  fs::copy_file(dir_ / "tables/liner_moment.csv", dir_ / "run/fit-liner/liner_moment.csv");
  fs::copy_file(dir_ / "tables/hold_down_ring.csv", dir_ / "run/combine/hold_down_ring.csv");
  fs::copy_file(dir_ / "tables/guide_ring_effective_offsets.csv", dir_ / "run/combine/guide_ring_effective_offsets.csv");
  EXPECT_EQ(RunCommand(base + " --load-case 5 --speed 1.4 --dt-out 0.01 --phi0-deg -3 --out " +
                           (dir_ / "run/simulate").string(),
                       &output),
            0)
      << output;
  std::ifstream in(dir_ / "run/simulate/summary.json");
  const nlohmann::json j = nlohmann::json::parse(in);
  EXPECT_NEAR(j["initial_state"]["phi_rad"].get<double>(), -3.0 * M_PI / 180.0, 1e-15);
  // The defaults: phi0 where the chair reaches the wheel, the finite transition.
  EXPECT_EQ(j["initial_state"]["kind"], "entry");
  EXPECT_NEAR(j["initial_state"]["t_s"].get<double>(), (5.0 - 0.15) / 1.4, 1e-12);
  EXPECT_EQ(j["entry_exit"]["switch"], "transition");
  EXPECT_FALSE(j.contains("entry_swing_envelope"));
  // The entry-swing envelope from the command line (load case 1: LC5 rests at
  // -7.75 deg on the straight, and its 120 deg phase would enter inside an
  // insert without a lead-in and be refused; issue 27).
  EXPECT_EQ(RunCommand(base + " --load-case 1 --speed 1.4 --dt-out 0.01 --entry-swing-phases 3 --no-plot --out " +
                           (dir_ / "run/envelope").string(),
                       &output),
            0)
      << output;
  std::ifstream envelope_in(dir_ / "run/envelope/summary.json");
  const nlohmann::json e = nlohmann::json::parse(envelope_in);
  ASSERT_TRUE(e.contains("entry_swing_envelope"));
  EXPECT_EQ(e["entry_swing_envelope"]["phases"], 3);
  EXPECT_EQ(e["entry_swing_envelope"]["entry_states"].size(), 3u);
  EXPECT_GE(std::abs(e["entry_swing_envelope"]["peaks"]["MC_abs_Nm"]["value"].get<double>()),
            std::abs(e["peaks"]["MC_abs_Nm"]["value"].get<double>()));
  EXPECT_EQ(RunCommand(base + " --load-case 5 --speed 1.4 --entry-swing-phases 400 --out " + (dir_ / "bad").string(),
                       &output),
            2);
  EXPECT_NE(output.find("--entry-swing-phases"), std::string::npos) << output;
  EXPECT_FALSE(fs::exists(dir_ / "bad"));
  EXPECT_EQ(RunCommand(base + " --load-case 1 --speed 0 --tables " + (dir_ / "tables").string() + " --out " +
                           (dir_ / "bad").string(),
                       &output),
            2);
  EXPECT_NE(output.find("--speed = 0 m/s"), std::string::npos) << output;
  EXPECT_FALSE(fs::exists(dir_ / "bad"));
}

// Issue 15: speeds that cannot be computed (1e-9 ended in bad_alloc, 0.001
// ran for minutes, 0.05 wrote 258 MB, 1e308 was a "solver failure") are bad
// input, exit 2, before anything is integrated or written; speeds inside the
// modelled range but outside the usual 0.5 .. 7 m/s run with a warning.
TEST_F(SimulateStageTest, SpeedsOutsideTheModelledRangeAreBadInput) {
  const std::string base = std::string(SIMCHAIR_BINARY) + " simulate " + testing::ReferenceInstallationFile().string() +
                           " --load-case 6 --no-plot --tables " + (dir_ / "tables").string();
  std::string output;
  for (const char* speed : {"1e-9", "0.001", "0.05", "1e308", "13"}) {
    EXPECT_EQ(RunCommand(base + " --speed " + speed + " --out " + (dir_ / "bad").string(), &output), 2) << speed;
    EXPECT_NE(output.find("expected a rope speed of 0.2 .. 12 m/s"), std::string::npos) << speed << ": " << output;
    EXPECT_FALSE(fs::exists(dir_ / "bad")) << speed;
  }
  EXPECT_EQ(RunCommand(base + " --speed 0.3 --dt-out 0.01 --out " + (dir_ / "slow").string(), &output), 0) << output;
  EXPECT_NE(output.find("warning: --speed: 0.3 m/s is outside the usual chair-lift range 0.5 .. 7 m/s"),
            std::string::npos)
      << output;
  EXPECT_TRUE(fs::exists(dir_ / "slow/summary.json"));
  EXPECT_EQ(RunCommand(base + " --speed 2.6 --dt-out 0.01 --out " + (dir_ / "usual").string(), &output), 0) << output;
  EXPECT_EQ(output.find("warning"), std::string::npos) << output;
}

// The rows a passage keeps are bounded: a clear error naming the interval
// that would do, never an allocation failure.
TEST_F(SimulateStageTest, TooManyTimeseriesRowsIsBadInput) {
  SimulateOptions o = Options(6, 2.6);
  o.output_interval_s = 1e-5;
  const std::string message = ErrorOf([&] { RunSimulateStage(installation_, o, dir_ / "rows", log_); });
  EXPECT_NE(message.find("time-series rows, more than the 200000 simchair keeps"), std::string::npos) << message;
  EXPECT_NE(message.find("expected a larger output interval (--dt-out, [simulation] output_interval)"),
            std::string::npos)
      << message;
  EXPECT_FALSE(fs::exists(dir_ / "rows"));
}

// --dt-out 0 was taken as "not given" (1 ms); --phi0-deg 170 passed though the
// file's phi0_deg stops at 45 deg.
TEST_F(SimulateStageTest, CommandLineValuesAreCheckedLikeTheFile) {
  const std::string base = std::string(SIMCHAIR_BINARY) + " simulate " + testing::ReferenceInstallationFile().string() +
                           " --load-case 6 --speed 2.6 --no-plot --tables " + (dir_ / "tables").string() + " --out " +
                           (dir_ / "bad").string();
  std::string output;
  EXPECT_EQ(RunCommand(base + " --dt-out 0", &output), 2);
  EXPECT_NE(output.find("--dt-out = 0 s: expected a positive output interval"), std::string::npos) << output;
  EXPECT_EQ(RunCommand(base + " --dt-out -1", &output), 2);
  EXPECT_EQ(RunCommand(base + " --phi0-deg 170", &output), 2);
  EXPECT_NE(output.find("--phi0-deg = 170 deg: expected an initial side swing in [-45, 45] deg"), std::string::npos)
      << output;
  EXPECT_FALSE(fs::exists(dir_ / "bad"));
}

// Tables that are wrong but parse: refused with what a physical one looks like.
TEST_F(SimulateStageTest, UnphysicalOrTruncatedTablesAreRefused) {
  const PassageTables good = testing::SyntheticTables(installation_);
  auto expect_refused = [&](const std::string& what, const std::string& message_part) {
    const std::string message = ErrorOf([&] { RunSimulateStage(installation_, Options(6, 2.6), dir_ / "out", log_); });
    EXPECT_NE(message.find(message_part), std::string::npos) << what << ": " << message;
    EXPECT_FALSE(fs::exists(dir_ / "out")) << what;
  };
  SpringTable liner = *good.liner;
  liner.values.col(liner.ColumnIndex("M_Nm")) *= -1.0;
  WriteSpringTable(dir_ / "tables/liner_moment.csv", liner);
  expect_refused("liner sign flipped", "expected the liner's righting moment, M_Nm <= 0 for phi_rad > 0");
  WriteSpringTable(dir_ / "tables/liner_moment.csv", *good.liner);

  SpringTable hold_down = *good.hold_down;
  const Eigen::Index M = hold_down.ColumnIndex("M_Nm");
  ASSERT_GE(hold_down.values.rows(), 3);
  std::swap(hold_down.values(0, M), hold_down.values(1, M));
  WriteSpringTable(dir_ / "tables/hold_down_ring.csv", hold_down);
  expect_refused("hold-down non-monotone", "expected M_Nm non-increasing in phi_rad");
  // A ring only pushes, from zero at first touch (issue 14).
  hold_down = *good.hold_down;
  hold_down.values(hold_down.values.rows() - 1, M) = 50.0;  // the contact angle's row
  WriteSpringTable(dir_ / "tables/hold_down_ring.csv", hold_down);
  expect_refused("hold-down off zero at first touch", "expected 0 at first touch; a ring only pushes");
  WriteSpringTable(dir_ / "tables/hold_down_ring.csv", *good.hold_down);
  SpringTable guide = *good.guide_ring;
  guide.values(1, guide.ColumnIndex("F_h_N")) = -5.0;
  WriteSpringTable(dir_ / "tables/guide_ring_effective_offsets.csv", guide);
  expect_refused("guide ring pulls", "expected F_h_N >= 0, the ring pushing the arm back out");
  WriteSpringTable(dir_ / "tables/guide_ring_effective_offsets.csv", *good.guide_ring);

  // Cut short at a line boundary: the "# rows:" line written with it says so.
  std::ifstream in(dir_ / "tables/guide_ring_effective_offsets.csv");
  std::stringstream text;
  text << in.rdbuf();
  std::string full = text.str();
  full.erase(full.rfind('\n', full.size() - 2) + 1);
  std::ofstream(dir_ / "tables/guide_ring_effective_offsets.csv") << full;
  expect_refused("truncated", "but its '# rows:' line says");
  WriteSpringTable(dir_ / "tables/guide_ring_effective_offsets.csv", *good.guide_ring);
  EXPECT_NO_THROW(RunSimulateStage(installation_, Options(6, 2.6), dir_ / "out", log_));
}

// Issue 15: a reference run wrote 164 MB of 1 ms time series. By default a
// row per 10 ms is written, plus each column's peak sample, so that no peak
// of the samples is lost from the file; --full-timeseries writes them all.
TEST_F(SimulateStageTest, TimeseriesIsWrittenEvery10MsWithEveryPeakUnlessFullIsAsked) {
  SimulateOptions o = Options(6, 2.6);
  o.output_interval_s = 1e-3;
  o.write_plots = false;
  const PassageSummary summary = RunSimulateStage(installation_, o, dir_ / "default", log_);
  o.full_timeseries = true;
  RunSimulateStage(installation_, o, dir_ / "full", log_);
  const SpringTable thin = ReadTimeseries(dir_ / "default/timeseries.csv");
  const SpringTable full = ReadTimeseries(dir_ / "full/timeseries.csv");
  const auto every_10ms = static_cast<Eigen::Index>(std::floor(summary.duration_s / 0.01)) + 2;
  EXPECT_GE(thin.values.rows(), every_10ms - 1);
  EXPECT_LE(thin.values.rows(), every_10ms + static_cast<Eigen::Index>(thin.columns.size()));
  EXPECT_EQ(full.values.rows(), static_cast<Eigen::Index>(std::floor(summary.duration_s / 1e-3 + 1e-9)) + 2);
  EXPECT_LT(fs::file_size(dir_ / "default/timeseries.csv"), fs::file_size(dir_ / "full/timeseries.csv") / 6);
  for (const char* name : {"MC_y_Nm", "C_z_N", "phi_rad", "Mb_AA_x_Nm", "guide_ring_F_h_N"}) {
    EXPECT_EQ(thin.Column(name).cwiseAbs().maxCoeff(), full.Column(name).cwiseAbs().maxCoeff()) << name;
  }
  EXPECT_EQ(thin.values(thin.values.rows() - 1, 0), full.values(full.values.rows() - 1, 0));
  SimulateOptions thin_options = o;
  thin_options.full_timeseries = false;
  EXPECT_NE(SimulateStageInputHash(installation_, o), SimulateStageInputHash(installation_, thin_options));
}

// The round-off of a component that vanishes by the model is written as 0;
// a small but real component, a column without its two siblings and a zero
// vector stay as they are.
TEST(ZeroRoundOffComponents, ZeroesOnlyRoundOffAgainstTheVectorsMagnitude) {
  SpringTable t;
  t.columns = {"t_s", "MC_x_Nm", "MC_y_Nm", "MC_z_Nm", "Q_AA_x_N"};
  t.values.resize(3, 5);
  t.values << 0.0, 1.9e-12, 1500.0, -300.0, 1e-13,  //
      0.001, 2e-6, 1500.0, -300.0, 1e-13,           //
      0.002, 0.0, 0.0, 0.0, 0.0;
  const Eigen::MatrixXd before = t.values;
  ZeroRoundOffComponents(&t);
  EXPECT_EQ(t.values(0, 1), 0.0);  // 1.2e-15 of |M_C|
  EXPECT_EQ(t.values(1, 1), 2e-6);  // 1.3e-9 of |M_C|: kept
  t.values(0, 1) = before(0, 1);
  EXPECT_EQ(t.values, before);
}

}  // namespace
}  // namespace simchair::simulate_stage_test
