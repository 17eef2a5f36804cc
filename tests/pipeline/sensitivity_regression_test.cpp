// `simchair sensitivity FILE --out DIR` (issue 29) on a coarse reference
// (tests/pipeline/coarse_installation.h) with a [sensitivity] table of two
// inputs: liner.swing_damping (read by simulate alone) and the hold-down
// rubber's shear modulus (c10 and c01 scaled together; read by the rubber
// stage, upstream of combine and simulate). ~20 s.
//
// - Each level's numbers are those of a `simchair run` of the same modified
//   file into a directory of its own (no shared cache): sensitivity.csv
//   prints 9 significant digits, so they agree to 1e-8 relative.
// - A level reruns only the stages that read its keys (the damping level
//   reuses rubber and combine from the study's cache).
// - Bad [sensitivity] entries -- an unknown key, a key that is not a number,
//   low > high, a level outside the key's valid range -- are refused before
//   anything runs (exit 2, nothing written), naming the entry.
// - The run's report has "What the loads depend on" with the charts.
#include <gmock/gmock.h>
#include <gtest/gtest.h>
#include <unistd.h>

#include <cmath>
#include <filesystem>
#include <fstream>
#include <sstream>

#include "pipeline/design_sensitivity.h"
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
using testing::RunSimchair;

const char* kStudy = R"(
[sensitivity]
inputs = [
  { key = "liner.swing_damping", low = 500.0, high = 3000.0 },
  { name = "hold-down rubber shear modulus", keys = ["rubbers.hold_down_rubber.c10", "rubbers.hold_down_rubber.c01"], factor = [0.8, 1.2] },
  { key = "hold_down_ring.contact_length", factor = [0.5, 2.0] },
]
)";

// The coarse installation with `table` as its [sensitivity] (in place of the
// reference's), and the insert's contact length the 80 mm assumed before
// issue 30 calibrated the reference's to 18 mm: the stiffer insert this study
// was made with (its base on the insert's steel, the stiffest liner damping
// off it: both regimes in one study).
fs::path WriteStudyInstallation(const fs::path& dir, const std::string& table) {
  const fs::path file = testing::WriteCoarseInstallation(dir, {{"contact_length = 0.018 ", "contact_length = 0.080 "}});
  std::string text = ReadTextFile(file);
  text = text.substr(0, text.find("\n[sensitivity]")) + "\n" + table;
  std::ofstream(file) << text;
  return file;
}

// sensitivity.csv's rows: the level column and each quantity, by column name.
struct StudyRow {
  std::string input, level;
  std::map<std::string, double> values;
};
std::vector<StudyRow> ReadStudy(const fs::path& csv) {
  std::ifstream in(csv);
  std::vector<std::string> header;
  std::vector<StudyRow> rows;
  for (std::string line; std::getline(in, line);) {
    if (line.empty() || line[0] == '#') continue;
    std::vector<std::string> cells;
    std::stringstream s(line);
    for (std::string cell; std::getline(s, cell, ',');) cells.push_back(cell);
    if (header.empty()) {
      header = cells;
      continue;
    }
    StudyRow row{cells[0], cells[2], {}};
    for (std::size_t c = 4; c < cells.size() && c < header.size(); ++c) {
      if (header[c] == "paper_statements_holding" || header[c] == "governing_peaks_validity") continue;  // text
      row.values[header[c]] = cells[c].empty() ? std::nan("") : std::stod(cells[c]);
    }
    rows.push_back(row);
  }
  return rows;
}

class Sensitivity : public ::testing::Test {
 protected:
  static void SetUpTestSuite() {
    root_ = fs::temp_directory_path() / Concat("simchair_sensitivity_", ::getpid());
    fs::remove_all(root_);
    file_ = WriteStudyInstallation(root_, kStudy);
    study_ = RunSimchair(Concat("run ", file_, " --out ", root_ / "plain", " --jobs 2 -q --no-extend-rubber"));  // not the study
    study_ = RunSimchair(Concat("sensitivity ", file_, " --out ", root_ / "study", " --jobs 2"));
  }
  static void TearDownTestSuite() { fs::remove_all(root_); }
  void SetUp() override { ASSERT_EQ(study_.exit_code, 0) << study_.output; }

  static inline fs::path root_, file_;
  static inline testing::CommandResult study_;
};

// The level's installation, run by `simchair run` on its own, gives the same governing numbers.
void ExpectLevelEqualsItsOwnRun(const fs::path& root, const std::string& level, const StudyRow& row) {
  const fs::path level_file = root / "study" / "sensitivity" / "levels" / level / "installation.toml";
  ASSERT_TRUE(fs::exists(level_file)) << level_file;
  const fs::path own = root / Concat("own_", level);
  const auto r = RunSimchair(Concat("-q run ", level_file, " --out ", own, " --jobs 2 --no-extend-rubber"));  // as the study
  ASSERT_TRUE(testing::RunWroteItsResults(r.exit_code)) << r.output;
  const std::vector<double> q = GoverningQuantities(own);
  const auto& names = StudyQuantities();
  ASSERT_EQ(q.size(), names.size());
  for (std::size_t i = 0; i < q.size(); ++i) {
    const double v = row.values.at(names[i].column);
    EXPECT_NEAR(v, q[i], 1e-8 * std::abs(q[i])) << level << " " << names[i].column;
  }
}

// The study's seven rows, with row `index` checked to be `input` at `level`
// and equal to the run of its own modified file in levels/<dir>.
std::vector<StudyRow> RowsWithLevelEqualToItsOwnRun(const fs::path& root, std::size_t index,
                                                    const std::string& input, const std::string& level,
                                                    const std::string& dir) {
  std::vector<StudyRow> rows = ReadStudy(root / "study" / "sensitivity" / "sensitivity.csv");
  if (rows.size() != 7u) {
    ADD_FAILURE() << "the study has " << rows.size() << " rows, expected 7";
    return {};
  }
  EXPECT_EQ(rows[index].input, input);
  EXPECT_EQ(rows[index].level, level);
  ExpectLevelEqualsItsOwnRun(root, dir, rows[index]);
  return rows;
}

TEST_F(Sensitivity, ALevelReadBySimulateAloneEqualsARunOfTheModifiedFile) {
  const std::vector<StudyRow> rows = RowsWithLevelEqualToItsOwnRun(root_, 1, "liner.swing_damping", "500", "1-low");
  ASSERT_EQ(rows.size(), 7u);
  // Less damping, larger loads; the base is the file as it is.
  EXPECT_GT(rows[1].values.at("MC_abs_Nm"), rows[0].values.at("MC_abs_Nm"));
  EXPECT_LT(rows[2].values.at("MC_abs_Nm"), rows[0].values.at("MC_abs_Nm"));
  const std::vector<double> base = GoverningQuantities(root_ / "plain");
  EXPECT_NEAR(rows[0].values.at("C_abs_N"), base[0], 1e-8 * base[0]);
  // It reran no stage upstream of simulate: its rubber is the base's, from the cache.
  const std::string stamp = ReadTextFile(root_ / "study" / "sensitivity" / "levels" / "1-low" / "run" / "rubber" /
                                         "stage.json");
  EXPECT_EQ(stamp, ReadTextFile(root_ / "study" / "rubber" / "stage.json"));
}

TEST_F(Sensitivity, ALevelUpstreamOfTheRubberStageEqualsARunOfTheModifiedFile) {
  RowsWithLevelEqualToItsOwnRun(root_, 4, "hold-down rubber shear modulus", "x1.2", "2-high");
  const std::string level = ReadTextFile(root_ / "study" / "sensitivity" / "levels" / "2-high" / "installation.toml");
  EXPECT_THAT(level, AllOf(HasSubstr("c10 = 660000"), HasSubstr("c01 = 168000")));
}

// The contact length scales the insert's force per metre (stages/rubber_fe_cache.h):
// its levels rerun the rubber stage from the study's FE store, not the FE,
// and still equal a `simchair run` of the modified file, which solves it.
TEST_F(Sensitivity, AContactLengthLevelTakesTheFeSolutionFromTheStoreAndEqualsARunOfTheModifiedFile) {
  RowsWithLevelEqualToItsOwnRun(root_, 6, "hold_down_ring.contact_length", "x2", "3-high");
  EXPECT_THAT(study_.output, HasSubstr("rubber: the FE solution of these inputs (all but the effective lengths) from"));
  // One FE solution per distinct FE problem: the file's (also its contact
  // length levels') and the two modulus levels'.
  int entries = 0;
  for (const auto& e : fs::directory_iterator(root_ / "study" / "sensitivity" / "cache" / "rubber-fe"))
    entries += e.is_directory() && e.path().filename().string()[0] != '.';
  EXPECT_EQ(entries, 3);
  // A longer contact, larger insert forces: the level's rubber table is the file's x2.
  const fs::path base_table = root_ / "study" / "rubber" / "hold_down_insert.csv";
  const fs::path level_table = root_ / "study" / "sensitivity" / "levels" / "3-high" / "run" / "rubber" / "hold_down_insert.csv";
  EXPECT_NE(ReadTextFile(base_table), ReadTextFile(level_table));
}

TEST_F(Sensitivity, TheRunsReportShowsWhatTheLoadsDependOn) {
  const std::string html = ReadTextFile(root_ / "study" / "report" / "index.html");
  EXPECT_THAT(html, AllOf(HasSubstr("<h2>What the loads depend on</h2>"), HasSubstr("tornado_MC_abs_Nm.svg"),
                          HasSubstr("hold-down rubber shear modulus")));
  // A plain run of the file says how to compute it.
  EXPECT_THAT(ReadTextFile(root_ / "plain" / "report" / "index.html"),
              AllOf(HasSubstr("<h2>What the loads depend on</h2>"), HasSubstr("Not computed: <code>simchair sensitivity")));
  EXPECT_THAT(study_.output, HasSubstr("inputs ranked by their largest change"));
  // The paper's statements per level: LC1 touches no ring, LC6 loads the grip most, the curves cover the
  // motion. On the coarse reference LC6 presses the insert past its curve (computed to 40 %); since issue 26
  // it goes on the ring's steel there, a modelled force, so statement 7 holds at the base ("3/3"); the
  // softest liner damping breaks statement 1 ("2/3 (not 1)").
  const std::string csv = ReadTextFile(root_ / "study" / "sensitivity" / "sensitivity.csv");
  EXPECT_THAT(csv, AllOf(HasSubstr(",paper_statements_holding,governing_peaks_validity\n"),
                         HasSubstr(",3/3,"), HasSubstr(",2/3 (not 1),")));
  // Each row says whether its governing peaks rest on computed curves: the base's LC6 is on the insert's
  // steel, and the row says so with the passage that governs, as summary.csv's P_on_steel does.
  const std::vector<StudyRow> rows = ReadStudy(root_ / "study" / "sensitivity" / "sensitivity.csv");
  ASSERT_FALSE(rows.empty());
  const std::string base_validity = GoverningPeaksValidity(root_ / "study");
  EXPECT_NE(csv.find(",3/3," + base_validity + "\n"), std::string::npos) << base_validity;
  EXPECT_THAT(base_validity, AllOf(HasSubstr("|C| (LC6 "), HasSubstr("|M_C| (LC6 "),
                                   HasSubstr("on the steel (hold_down_ring ")));
  EXPECT_THAT(csv, HasSubstr(",3/3,computed curves only\n"));  // the stiffest liner damping stays on the rubber
  EXPECT_EQ(GoverningPeaksValidity(root_ / "plain"), base_validity);
}

TEST_F(Sensitivity, BadEntriesAreRefusedBeforeAnythingRunsNamingThem) {
  const std::vector<std::pair<std::string, std::vector<std::string>>> cases = {
      {R"({ key = "liner.swing_dampning", low = 500.0, high = 3000.0 })",
       {"sensitivity.inputs[0] (liner.swing_dampning)", "not a key of the installation"}},
      {R"({ key = "hold_down_ring.rubber", factor = [0.5, 2.0] })",
       {"sensitivity.inputs[0] (hold_down_ring.rubber)", "is not a number"}},
      {R"({ key = "liner.swing_damping", low = 3000.0, high = 500.0 })",
       {"sensitivity.inputs[0].low: low 3000 > high 500 for liner.swing_damping"}},
      {R"({ key = "liner.swing_damping", low = -500.0, high = 3000.0 })",
       {"sensitivity.inputs[0] (liner.swing_damping), low level -500", "liner.swing_damping", ">= 0"}},
  };
  for (std::size_t i = 0; i < cases.size(); ++i) {
    const fs::path dir = root_ / Concat("bad_", i);
    const fs::path file = WriteStudyInstallation(dir, "[sensitivity]\ninputs = [ " + cases[i].first + " ]\n");
    const auto r = RunSimchair(Concat("sensitivity ", file, " --out ", dir / "out"));
    EXPECT_EQ(r.exit_code, 2) << r.output;
    for (const std::string& expected : cases[i].second) EXPECT_THAT(r.output, HasSubstr(expected)) << cases[i].first;
    EXPECT_FALSE(fs::exists(dir / "out")) << "nothing runs: " << cases[i].first;
  }
}

// --slurm writes the job array (one task per run: the file as it is and the
// six levels) and the study script; --level K runs one of them (here every
// stage is current, so it reuses them) and refuses a K the plan has not.
TEST_F(Sensitivity, SlurmScriptsRunOneTaskPerRunAndTheStudyAfterwards) {
  const fs::path out = root_ / "study";
  const auto r = RunSimchair(Concat("sensitivity ", file_, " --out ", out, " --slurm --cpus-per-task 2"));
  ASSERT_EQ(r.exit_code, 0) << r.output;
  const std::string array = ReadTextFile(out / "sensitivity" / "slurm" / "levels-array.sh");
  EXPECT_THAT(array, AllOf(HasSubstr("#SBATCH --array=0-6\n"), HasSubstr("#SBATCH --cpus-per-task=2\n"),
                           HasSubstr("--level \"${SLURM_ARRAY_TASK_ID}\"")));
  EXPECT_THAT(ReadTextFile(out / "sensitivity" / "slurm" / "study.sh"),
              AllOf(HasSubstr(" sensitivity "), Not(HasSubstr("--level"))));
  const auto level = RunSimchair(Concat("sensitivity ", file_, " --out ", out, " --level 3"));
  EXPECT_EQ(level.exit_code, 0) << level.output;
  EXPECT_THAT(level.output, HasSubstr("nothing changed: every stage reused"));
  const auto bad = RunSimchair(Concat("sensitivity ", file_, " --out ", out, " --level 7"));
  EXPECT_EQ(bad.exit_code, 2) << bad.output;
  EXPECT_THAT(bad.output, HasSubstr("--level: got 7, expected 0 (the file as it is) .. 6 (the levels)"));
}

}  // namespace
}  // namespace simchair
