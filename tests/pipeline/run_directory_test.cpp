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
// and report are gone, the marker names the error, compare refuses it;
// leftovers of an interrupted run are removed and said.
TEST_F(RunDirectory, AFailedRunLeavesNoSummaryAndCompareRefusesIt) {
  const fs::path good = FinishedRun("good");
  const fs::path copy = FinishedRun("copy");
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
  EXPECT_FALSE(fs::exists(copy / "summary.csv"));
  EXPECT_FALSE(fs::exists(copy / "report"));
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
// on one side only: now the largest changes lead, one-sided rows are named.
TEST_F(RunDirectory, CompareLeadsWithTheLargestChangesAndNamesOneSidedRows) {
  const fs::path a = FinishedRun("a", {Row(6, 2.6), Row(1, 1.4)});
  std::vector<SummaryRow> rows_b = {Row(6, 2.6), Row(3, 2.8)};
  const auto& names = SummaryPeakNames();
  const std::size_t small = 0, large = names.size() - 3;
  rows_b[0].peaks[small].value *= 1.01;
  rows_b[0].peaks[large].value *= 1.25;
  const fs::path b = FinishedRun("b", rows_b);
  const auto r = RunSimchair(Concat("compare ", a, " ", b));
  ASSERT_EQ(r.exit_code, 0) << r.output;
  EXPECT_THAT(r.output, AllOf(HasSubstr("only in A (not compared): LC1 at 1.40 m/s"),
                              HasSubstr("only in B (not compared): LC3 at 2.80 m/s"),
                              HasSubstr("14 peaks compared over 1 runs, 2 changed, largest change first"),
                              HasSubstr("12 peaks unchanged (identical values, not listed)")));
  const auto at_large = r.output.find(names[large]), at_small = r.output.find(names[small] + " ");
  ASSERT_NE(at_large, std::string::npos) << r.output;
  ASSERT_NE(at_small, std::string::npos) << r.output;
  EXPECT_LT(at_large, at_small) << r.output;
  EXPECT_THAT(r.output, AllOf(HasSubstr("+25.00%"), HasSubstr("+1.00%")));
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
