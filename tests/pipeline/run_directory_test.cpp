// Issue 15, what a new user hit with `simchair run`, `check`, `compare` and
// `sweep`: every command-line choice checked before any stage; a failed run
// leaves no summary or report that looks current, and `compare` refuses it;
// leftovers of an interrupted run are removed; a second run into the same
// directory waits for the first and says who holds it; a sweep's bad grid
// key is the grid file's error and writes nothing. Each case fails fast (in
// `check`, before the stages, or in the rubber stage's model building), so
// that no rubber model is solved here.
#include <gmock/gmock.h>
#include <gtest/gtest.h>
#include <unistd.h>

#include <algorithm>
#include <chrono>
#include <cmath>
#include <cstdlib>
#include <filesystem>
#include <fstream>
#include <sstream>

#include "core/spring_table.h"
#include "pipeline/end_to_end_run.h"
#include "pipeline/peak_summary.h"
#include "tests/pipeline/coarse_installation.h"
#include "tests/pipeline/command_runner.h"

namespace simchair::run_directory_test {
namespace {

namespace fs = std::filesystem;
using ::testing::AllOf;
using ::testing::HasSubstr;
using ::testing::Not;
using testing::Concat;
using testing::RunShell;
using testing::RunSimchair;

// A hold-down insert profile that crosses itself: refused by the rubber stage
// when it builds its models, after the ring stage has run (0.03 s).
const std::pair<std::string, std::string> kBowTie = {
    "model = { element_size = 0.0125,",
    "model = { profile = [[0.0, 0.0], [0.03, 0.025], [0.03, 0.0], [0.0, 0.025]], element_size = 0.0125,"};

std::string SourcePathOf(const std::string& relative) { return testing::SourcePath(relative); }

class RunDirectory : public ::testing::Test {
 protected:
  void SetUp() override {
    root_ = testing::FreshTestDirectory("simchair_run_dir");
  }
  void TearDown() override { fs::remove_all(root_); }

  // An installation of its own directory (reference + edits, absolute paths).
  fs::path Design(const std::string& name, const std::vector<std::pair<std::string, std::string>>& edits = {}) {
    return testing::WriteCoarseInstallation(root_ / name, edits);
  }

  static SummaryRow Row(int load_case_id, double speed_m_per_s) {
    SummaryRow row;
    row.load_case_id = load_case_id;
    row.speed_m_per_s = speed_m_per_s;
    for (std::size_t p = 0; p < SummaryPeakNames().size(); ++p)
      row.peaks.push_back({100.0 + static_cast<double>(p), 4.2, 2});
    return row;
  }

  // A run directory that looks finished: a summary.csv (default: one row) and a report.
  fs::path FinishedRun(const std::string& name, const std::vector<SummaryRow>& rows = {Row(6, 2.6)}) {
    const fs::path dir = root_ / name;
    fs::create_directories(dir / "report");
    WriteSpringTable(dir / "summary.csv", SummaryTable(rows, NewTableMetadata("simchair run", "0123456789abcdef")));
    std::ofstream(dir / "report" / "index.html") << "<html>old design</html>\n";
    return dir;
  }

  fs::path root_;
};

TEST_F(RunDirectory, BadChoicesAreRefusedBeforeAnyStage) {
  const fs::path file = Design("design");
  const fs::path out = root_ / "out";
  // --load-cases 99 failed only after 54 s of ring, rubber, fit-liner, combine.
  auto r = RunSimchair(Concat("run ", file, " --out ", out, " --load-cases 6 99"));
  EXPECT_EQ(r.exit_code, 2) << r.output;
  EXPECT_THAT(r.output, AllOf(HasSubstr("no load case with id 99"), HasSubstr("the file has 1, 2, 3, 4, 5, 6")));
  EXPECT_FALSE(fs::exists(out)) << "a stage ran";
  // --speeds 0 exited 105 with CLI11's 309-digit bound.
  r = RunSimchair(Concat("run ", file, " --out ", out, " --speeds 2.6 0"));
  EXPECT_EQ(r.exit_code, 2) << r.output;
  EXPECT_THAT(r.output, HasSubstr("--speeds = 0 m/s: expected a rope speed of 0.2 .. 12 m/s"));
  EXPECT_LT(r.output.size(), 400u) << r.output;
  EXPECT_FALSE(fs::exists(out));
  r = RunSimchair(Concat("run ", file, " --out ", out, " --speeds 1e308"));
  EXPECT_EQ(r.exit_code, 2) << r.output;
  EXPECT_FALSE(fs::exists(out));
}

// Issue 25 item 3: a straight too short for the entry transition, a
// straight_after past the 200 000-sample limit and a pull-test CSV with
// semicolons passed `check`, and `run` failed on them only after its stages
// had started and the previous summary and report were deleted. Now `check`
// refuses each, and `run` refuses it before any stage, the previous results
// untouched.
TEST_F(RunDirectory, ChecksThatNeedNoTableComeBeforeAnyStage) {
  const std::string reference_csv = SourcePathOf("data/reference/pulltest/liner-pulltest.csv");
  std::string semicolons = testing::ReadTextFile(reference_csv);
  std::replace(semicolons.begin(), semicolons.end(), ',', ';');
  const fs::path semicolon_csv = root_ / "semicolons.csv";
  std::ofstream(semicolon_csv) << semicolons;
  struct Case {
    std::string name;
    std::pair<std::string, std::string> edit;
    std::string message;
  };
  const std::vector<Case> cases = {
      {"short_straight", {"straight_before = 5.0 ", "straight_before = 0.01 "},
       "bull_wheel.straight_before = 0.01 m: expected at least half the entry transition"},
      {"long_straight", {"straight_after = 12.0 ", "straight_after = 5000 "},
       "time-series rows, more than the 200000 simchair keeps"},
      {"semicolons", {reference_csv, semicolon_csv.string()}, semicolon_csv.string()},
  };
  for (const Case& c : cases) {
    SCOPED_TRACE(c.name);
    const fs::path file = Design(c.name, {c.edit});
    auto r = RunSimchair(Concat("check ", file));
    EXPECT_EQ(r.exit_code, 2) << r.output;
    EXPECT_THAT(r.output, HasSubstr(c.message));
    const fs::path out = FinishedRun(c.name + "_out");
    const std::string summary = testing::ReadTextFile(out / "summary.csv");
    r = RunSimchair(Concat("run ", file, " --out ", out));
    EXPECT_EQ(r.exit_code, 2) << r.output;
    EXPECT_THAT(r.output, HasSubstr(c.message));
    EXPECT_FALSE(fs::exists(out / "ring")) << "a stage ran";
    EXPECT_FALSE(fs::exists(out / kRunIncompleteFile));
    EXPECT_EQ(testing::ReadTextFile(out / "summary.csv"), summary);
    EXPECT_EQ(testing::ReadTextFile(out / "report" / "index.html"), "<html>old design</html>\n");
  }
}

// Issue 25 item 7: `--out` naming a file, `run /tmp` and `check /dev/urandom`
// were internal errors (exit 4, "filesystem error", "basic_filebuf::underflow",
// 100 s and bad_alloc); a missing grid was "TOML syntax error :0:0". Now each
// is bad input, exit 2, at once, naming the path and what was expected.
TEST_F(RunDirectory, PathsTheUserGotWrongArePlainErrors) {
  const fs::path file = Design("design");
  const fs::path not_a_dir = root_ / "results.txt";
  std::ofstream(not_a_dir) << "keep me\n";
  auto r = RunSimchair(Concat("run ", file, " --out ", not_a_dir));
  EXPECT_EQ(r.exit_code, 2) << r.output;
  EXPECT_THAT(r.output, HasSubstr(Concat("--out ", not_a_dir.string(), ": a file, expected a directory")));
  EXPECT_EQ(testing::ReadTextFile(not_a_dir), "keep me\n");
  r = RunSimchair(Concat("run ", root_, " --out ", root_ / "out"));
  EXPECT_EQ(r.exit_code, 2) << r.output;
  EXPECT_THAT(r.output, HasSubstr(Concat(root_.string(), ": a directory, expected an installation file (TOML)")));
  EXPECT_FALSE(fs::exists(root_ / "out"));
  const auto start = std::chrono::steady_clock::now();
  r = RunSimchair("check /dev/urandom");
  EXPECT_LT(std::chrono::duration<double>(std::chrono::steady_clock::now() - start).count(), 10.0);
  EXPECT_EQ(r.exit_code, 2) << r.output;
  EXPECT_THAT(r.output, HasSubstr("/dev/urandom: a character device, expected an installation file (TOML)"));
  const fs::path huge = root_ / "huge.toml";
  std::ofstream(huge).close();
  fs::resize_file(huge, std::uintmax_t{17} << 20);  // sparse: no 17 MB written
  r = RunSimchair(Concat("check ", huge));
  EXPECT_EQ(r.exit_code, 2) << r.output;
  EXPECT_THAT(r.output, HasSubstr(Concat(huge.string(), ": 17825792 bytes, expected an installation file (TOML) of "
                                                        "at most 16777216 bytes")));
  r = RunSimchair(Concat("sweep ", file, " --grid ", root_ / "nope.toml", " --out ", root_ / "sweep"));
  EXPECT_EQ(r.exit_code, 2) << r.output;
  EXPECT_THAT(r.output, AllOf(HasSubstr((root_ / "nope.toml").string() + ": no such file; expected a sweep grid"),
                              Not(HasSubstr("syntax error"))));
  if (::geteuid() != 0) {  // root writes into a mode-0555 directory
    const fs::path read_only = root_ / "read_only";
    fs::create_directories(read_only);
    fs::permissions(read_only, fs::perms::owner_read | fs::perms::owner_exec);
    r = RunSimchair(Concat("run ", file, " --out ", read_only));
    fs::permissions(read_only, fs::perms::owner_all);
    EXPECT_EQ(r.exit_code, 2) << r.output;
    EXPECT_THAT(r.output, HasSubstr("the directory is not writable"));
  }
}

// Issue 25 item 5: a spectrum entry with `speed = 2.65` (a typo) passed
// `check`, and `run` exited 0 with the fatigue section gone. Now an error of
// both, naming the entry and the speeds there are, before any stage.
TEST_F(RunDirectory, ASpectrumSpeedThatIsNoneOfRopeSpeedsIsRefused) {
  const fs::path file = Design("typo", {{"{ load_case = 4, speed = 2.6,", "{ load_case = 4, speed = 2.65,"}});
  const std::string message = file.string() + ": fatigue.spectrum[2] (load case 4): speed = 2.65 m/s is none of "
                                              "rope.speeds (2.2, 2.6 m/s)";
  auto r = RunSimchair(Concat("check ", file));
  EXPECT_EQ(r.exit_code, 2) << r.output;
  EXPECT_THAT(r.output, HasSubstr(message));
  const fs::path out = root_ / "out";
  r = RunSimchair(Concat("run ", file, " --out ", out));
  EXPECT_EQ(r.exit_code, 2) << r.output;
  EXPECT_THAT(r.output, HasSubstr(message));
  EXPECT_FALSE(fs::exists(out)) << "a stage ran";
}

// Issue 25 item 8: F_pull with its sign flipped: fit-liner exited 0 with
// M(5 deg) = +1484 N m after ~60 lines of Ceres log; a pull test far from
// rope.tension only warned. Now both are refused naming the pull-test file,
// the far tension already by `check`; Ceres' log only with -v.
TEST_F(RunDirectory, APullTestThatCannotBeRightIsRefused) {
  std::ifstream in(SourcePathOf("data/reference/pulltest/liner-pulltest.csv"));
  const fs::path flipped = root_ / "flipped.csv";
  std::ofstream out(flipped);
  std::string line;
  std::getline(in, line);
  out << line << "\n";
  while (std::getline(in, line)) {  // series,rope_tension_N,F_pull_N,...: negate the third
    const std::size_t a = line.find(',', line.find(',') + 1) + 1;
    out << line.substr(0, a) << (line[a] == '-' ? line.substr(a + 1) : "-" + line.substr(a)) << "\n";
  }
  out.close();
  const fs::path file =
      Design("flipped", {{SourcePathOf("data/reference/pulltest/liner-pulltest.csv"), flipped.string()}});
  auto r = RunSimchair(Concat("fit-liner ", file, " --out ", root_ / "fit"));
  EXPECT_EQ(r.exit_code, 2) << r.output;
  EXPECT_THAT(r.output, AllOf(HasSubstr(flipped.string() + ": the liner moment fitted to this pull test does not "
                                                           "oppose the swing (M(5 deg) = +"),
                              Not(HasSubstr("Residuals")), Not(HasSubstr("InitGoogleLogging"))));
  EXPECT_LT(r.output.size(), 1000u) << r.output;
  EXPECT_FALSE(fs::exists(root_ / "fit" / "liner_moment.csv"));
  r = RunSimchair(Concat("-v fit-liner ", file, " --out ", root_ / "fit"));
  EXPECT_EQ(r.exit_code, 2) << r.output;
  EXPECT_THAT(r.output, HasSubstr("Residuals")) << "-v shows Ceres' log";

  const fs::path far = Design("far", {{"tension = 180.0e3", "tension = 1.0e6"}});
  r = RunSimchair(Concat("check ", far));
  EXPECT_EQ(r.exit_code, 2) << r.output;
  EXPECT_THAT(r.output, AllOf(HasSubstr("rope.tension = 1e+06 N lies far outside the tensions of the pull test"),
                              HasSubstr("(120000 .. 180000 N)"), HasSubstr("--allow-tension-extrapolation")));
  r = RunSimchair(Concat("run ", far, " --out ", root_ / "out"));
  EXPECT_EQ(r.exit_code, 2) << r.output;
  EXPECT_FALSE(fs::exists(root_ / "out")) << "a stage ran";
  r = RunSimchair(Concat("check ", far, " --allow-tension-extrapolation"));
  EXPECT_EQ(r.exit_code, 0) << r.output;
}

// Issue 25 item 1: `--speeds 2.6 2.6`, `--load-cases 6 6` or `rope.speeds =
// [2.6, 2.6]` ran two passages into one folder on two threads; now refused
// before any stage (and by `check` for the file).
TEST_F(RunDirectory, APassageChosenTwiceIsRefusedBeforeAnyStage) {
  const fs::path file = Design("design");
  const fs::path out = root_ / "out";
  auto r = RunSimchair(Concat("run ", file, " --out ", out, " --load-cases 6 --speeds 2.6 2.6 --jobs 2"));
  EXPECT_EQ(r.exit_code, 2) << r.output;
  EXPECT_THAT(r.output, HasSubstr("--speeds: 2.6 m/s is given twice; expected each speed once"));
  EXPECT_FALSE(fs::exists(out)) << "a stage ran";
  r = RunSimchair(Concat("run ", file, " --out ", out, " --load-cases 6 6"));
  EXPECT_EQ(r.exit_code, 2) << r.output;
  EXPECT_THAT(r.output, HasSubstr("--load-cases: load case 6 is given twice; expected each load case once"));
  EXPECT_FALSE(fs::exists(out)) << "a stage ran";
  const fs::path twice = Design("twice", {{"speeds = [2.2, 2.6]", "speeds = [2.6, 2.6]"}});
  for (const std::string& command : {Concat("check ", twice), Concat("run ", twice, " --out ", out)}) {
    r = RunSimchair(command);
    EXPECT_EQ(r.exit_code, 2) << command << "\n" << r.output;
    EXPECT_THAT(r.output, HasSubstr(twice.string() + ": rope.speeds[1]: got 2.6 m/s, also speeds[0]; expected each "
                                                     "speed once"));
  }
  EXPECT_FALSE(fs::exists(out)) << "a stage ran";
}

// Issue 25 item 1: 2.601 and 2.604 m/s were both simulate/lc6_v2.60/. Every
// two distinct speeds get two folders; the reference's keep two decimals.
TEST(SimulateRunName, DistinctSpeedsGetDistinctFolders) {
  EXPECT_EQ(SimulateRunName(6, 2.6), "lc6_v2.60");
  EXPECT_EQ(SimulateRunName(1, 1.4), "lc1_v1.40");
  EXPECT_EQ(SimulateRunName(3, 12.0), "lc3_v12.00");
  EXPECT_EQ(SimulateRunName(6, 2.601), "lc6_v2.601");
  EXPECT_EQ(SimulateRunName(6, 2.604), "lc6_v2.604");
  const double next = std::nextafter(2.6, 3.0);
  EXPECT_NE(SimulateRunName(6, next), SimulateRunName(6, 2.6));
  EXPECT_EQ(std::strtod(SimulateRunName(6, next).substr(5).c_str(), nullptr), next);
}

// `ring_section = "CHS 114.3x-5"` passed `check` and failed only in `ring`.
TEST_F(RunDirectory, CheckRefusesABadSectionDesignation) {
  const fs::path file = Design("design", {{"ring_section = \"CHS 114.3x5\"", "ring_section = \"CHS 114.3x-5\""}});
  auto r = RunSimchair(Concat("check ", file));
  EXPECT_EQ(r.exit_code, 2) << r.output;
  EXPECT_THAT(r.output, AllOf(HasSubstr(file.string() + ": guide_ring.steel.ring_section"), HasSubstr("CHS 114.3x-5"),
                              HasSubstr("CHS DxT")));
  r = RunSimchair(Concat("run ", file, " --out ", root_ / "out"));
  EXPECT_EQ(r.exit_code, 2) << r.output;
  EXPECT_FALSE(fs::exists(root_ / "out"));
  // A rectangular ring passes the beam model but not the cushion's round-tube model.
  const fs::path rhs = Design("rhs", {{"ring_section = \"CHS 114.3x5\"", "ring_section = \"RHS 120x80x6\""}});
  r = RunSimchair(Concat("check ", rhs));
  EXPECT_EQ(r.exit_code, 2) << r.output;
  EXPECT_THAT(r.output, AllOf(HasSubstr("ring_section (the rubber cushion model)"), HasSubstr("not a circular tube")));
}

// A copy of a finished run rerun with a design that fails: the old summary
// and report are kept, marked stale (issue 25 item 3: they were deleted), the
// marker names the error, compare refuses it; leftovers of an interrupted run
// are removed and said.
TEST_F(RunDirectory, AFailedRunKeepsThePreviousSummaryMarkedStaleAndCompareRefusesIt) {
  const fs::path good = FinishedRun("good");
  const fs::path copy = FinishedRun("copy");
  std::ofstream(copy / "report" / "index.html") << "<html><head></head><body>\n<h1>old design</h1></body></html>\n";
  const std::string summary = testing::ReadTextFile(copy / "summary.csv");
  fs::create_directories(copy / "rubber.tmp.999999" / "deep");
  std::ofstream(copy / "rubber.tmp.999999" / "deep" / "x.vtu") << "partial";
  fs::create_directories(copy / "simulate" / "lc6_v2.60.tmp.999999");
  const fs::path file = Design("failing", {kBowTie});
  const auto r = RunSimchair(Concat("run ", file, " --out ", copy));
  EXPECT_EQ(r.exit_code, 2) << r.output;
  EXPECT_THAT(r.output, AllOf(HasSubstr("self-intersecting"),
                              HasSubstr(Concat("removed ", (copy / "rubber.tmp.999999").string(),
                                               ", left by an interrupted run"))));
  EXPECT_FALSE(fs::exists(copy / "rubber.tmp.999999"));
  EXPECT_FALSE(fs::exists(copy / "simulate" / "lc6_v2.60.tmp.999999"));
  EXPECT_EQ(testing::ReadTextFile(copy / "summary.csv"), summary) << "the previous summary is kept as it was";
  const std::string report = testing::ReadTextFile(copy / "report" / "index.html");
  EXPECT_THAT(report, AllOf(HasSubstr("<h1>old design</h1>"), HasSubstr("<b>Stale:</b>"),
                            HasSubstr("../run-incomplete.txt")));
  EXPECT_TRUE(fs::exists(copy / "ring" / "guide_ring_k1.csv")) << "the stage that finished is kept";
  std::ifstream in(copy / kRunIncompleteFile);
  std::stringstream marker;
  marker << in.rdbuf();
  EXPECT_THAT(marker.str(), AllOf(HasSubstr("run started"), HasSubstr("failed: "), HasSubstr("self-intersecting")));

  const auto compare = RunSimchair(Concat("compare ", good, " ", copy));
  EXPECT_EQ(compare.exit_code, 2) << compare.output;
  EXPECT_THAT(compare.output, AllOf(HasSubstr(copy.string() + ": its last run did not finish"),
                                    HasSubstr("self-intersecting"), Not(HasSubstr("+0.00"))));
  const auto empty = RunSimchair(Concat("compare ", good, " ", root_ / "nothing"));
  EXPECT_EQ(empty.exit_code, 2) << empty.output;
  EXPECT_THAT(empty.output, HasSubstr("no summary.csv; expected the directory of a finished `simchair run`"));
  const auto same = RunSimchair(Concat("compare ", good, " ", good));
  EXPECT_EQ(same.exit_code, 0) << same.output;
}

// compare printed every peak flat, in summary order, and dropped rows present
// on one side only: now runs of different cases are refused, naming them
// (issue 29); with --common-only the cases of one run alone are named and
// the largest changes lead.
TEST_F(RunDirectory, CompareRefusesDifferentCasesAndLeadsWithTheLargestChanges) {
  const fs::path a = FinishedRun("a", {Row(6, 2.6), Row(1, 1.4)});
  std::vector<SummaryRow> rows_b = {Row(6, 2.6), Row(3, 2.8)};
  const auto& names = SummaryPeakNames();
  const std::size_t small = 0, large = names.size() - 3;
  rows_b[0].peaks[small].value *= 1.01;
  rows_b[0].peaks[large].value *= 1.25;
  const fs::path b = FinishedRun("b", rows_b);
  const auto refused = RunSimchair(Concat("compare ", a, " ", b));
  EXPECT_EQ(refused.exit_code, 2) << refused.output;
  EXPECT_THAT(refused.output, AllOf(HasSubstr("different load cases or speeds"), HasSubstr("LC1 1.40 m/s"),
                                    HasSubstr("LC3 2.80 m/s"), HasSubstr("--common-only")));
  const auto r = RunSimchair(Concat("compare ", a, " ", b, " --common-only"));
  ASSERT_EQ(r.exit_code, 0) << r.output;
  EXPECT_THAT(r.output, AllOf(HasSubstr("only in A (not compared): LC1 1.40 m/s"),
                              HasSubstr("only in B (not compared): LC3 2.80 m/s"),
                              HasSubstr("2 of 14 peaks changed; the largest")));
  const auto at_large = r.output.find(names[large] + " "), at_small = r.output.find(names[small] + " ");
  ASSERT_NE(at_large, std::string::npos) << r.output;
  ASSERT_NE(at_small, std::string::npos) << r.output;
  EXPECT_LT(at_large, at_small) << r.output;
  EXPECT_THAT(r.output, AllOf(HasSubstr("25.00% of the largest"), HasSubstr("1.00% of the largest")));
}

// Two runs into one directory: the second says who holds it and waits.
TEST_F(RunDirectory, ASecondRunWaitsForTheFirstAndSaysWhoHoldsIt) {
  if (RunShell("command -v flock").exit_code != 0) GTEST_SKIP() << "flock(1) is not installed";
  const fs::path file = Design("failing", {kBowTie});
  const fs::path out = root_ / "out";
  fs::create_directories(out);
  const fs::path lock = out / ".simchair-lock";
  const fs::path released = root_ / "released";
  // The holder: takes the lock, says who it is, holds it 1 s, then notes the release.
  const auto r = RunShell(Concat(
      "( (flock -x '", lock.string(), "' -c \"echo 'the test holder' > '", lock.string(), "'; sleep 1; touch '",
      released.string(), "'\") & until grep -q holder '", lock.string(), "' 2>/dev/null; do sleep 0.05; done; '",
      SIMCHAIR_BINARY, "' run '", file.string(), "' --out '", out.string(), "'; code=$?; test -e '", released.string(),
      "' && echo released-before-the-run-went-on; exit $code ) 2>&1"));
  EXPECT_EQ(r.exit_code, 2) << r.output;  // then it ran and failed in the rubber stage
  EXPECT_THAT(r.output, AllOf(HasSubstr(out.string() + " is in use by another run (the test holder); waiting for it "
                                                       "to finish"),
                              HasSubstr("released-before-the-run-went-on"), HasSubstr("self-intersecting")));
  std::ifstream in(lock);
  std::string holder;
  std::getline(in, holder);
  EXPECT_THAT(holder, HasSubstr("simchair run, pid "));
}

// Ctrl-C ended silently and left rubber.tmp.PID/ forever: now it says
// "interrupted" (exit 130) and the next run removes the leftover.
TEST_F(RunDirectory, AnInterruptedRunSaysSoAndTheNextRunCleansUp) {
  const fs::path file = Design("design");
  const fs::path out = root_ / "out";
  const fs::path log = root_ / "log.txt";
  const auto r = RunShell(Concat("('", SIMCHAIR_BINARY, "' run '", file.string(), "' --out '", out.string(), "' > '",
                                 log.string(), "' 2>&1 & pid=$!; until grep -q 'stage ring: ran' '", log.string(),
                                 "'; do sleep 0.02; done; kill -INT $pid; wait $pid; echo \"exit $?\"; cat '",
                                 log.string(), "')"));
  EXPECT_THAT(r.output, AllOf(HasSubstr("exit 130"), HasSubstr("simchair run: interrupted")));
  EXPECT_TRUE(fs::exists(out / kRunIncompleteFile));
  // Issue 25 item 10: the marker did not say "interrupted".
  EXPECT_THAT(testing::ReadTextFile(out / kRunIncompleteFile), HasSubstr("interrupted by signal 2 (Ctrl-C"));
  EXPECT_FALSE(fs::exists(out / "summary.csv"));
  // Whatever it left is removed by the next run (here one that fails fast).
  fs::create_directories(out / "rubber.tmp.999998");
  const fs::path failing = Design("failing", {kBowTie});
  const auto next = RunSimchair(Concat("run ", failing, " --out ", out));
  EXPECT_EQ(next.exit_code, 2) << next.output;
  for (const fs::directory_entry& entry : fs::directory_iterator(out))
    EXPECT_EQ(entry.path().filename().string().find(".tmp."), std::string::npos) << entry.path();
}

// The rubber stage's progress (model, increment, depth) is shown on a
// terminal, one line rewritten in place, and not written to a log or pipe.
TEST_F(RunDirectory, RubberProgressOnATerminalOnly) {
  if (RunShell("command -v script").exit_code != 0) GTEST_SKIP() << "script(1) is not installed";
  // Tiny models (two increments, one cushion approach): the progress, not the rubber, is tested.
  const fs::path file = Design(
      "design", {{"contact_element_size = 0.005, depth_increments = 5", "contact_element_size = 0.0125, "
                                                                         "depth_increments = 2"},
                 {"model = { element_size = 0.01, contact_element_size = 0.004, depth_increments = 5 }",
                  "approach_offsets = [0.0]\nmodel = { element_size = 0.02, contact_element_size = 0.01, "
                  "depth_increments = 2 }"}});
  const auto tty = RunShell(Concat("script -qec \"'", SIMCHAIR_BINARY, "' rubber '", file.string(), "' --out '",
                                   (root_ / "tty").string(), "' --jobs 1\" /dev/null"));
  EXPECT_EQ(tty.exit_code, 0) << tty.output;
  // Automatic stepping (fe/indentation.h): the increments are numbered, not out of a total.
  EXPECT_THAT(tty.output, AllOf(HasSubstr("hold_down_insert: increment 1, depth"),
                                HasSubstr("guide_ring_cushion_offset_0: increment 2, depth"), HasSubstr("\r\033[K")));
  const auto piped = RunSimchair(Concat("rubber ", file, " --out ", root_ / "piped", " --jobs 1"));
  EXPECT_EQ(piped.exit_code, 0) << piped.output;
  EXPECT_THAT(piped.output, AllOf(HasSubstr("rubber: hold_down_insert"), Not(HasSubstr("increment")),
                                  Not(HasSubstr("\033[K"))));
}

// Issue 25 item 9: a 10^6-point grid started silently (`--slurm` still
// checking after 60 s); `sweep --jobs -3` was accepted and `run --jobs -1`
// printed a 300-digit range. Now a sweep says its size first, refuses more
// than 10000 points without --allow-large-grid, and --jobs says its range.
TEST_F(RunDirectory, ASweepSaysItsSizeAndRefusesAnAbsurdGrid) {
  const fs::path file = Design("design");
  const fs::path grid = root_ / "grid.toml", out = root_ / "sweep";
  std::ostringstream feet, speeds;
  for (int f = 3; f <= 103; ++f) feet << (f > 3 ? ", " : "") << f;
  for (int v = 0; v < 100; ++v) speeds << (v ? ", " : "") << 1.0 + 0.01 * v;
  std::ofstream(grid) << "[grid]\n\"guide_ring.steel.feet\" = [" << feet.str() << "]\n\"rope.speeds\" = ["
                      << speeds.str() << "]\n";
  for (const char* extra : {"", " --slurm"}) {
    const auto start = std::chrono::steady_clock::now();
    const auto r = RunSimchair(Concat("sweep ", file, " --grid ", grid, " --out ", out, extra));
    EXPECT_LT(std::chrono::duration<double>(std::chrono::steady_clock::now() - start).count(), 10.0);
    EXPECT_EQ(r.exit_code, 2) << r.output;
    EXPECT_THAT(r.output, AllOf(HasSubstr(grid.string() + ": 10100 points (101 guide_ring.steel.feet x 100 "
                                                          "rope.speeds), more than the 10000"),
                                HasSubstr("--allow-large-grid")));
    EXPECT_FALSE(fs::exists(out / "points"));
  }
  std::ofstream(grid) << "[grid]\n\"guide_ring.steel.feet\" = [12, 16]\n";
  auto r = RunSimchair(Concat("sweep ", file, " --grid ", grid, " --out ", out, " --slurm --shards 2"));
  EXPECT_EQ(r.exit_code, 0) << r.output;
  EXPECT_THAT(r.output, HasSubstr("sweep: 2 points, 12 passages each; distinct stage runs over the grid: ring 2 "
                                  "rubber 1 fit-liner 1 combine 2 simulate 2 fatigue 2; estimate "));
  r = RunSimchair(Concat("sweep ", file, " --grid ", grid, " --out ", out, " --jobs -3"));
  EXPECT_EQ(r.exit_code, 2) << r.output;
  EXPECT_THAT(r.output, HasSubstr("got '-3', expected 0 (all cores) or a thread count 1 .. 1024"));
  r = RunSimchair(Concat("run ", file, " --out ", root_ / "out", " --jobs -1"));
  EXPECT_EQ(r.exit_code, 2) << r.output;
  EXPECT_THAT(r.output, HasSubstr("got '-1', expected 0 (all cores) or a thread count 1 .. 1024"));
  EXPECT_LT(r.output.size(), 400u) << r.output;
  EXPECT_FALSE(fs::exists(root_ / "out"));
  r = RunSimchair(Concat("sensitivity ", file, " --out ", root_ / "study", " --jobs 2000"));
  EXPECT_EQ(r.exit_code, 2) << r.output;
  EXPECT_THAT(r.output, HasSubstr("got '2000', expected 0 (all cores) or a thread count 1 .. 1024"));
  EXPECT_FALSE(fs::exists(root_ / "study"));
}

// An unknown grid key was reported against points/point-0/installation.toml,
// and that file was left behind.
TEST_F(RunDirectory, SweepNamesAnUnknownGridKeyAgainstTheGridFile) {
  const fs::path file = Design("design");
  const fs::path grid = root_ / "grid.toml";
  std::ofstream(grid) << "[grid]\n\"guide_ring.steel.foots\" = [12, 16]\n";
  const fs::path out = root_ / "sweep";
  auto r = RunSimchair(Concat("sweep ", file, " --grid ", grid, " --out ", out));
  EXPECT_EQ(r.exit_code, 2) << r.output;
  EXPECT_THAT(r.output, AllOf(HasSubstr(grid.string() + ": grid.\"guide_ring.steel.foots\": not a key of the "
                                                        "installation"),
                              HasSubstr("unknown key")));
  EXPECT_FALSE(fs::exists(out / "points"));
  // A value outside its range: the grid point is named.
  std::ofstream(grid) << "[grid]\n\"guide_ring.steel.feet\" = [12, 2]\n";
  r = RunSimchair(Concat("sweep ", file, " --grid ", grid, " --out ", out));
  EXPECT_EQ(r.exit_code, 2) << r.output;
  EXPECT_THAT(r.output, AllOf(HasSubstr(grid.string() + ": grid point 1 (guide_ring.steel.feet = 2)"),
                              HasSubstr("expected an integer in 3..360")));
  EXPECT_FALSE(fs::exists(out / "points"));
}

}  // namespace
}  // namespace simchair::run_directory_test
