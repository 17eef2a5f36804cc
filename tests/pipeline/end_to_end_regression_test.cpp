// `simchair run` end to end on the reference installation with coarse
// numerical settings: every stage's files, summary.csv against each run's
// summary.json, the report's table against summary.csv, incremental reuse and
// invalidation per stage, a 12 -> 16 feet redesign with `compare`, --force,
// and --jobs 1 against --jobs 2.
#include <gmock/gmock.h>
#include <gtest/gtest.h>

#include <cmath>
#include <filesystem>
#include <fstream>
#include <nlohmann/json.hpp>
#include <regex>
#include <set>
#include <sstream>
#include <unistd.h>

#include "core/spring_table.h"
#include "pipeline/end_to_end_run.h"
#include "pipeline/peak_summary.h"
#include "stages/stage_stamp.h"
#include "tests/pipeline/coarse_installation.h"
#include "tests/pipeline/command_runner.h"

namespace simchair {
namespace {

namespace fs = std::filesystem;
using ::testing::HasSubstr;
using ::testing::Not;
using testing::ReadTextFile;
using testing::RunSimchair;
using testing::WriteCoarseInstallation;

// A run that wrote every result: exit 0, or 5 when a passage left a table's
// computed range (issue 27). The coarse insert curve ends at 40 % of the
// insert (10 mm), and LC6 at 2.6 m/s presses past it: these runs exit 5.
bool WroteItsResults(int exit_code) { return exit_code == 0 || exit_code == kExitBeyondCurves; }

// Stages that ran (not reused) according to the run's log lines "stage X: ran".
std::set<std::string> StagesRun(const std::string& output) {
  std::set<std::string> ran;
  static const std::regex pattern(R"(stage ([a-z0-9_./-]+): ran)");
  for (auto it = std::sregex_iterator(output.begin(), output.end(), pattern); it != std::sregex_iterator(); ++it)
    ran.insert((*it)[1].str().substr(0, (*it)[1].str().find('/')));
  return ran;
}

class EndToEnd : public ::testing::Test {
 protected:
  static void SetUpTestSuite() {
    root_ = fs::temp_directory_path() / ("simchair_e2e_" + std::to_string(::getpid()));
    fs::remove_all(root_);
    file_ = WriteCoarseInstallation(root_ / "design");
    first_ = RunSimchair("run " + file_.string() + " --out " + (root_ / "out").string() + " --jobs 2");
  }
  static void TearDownTestSuite() { fs::remove_all(root_); }
  static fs::path root_, file_;
  static testing::CommandResult first_;
};
fs::path EndToEnd::root_, EndToEnd::file_;
testing::CommandResult EndToEnd::first_;

TEST_F(EndToEnd, EveryStageWritesItsFiles) {
  ASSERT_TRUE(WroteItsResults(first_.exit_code)) << first_.output;
  const fs::path out = root_ / "out";
  for (const char* f : {"ring/guide_ring_k1.csv", "rubber/hold_down_insert.csv", "rubber/guide_ring_cushion.csv",
                        "fit-liner/liner_moment.csv", "fit-liner/liner_fit.json", "combine/guide_ring_effective.csv",
                        "combine/guide_ring_effective_offsets.csv",
                        "combine/hold_down_ring.csv", "fatigue/damage.csv", "fatigue/fatigue.json",
                        "fatigue/rainflow_lc6.svg", "summary.csv", "report/index.html"})
    EXPECT_TRUE(fs::is_regular_file(out / f)) << f;
  for (const char* stage : {"ring", "rubber", "fit-liner", "combine"})
    EXPECT_TRUE(fs::is_regular_file(out / stage / kStageStampFile)) << stage;
  for (int lc = 1; lc <= 6; ++lc)
    for (const char* v : {"2.20", "2.60"}) {
      const fs::path run = out / "simulate" / ("lc" + std::to_string(lc) + "_v" + v);
      EXPECT_TRUE(fs::is_regular_file(run / "timeseries.csv")) << run;
      EXPECT_TRUE(fs::is_regular_file(run / "summary.json")) << run;
      EXPECT_TRUE(fs::is_regular_file(run / "section_cycles.csv")) << run;
    }
  EXPECT_THAT(first_.output, HasSubstr("report: "));
  EXPECT_THAT(ReadTextFile(out / "report" / "index.html"), HasSubstr("<table id=\"damage\">"));
  EXPECT_THAT(ReadTextFile(out / "summary.csv"), HasSubstr(",damage_per_passage\n"));
}

TEST_F(EndToEnd, SummaryCsvEqualsEachSummaryJson) {
  ASSERT_TRUE(WroteItsResults(first_.exit_code)) << first_.output;
  const std::vector<SummaryRow> rows = ReadSummaryTable(root_ / "out" / "summary.csv");
  ASSERT_EQ(rows.size(), 12u);
  for (const SummaryRow& row : rows) {
    char name[32];
    std::snprintf(name, sizeof(name), "lc%d_v%.2f", row.load_case_id, row.speed_m_per_s);
    std::ifstream in(root_ / "out" / "simulate" / name / "summary.json");
    const nlohmann::json j = nlohmann::json::parse(in);
    EXPECT_EQ(j.at("load_case").get<int>(), row.load_case_id);
    // Where the motion left a table: the same excursions, table by table.
    const auto& tables = SummaryTableNames();
    for (std::size_t t = 0; t < tables.size(); ++t) {
      double beyond = 0.0, duration = 0.0;
      for (const nlohmann::json& e : j.at("tables_beyond_range"))
        if (e.at("table") == tables[t]) beyond = e.at("beyond_by").get<double>(), duration = e.at("duration_s").get<double>();
      // summary.csv's 7 significant digits (issue 15), the JSON's every bit.
      EXPECT_NEAR(row.beyond[t].beyond_by, beyond, 5e-7 * beyond) << name << " " << tables[t];
      EXPECT_NEAR(row.beyond[t].duration_s, duration, 5e-7 * duration) << name << " " << tables[t];
    }
    const auto& names = SummaryPeakNames();
    for (std::size_t p = 0; p < names.size(); ++p) {
      const nlohmann::json* peak = nullptr;
      if (names[p] == "phi_min_rad" || names[p] == "phi_max_rad") peak = &j.at(names[p]);
      else if (names[p] == "hold_down_M_Nm") peak = &j.at("peak_hold_down_moment_Nm");
      else if (names[p] == "guide_ring_F_N") peak = &j.at("peak_guide_ring_force_N");
      else peak = &j.at("peaks").at(names[p]);
      // summary.csv has 7 significant digits (issue 15: 17 were noise), the
      // JSON every bit. A ring never touched reads phase 0, "no contact".
      const double value = peak->at("value").get<double>(), t = peak->at("t_s").get<double>();
      EXPECT_NEAR(row.peaks[p].value, value, 5e-7 * std::abs(value)) << name << " " << names[p];
      if (value == 0.0 && (names[p] == "hold_down_M_Nm" || names[p] == "guide_ring_F_N")) {
        EXPECT_EQ(row.peaks[p].phase, kNoContactPhase) << name << " " << names[p];
      } else {
        EXPECT_NEAR(row.peaks[p].t_s, t, 5e-7 * t) << name << " " << names[p];
        EXPECT_EQ(row.peaks[p].phase, peak->at("phase").get<int>()) << name << " " << names[p];
      }
    }
  }
  // No number in summary.csv carries more than 7 significant digits.
  std::string text;  // the data rows (the metadata holds a hex hash)
  std::istringstream lines(ReadTextFile(root_ / "out" / "summary.csv"));
  for (std::string line; std::getline(lines, line);)
    if (!line.empty() && line[0] != '#') text += line + "\n";
  static const std::regex long_number(R"([0-9]\.?[0-9]{7,})");
  for (auto it = std::sregex_iterator(text.begin(), text.end(), long_number); it != std::sregex_iterator(); ++it) {
    std::string digits = std::regex_replace(it->str(), std::regex(R"(\.)"), "");
    digits.erase(0, digits.find_first_not_of('0'));  // leading zeros are not significant
    EXPECT_LE(digits.size(), 7u) << it->str();
  }
}

TEST_F(EndToEnd, ReportTableEqualsSummaryCsv) {
  ASSERT_TRUE(WroteItsResults(first_.exit_code)) << first_.output;
  const std::vector<SummaryRow> rows = ReadSummaryTable(root_ / "out" / "summary.csv");
  const std::string html = ReadTextFile(root_ / "out" / "report" / "index.html");
  EXPECT_THAT(html, Not(HasSubstr("http://")));  // self-contained
  EXPECT_THAT(html, Not(HasSubstr("https://")));
  EXPECT_THAT(html, HasSubstr("class=\"worst\""));
  // Issue 15: the peak table scrolls in its box with the load case and speed
  // columns kept in view; a ring never touched reads "no contact".
  EXPECT_THAT(html, HasSubstr("<div class=\"wide\"><table id=\"peaks\">"));
  EXPECT_THAT(html, HasSubstr("position:sticky"));
  bool any_no_contact = false;
  for (const SummaryRow& row : rows)
    for (const PeakEntry& p : row.peaks) any_no_contact = any_no_contact || p.phase == kNoContactPhase;
  if (any_no_contact) {
    EXPECT_THAT(html, HasSubstr(">no contact</td>"));
  }
  EXPECT_THAT(html, Not(HasSubstr("<small>0 s, before</small>")));
  std::vector<double> cells;
  static const std::regex pattern(R"re(data-value="([^"]+)")re");
  for (auto it = std::sregex_iterator(html.begin(), html.end(), pattern); it != std::sregex_iterator(); ++it)
    cells.push_back(std::stod((*it)[1].str()));
  const std::size_t peaks = SummaryPeakNames().size();
  ASSERT_EQ(cells.size(), rows.size() * peaks);
  for (std::size_t r = 0; r < rows.size(); ++r)
    for (std::size_t p = 0; p < peaks; ++p) {
      const double csv = rows[r].peaks[p].value;
      // The report prints 6 significant digits.
      EXPECT_NEAR(cells[r * peaks + p], csv, 5e-6 * std::abs(csv) + 1e-300) << r << " " << p;
    }
}

TEST_F(EndToEnd, RerunWithNothingChangedReusesEverything) {
  ASSERT_TRUE(WroteItsResults(first_.exit_code)) << first_.output;
  const auto again = RunSimchair("run " + file_.string() + " --out " + (root_ / "out").string());
  EXPECT_TRUE(WroteItsResults(again.exit_code)) << again.output;
  EXPECT_THAT(again.output, HasSubstr("every stage reused"));
  EXPECT_TRUE(StagesRun(again.output).empty()) << again.output;
}

TEST_F(EndToEnd, ChangesRerunExactlyTheStagesDownstream) {
  ASSERT_TRUE(WroteItsResults(first_.exit_code)) << first_.output;
  struct Case {
    std::string from, to;
    std::set<std::string> expected;
  };
  const std::vector<Case> cases = {
      // A passage that reruns reaches the fatigue stage through its section cycles.
      {"c10 = 0.55e6", "c10 = 0.60e6", {"rubber", "combine", "simulate", "fatigue"}},   // hold-down rubber
      {"feet = 12", "feet = 16", {"ring", "combine", "simulate", "fatigue"}},           // guide-ring steel
      {"torsion_stiffness = 2.4e4", "torsion_stiffness = 2.6e4", {"simulate", "fatigue"}},  // liner torsion only
      {"tension = 180.0e3", "tension = 150.0e3", {"fit-liner", "simulate", "fatigue"}},  // rope tension -> liner curve
      {"K_t_normal = 1.6", "K_t_normal = 1.8", {"simulate", "fatigue"}},               // the section A-A
      {"partial_factor = 1.35", "partial_factor = 1.25", {"fatigue"}},                  // [fatigue] alone
      {"hours_per_year = 1500.0", "hours_per_year = 1600.0", {"fatigue"}},
      // The passage model's entry and exit, initial state and envelope (issue 13).
      {"transition_length = 0.30", "transition_length = 0.20", {"simulate", "fatigue"}},
      {"transition_length = 0.30      # m, the grip jaw length (assumed, as ramp_length)\nswitch = \"momentum\"",
       "transition_length = 0.0\nswitch = \"paper\"", {"simulate", "fatigue"}},
      {"transition_length = 0.30      # m, the grip jaw length (assumed, as ramp_length)",
       "transition_length = 0.0", {"simulate", "fatigue"}},
      {"initial_state = \"entry\"", "initial_state = \"start\"", {"simulate", "fatigue"}},
      {"entry_swing_phases = 0", "entry_swing_phases = 2", {"simulate", "fatigue"}},
  };
  for (const Case& c : cases) {
    const fs::path dir = root_ / ("changed_" + std::to_string(&c - cases.data()));
    fs::create_directories(dir);
    fs::copy(root_ / "out", dir / "out", fs::copy_options::recursive);
    const fs::path file = WriteCoarseInstallation(dir, {{c.from, c.to}});
    // Same content as the first design except the edit, but another file: the
    // stages must not depend on the file's path.
    const auto result = RunSimchair("run " + file.string() + " --out " + (dir / "out").string());
    ASSERT_TRUE(WroteItsResults(result.exit_code)) << result.output;
    EXPECT_EQ(StagesRun(result.output), c.expected) << c.from << " -> " << c.to << "\n" << result.output;
  }
}

// The passages' pictures are drawn at the speed closest to rope.speed: a new
// nominal speed reruns the passages whose pictures come or go (their input
// hash holds whether they draw), so the report shows the new speed's.
TEST_F(EndToEnd, ANewNominalSpeedRedrawsThePassages) {
  ASSERT_TRUE(WroteItsResults(first_.exit_code)) << first_.output;
  ASSERT_TRUE(fs::exists(root_ / "out" / "simulate" / "lc6_v2.60" / "displacements.svg"));
  ASSERT_FALSE(fs::exists(root_ / "out" / "simulate" / "lc6_v2.20" / "displacements.svg"));
  const fs::path dir = root_ / "nominal22";
  fs::create_directories(dir);
  fs::copy(root_ / "out", dir / "out", fs::copy_options::recursive);
  const fs::path file = WriteCoarseInstallation(dir, {{"\nspeed = 2.6 ", "\nspeed = 2.2 "}});
  const auto result = RunSimchair("run " + file.string() + " --out " + (dir / "out").string());
  ASSERT_TRUE(WroteItsResults(result.exit_code)) << result.output;
  EXPECT_EQ(StagesRun(result.output), (std::set<std::string>{"simulate", "fatigue"})) << result.output;
  EXPECT_TRUE(fs::exists(dir / "out" / "simulate" / "lc6_v2.20" / "displacements.svg"));
  EXPECT_FALSE(fs::exists(dir / "out" / "simulate" / "lc6_v2.60" / "displacements.svg"));
  EXPECT_THAT(ReadTextFile(dir / "out" / "report" / "index.html"),
              HasSubstr("<figcaption>lc6_v2.20/displacements.svg</figcaption>"));
}

TEST_F(EndToEnd, ARunWithoutTheSpectrumsSpeedSkipsTheFatigueStage) {
  ASSERT_TRUE(WroteItsResults(first_.exit_code)) << first_.output;
  const fs::path dir = root_ / "speeds22";
  fs::create_directories(dir);
  fs::copy(root_ / "out", dir / "out", fs::copy_options::recursive);
  const auto result = RunSimchair("run " + file_.string() + " --out " + (dir / "out").string() + " --speeds 2.2");
  ASSERT_TRUE(WroteItsResults(result.exit_code)) << result.output;
  EXPECT_THAT(result.output, HasSubstr("fatigue: stage skipped: the spectrum's load case 1 at 2.6 m/s was not "
                                       "simulated in this run (speeds 2.2 m/s)"));
  // Issue 25 item 10: with --load-cases 6 the warning spoke of speeds.
  const auto lc6 = RunSimchair("run " + file_.string() + " --out " + (dir / "out").string() + " --load-cases 6");
  ASSERT_TRUE(WroteItsResults(lc6.exit_code)) << lc6.output;
  EXPECT_THAT(lc6.output, HasSubstr("fatigue: stage skipped: the spectrum's load case 1 at 2.6 m/s was not "
                                    "simulated in this run (load cases 6)"));
  EXPECT_FALSE(fs::exists(dir / "out" / "fatigue"));
  EXPECT_THAT(ReadTextFile(dir / "out" / "summary.csv"), Not(HasSubstr("damage_per_passage")));
  EXPECT_THAT(ReadTextFile(dir / "out" / "report" / "index.html"), Not(HasSubstr("<table id=\"damage\">")));
}

// Issue 25 item 1: 2.601 and 2.604 m/s on two threads both wrote
// simulate/lc6_v2.60/ ("cannot rename temporary file into place", or a
// stage.json listing files that were not there). Now two folders, each
// stage.json listing exactly what is there, and a rerun reuses both.
TEST_F(EndToEnd, TwoCloseSpeedsOnTwoThreadsGetTwoFolders) {
  ASSERT_TRUE(WroteItsResults(first_.exit_code)) << first_.output;
  const fs::path out = root_ / "close_speeds" / "out";
  fs::create_directories(out.parent_path());
  fs::copy(root_ / "out", out, fs::copy_options::recursive);
  const std::string command = "run " + file_.string() + " --out " + out.string() +
                              " --load-cases 6 --speeds 2.601 2.604 --jobs 2";
  const auto result = RunSimchair(command);
  ASSERT_TRUE(WroteItsResults(result.exit_code)) << result.output;
  EXPECT_EQ(StagesRun(result.output), std::set<std::string>{"simulate"}) << result.output;
  for (const char* name : {"lc6_v2.601", "lc6_v2.604"}) {
    const fs::path dir = out / "simulate" / name;
    const auto stamp = ReadStageStamp(dir);
    ASSERT_TRUE(stamp.has_value()) << dir;
    EXPECT_EQ(stamp->files, FilesIn(dir)) << dir << ": the stamp lists other files than are there";
    EXPECT_TRUE(fs::is_regular_file(dir / "summary.json")) << dir;
  }
  const SpringTable summary = ReadSpringTable(
      out / "summary.csv", {.required_columns = {"speed_m_per_s"}, .layout = TableLayout::kFree, .minimum_rows = 1});
  ASSERT_EQ(summary.values.rows(), 2);
  EXPECT_EQ(summary.Column("speed_m_per_s")(0), 2.601);
  EXPECT_EQ(summary.Column("speed_m_per_s")(1), 2.604);
  const auto again = RunSimchair(command);
  ASSERT_TRUE(WroteItsResults(again.exit_code)) << again.output;
  EXPECT_THAT(again.output, HasSubstr("nothing changed: every stage reused"));
}

// Issue 25 item 10: a stage table edited by hand made every rerun fail (its
// stage is reused) without a word of --force; now the error says it, and
// --force recomputes the table.
TEST_F(EndToEnd, AHandEditedTableNamesTheWayOut) {
  ASSERT_TRUE(WroteItsResults(first_.exit_code)) << first_.output;
  const fs::path out = root_ / "edited" / "out";
  fs::create_directories(out.parent_path());
  fs::copy(root_ / "out", out, fs::copy_options::recursive);
  const fs::path liner = out / "fit-liner" / "liner_moment.csv";
  std::string text = ReadTextFile(liner);
  const std::size_t header = text.find("phi_rad,M_Nm");
  ASSERT_NE(header, std::string::npos);
  const std::size_t row = text.find('\n', header) + 1, comma = text.find(',', row);
  text.replace(comma + 1, text.find(',', comma + 1) - comma - 1, "-1e6");  // phi < 0 pushing the chair over
  std::ofstream(liner) << text;
  for (int attempt = 0; attempt < 2; ++attempt) {
    const auto failed = RunSimchair("run " + file_.string() + " --out " + out.string());
    EXPECT_EQ(failed.exit_code, 2) << failed.output;
    EXPECT_THAT(failed.output, HasSubstr("edited by hand is reused as it is: `simchair run --force` recomputes"));
  }
  const auto forced = RunSimchair("run " + file_.string() + " --out " + out.string() + " --force");
  ASSERT_TRUE(WroteItsResults(forced.exit_code)) << forced.output;
  EXPECT_EQ(ReadTextFile(liner), ReadTextFile(root_ / "out" / "fit-liner" / "liner_moment.csv"));
}

TEST_F(EndToEnd, RedesignTo16FeetShowsInCompare) {
  ASSERT_TRUE(WroteItsResults(first_.exit_code)) << first_.output;
  // Both designs over 4 entry-swing phases: from Table 1's phi0 at entry no
  // load case reaches the guide ring at these speeds, the worst entry phase does.
  const std::pair<std::string, std::string> envelope = {"entry_swing_phases = 0", "entry_swing_phases = 4"};
  const fs::path base = root_ / "feet12";
  fs::create_directories(base);
  fs::copy(root_ / "out", base / "out", fs::copy_options::recursive);
  const auto feet12 = RunSimchair("run " + WriteCoarseInstallation(base, {envelope}).string() + " --out " +
                                  (base / "out").string());
  ASSERT_TRUE(WroteItsResults(feet12.exit_code)) << feet12.output;
  const fs::path dir = root_ / "feet16";
  fs::create_directories(dir);
  fs::copy(root_ / "out", dir / "out", fs::copy_options::recursive);
  const fs::path file = WriteCoarseInstallation(dir, {{"feet = 12", "feet = 16"}, envelope});
  ASSERT_TRUE(WroteItsResults(RunSimchair("run " + file.string() + " --out " + (dir / "out").string()).exit_code));
  const auto compare = RunSimchair("compare " + (base / "out").string() + " " + (dir / "out").string());
  EXPECT_EQ(compare.exit_code, 0) << compare.output;
  EXPECT_THAT(compare.output, HasSubstr("guide_ring_F_N"));
  EXPECT_THAT(compare.output, HasSubstr("%"));
  // A stiffer ring changes the guide-ring force wherever the arm touched it.
  const auto a = ReadSummaryTable(base / "out" / "summary.csv");
  const auto b = ReadSummaryTable(dir / "out" / "summary.csv");
  const auto& names = SummaryPeakNames();
  const std::size_t ring = std::find(names.begin(), names.end(), "guide_ring_F_N") - names.begin();
  bool any_contact = false;
  for (std::size_t r = 0; r < a.size(); ++r) {
    if (a[r].peaks[ring].value == 0.0) continue;
    any_contact = true;
    EXPECT_NE(a[r].peaks[ring].value, b[r].peaks[ring].value) << "LC " << a[r].load_case_id;
  }
  EXPECT_TRUE(any_contact) << "no load case touched the guide ring";
}

TEST_F(EndToEnd, ForceRerunsAllAndJobsDoNotChangeResults) {
  ASSERT_TRUE(WroteItsResults(first_.exit_code)) << first_.output;
  const fs::path serial = root_ / "serial";
  const auto result = RunSimchair("run " + file_.string() + " --out " + serial.string() + " --jobs 1 --force");
  ASSERT_TRUE(WroteItsResults(result.exit_code)) << result.output;
  EXPECT_EQ(StagesRun(result.output),
            (std::set<std::string>{"ring", "rubber", "fit-liner", "combine", "simulate", "fatigue"}));
  const auto a = ReadSummaryTable(root_ / "out" / "summary.csv");
  const auto b = ReadSummaryTable(serial / "summary.csv");
  ASSERT_EQ(a.size(), b.size());
  for (std::size_t r = 0; r < a.size(); ++r)
    for (std::size_t p = 0; p < a[r].peaks.size(); ++p) EXPECT_EQ(a[r].peaks[p].value, b[r].peaks[p].value);
  // Issue 15: summary.csv's input_hash followed each summary.json's
  // compute_time_s, so two correct runs never matched byte for byte.
  EXPECT_EQ(ReadTextFile(root_ / "out" / "summary.csv"), ReadTextFile(serial / "summary.csv"));
  EXPECT_FALSE(fs::exists(serial / "run-incomplete.txt"));
}

TEST_F(EndToEnd, ReportOpensInHeadlessChromium) {
  ASSERT_TRUE(WroteItsResults(first_.exit_code)) << first_.output;
  if (std::system("command -v chromium >/dev/null 2>&1") != 0) GTEST_FAIL() << "chromium is not installed";
  const fs::path index = root_ / "out" / "report" / "index.html";
  const fs::path profile = root_ / "chromium-profile";
  const std::string flags =
      "--headless --no-sandbox --disable-gpu --disable-quic --no-first-run --disable-background-networking "
      "--disable-component-update --disable-sync --user-data-dir=" + profile.string() +
      " --enable-logging=stderr --v=0 --window-size=1400,2400";
  const auto dom = testing::RunShell("chromium " + flags + " --dump-dom file://" + index.string());
  ASSERT_EQ(dom.exit_code, 0) << dom.output;
  EXPECT_THAT(dom.output, HasSubstr("id=\"peaks\""));
  // Chromium reports page errors (a broken image, a script error) on stderr as CONSOLE lines.
  EXPECT_THAT(dom.output, Not(HasSubstr("CONSOLE"))) << dom.output;
  EXPECT_THAT(dom.output, Not(HasSubstr("Failed to load resource")));
  const fs::path png = root_ / "report.png";
  const auto capture = testing::RunShell("chromium " + flags + " --screenshot=" + png.string() + " file://" + index.string());
  ASSERT_EQ(capture.exit_code, 0) << capture.output;
  ASSERT_TRUE(fs::is_regular_file(png));
  EXPECT_GT(fs::file_size(png), 20000u);  // a rendered page, not a blank one
  // Kept for a person to look at, beside the build tree.
  fs::copy_file(png, fs::path(SIMCHAIR_BINARY).parent_path() / "report-screenshot.png",
                fs::copy_options::overwrite_existing);
}

}  // namespace
}  // namespace simchair
