// A design sweep on a real Slurm cluster (issue 17), with the commands
// docs/sweeps.md shows: `simchair sweep --slurm` writes the job-array and merge
// scripts; the array (one shard per task, --shard
// ${SLURM_ARRAY_TASK_ID}/${SLURM_ARRAY_TASK_COUNT}) and the merge
// (--dependency=afterok, sbatch --wait) are submitted; the merged table must
// equal the unsharded sweep row for row (bit for bit). A second sweep makes
// array task 2 fail: its afterok merge never runs (DependencyNeverSatisfied)
// and a merge run anyway (afterany) refuses, naming the missing shard. Every
// command, job id and job state goes to the log ("[slurm]" lines).
//
// Labels slurm;slow. Skipped, saying why, where sbatch is absent or no
// cluster answers sinfo; CI starts one (scripts/slurm-local.sh, SLURM_CONF).
// Small: two points (two speeds of load case 6 on the coarse installation,
// its rubber models coarser still);
// the shards reuse the ring, rubber, fit-liner and combine stages of the
// unsharded sweep (its cache/ copied in), so each task runs its passage only.
#include <gmock/gmock.h>
#include <gtest/gtest.h>
#include <unistd.h>

#include <algorithm>
#include <chrono>
#include <cstdio>
#include <filesystem>
#include <fstream>
#include <iostream>
#include <regex>
#include <thread>

#include "core/spring_table.h"
#include "tests/pipeline/coarse_installation.h"
#include "tests/pipeline/command_runner.h"

namespace simchair {
namespace {

namespace fs = std::filesystem;
using testing::Concat;
using testing::RunShell;
using testing::ReadTextFile;
using testing::RunSimchair;
using ::testing::HasSubstr;

std::string Trim(std::string s) {
  while (!s.empty() && std::isspace(static_cast<unsigned char>(s.back()))) s.pop_back();
  return s;
}

// "task 1: JobId=5 JobState=COMPLETED Reason=None ExitCode=0:0" per job of
// `id` (an array: one per task, in task order).
std::vector<std::string> JobStates(const std::string& id) {
  const auto r = RunShell("scontrol -o show job " + id);
  std::vector<std::string> states;
  std::stringstream lines(r.output);
  static const std::regex field(R"(\b(JobId|JobState|Reason|ExitCode)=(\S+))");
  static const std::regex task(R"(\bArrayTaskId=(\S+))");
  for (std::string line; std::getline(lines, line);) {
    std::smatch m;
    std::string summary = std::regex_search(line, m, task) ? "task " + m[1].str() + ":" : std::string("job:");
    for (std::sregex_iterator it(line.begin(), line.end(), field), end; it != end; ++it) {
      summary += ' ';
      summary += (*it)[0].str();
    }
    if (line.find("JobId=") != std::string::npos) states.push_back(summary);
  }
  std::sort(states.begin(), states.end());
  return states;
}

const auto kStart = std::chrono::steady_clock::now();

// One line of the test's account in the log, with the seconds since it started.
void Say(const std::string& line) {
  char t[32];
  std::snprintf(t, sizeof(t), "%5.1f s", std::chrono::duration<double>(std::chrono::steady_clock::now() - kStart).count());
  std::cout << "[slurm] " << t << "  " << line << std::endl;
}

class SweepOnSlurm : public ::testing::Test {
 protected:
  static void SetUpTestSuite() {
    skip_ = new std::string;
    if (RunShell("command -v sbatch").exit_code != 0) {
      *skip_ = "sbatch not found: no Slurm client here (Debian: slurm-client; scripts/install-deps.sh)";
      Say("skipped: " + *skip_);
      return;
    }
    const auto sinfo = RunShell("sinfo -h -o '%N %T'");
    if (sinfo.exit_code != 0 || sinfo.output.empty()) {
      *skip_ = "no Slurm cluster answers sinfo (start one: scripts/slurm-local.sh start DIR; export "
               "SLURM_CONF=DIR/slurm.conf): " + Trim(sinfo.output);
      Say("skipped: " + *skip_);
      return;
    }
    Say("cluster: sinfo: " + Trim(sinfo.output) + (std::getenv("SLURM_CONF") ? Concat(" (SLURM_CONF=", std::getenv("SLURM_CONF"), ")") : ""));
    root_ = new fs::path(fs::temp_directory_path() / Concat("simchair_sweep_slurm_", ::getpid()));
    fs::remove_all(*root_);
    // Coarser rubber models still (2.6 s instead of 12 s for the rubber stage):
    // this test checks the scheduling, not the curves.
    file_ = new fs::path(testing::WriteCoarseInstallation(
        *root_ / "design",
        {{"element_size = 0.0125, contact_element_size = 0.005, depth_increments = 5",
          "element_size = 0.025, contact_element_size = 0.01, depth_increments = 3"},
         {"element_size = 0.01, contact_element_size = 0.004, depth_increments = 5",
          "element_size = 0.02, contact_element_size = 0.008, depth_increments = 3"}}));
    const fs::path grid = *root_ / "grid.toml";
    std::ofstream(grid) << "[grid]\n\"rope.speeds\" = [2.2, 2.6]\n[run]\nload_cases = [6]\n";
    const auto start = std::chrono::steady_clock::now();
    const auto whole = RunSimchair(Concat("--quiet sweep ", file_->string(), " --grid ", grid.string(), " --out ",
                                          (*root_ / "whole").string()));
    ASSERT_EQ(whole.exit_code, 0) << whole.output;
    Say(Concat("unsharded sweep (here, not on Slurm): ", (*root_ / "whole/sweep.csv").string(), " in ",
               std::chrono::duration<double>(std::chrono::steady_clock::now() - start).count(), " s"));
  }
  static void TearDownTestSuite() {
    if (root_ != nullptr) fs::remove_all(*root_);
    delete root_;
    delete file_;
    delete skip_;
    root_ = file_ = nullptr;
  }
  void SetUp() override {
    if (!skip_->empty()) GTEST_SKIP() << *skip_;
  }

  // A sweep directory whose cache holds the unsharded sweep's stages but its
  // passages, and whose scripts `simchair sweep --slurm` wrote.
  static fs::path PrepareShardedSweep(const std::string& name) {
    const fs::path dir = *root_ / name;
    fs::create_directories(dir / "cache");
    for (const char* stage : {"ring", "rubber", "fit-liner", "combine"})
      fs::copy(*root_ / "whole/cache" / stage, dir / "cache" / stage, fs::copy_options::recursive);
    const auto scripts = RunSimchair(Concat("--quiet sweep ", file_->string(), " --grid ", (*root_ / "grid.toml").string(),
                                            " --out ", dir.string(), " --slurm --shards 2 --cpus-per-task 1 --time 00:10:00"));
    EXPECT_EQ(scripts.exit_code, 0) << scripts.output;
    return dir;
  }

  static std::string SubmitArray(const fs::path& dir) {
    const auto r = RunShell("sbatch --parsable '" + (dir / "slurm/sweep-array.sh").string() + "'");
    EXPECT_EQ(r.exit_code, 0) << r.output;
    const std::string id = Trim(r.output.substr(0, r.output.find(';')));
    Say("$ sbatch --parsable " + (dir / "slurm/sweep-array.sh").string() + "  -> array job " + id);
    return id;
  }

  static std::string* skip_;
  static fs::path* root_;
  static fs::path* file_;
};
std::string* SweepOnSlurm::skip_ = nullptr;
fs::path* SweepOnSlurm::root_ = nullptr;
fs::path* SweepOnSlurm::file_ = nullptr;

TEST_F(SweepOnSlurm, MergedJobArrayEqualsTheUnshardedSweepRowForRow) {
  const fs::path dir = PrepareShardedSweep("sharded");
  const std::string array = SubmitArray(dir);
  ASSERT_FALSE(array.empty());
  // timeout: a cluster that stops scheduling fails the test instead of hanging it.
  const std::string merge_command = "timeout 120 sbatch --parsable --wait --dependency=afterok:" + array + " '" +
                                    (dir / "slurm/sweep-merge.sh").string() + "'";
  const auto merge = RunShell(merge_command);
  const std::string merge_id = Trim(merge.output.substr(0, merge.output.find(';')));
  Say("$ " + merge_command.substr(12) + "  -> merge job " + merge_id + ", exit " + std::to_string(merge.exit_code));
  for (const std::string& state : JobStates(array)) Say("array job " + array + " " + state);
  for (const std::string& state : JobStates(merge_id)) Say("merge " + state);
  ASSERT_EQ(merge.exit_code, 0) << merge.output << ReadTextFile(dir / "slurm/merge.log");
  for (const std::string& state : JobStates(array)) EXPECT_THAT(state, HasSubstr("JobState=COMPLETED"));
  EXPECT_TRUE(fs::exists(dir / "shard-1-of-2.csv") && fs::exists(dir / "shard-2-of-2.csv"));
  for (const char* log : {"slurm/shard-1-of-2.log", "slurm/shard-2-of-2.log"})
    EXPECT_THAT(ReadTextFile(dir / log), ::testing::Not(HasSubstr("error"))) << log;  // --quiet: warnings at most

  TableReadOptions options;
  options.layout = TableLayout::kFree;
  options.required_columns = {"point_index", "rope.speeds", "load_case_id", "speed_m_per_s", "MC_y_Nm"};
  const SpringTable whole = ReadSpringTable(*root_ / "whole/sweep.csv", options);
  const SpringTable merged = ReadSpringTable(dir / "sweep.csv", options);
  ASSERT_EQ(merged.columns, whole.columns);
  ASSERT_EQ(whole.values.rows(), 2);  // 2 speeds x load case 6
  ASSERT_EQ(merged.values.rows(), whole.values.rows());
  for (Eigen::Index r = 0; r < whole.values.rows(); ++r) {
    const bool equal = merged.values.row(r) == whole.values.row(r);  // bit for bit, every column
    Say(Concat("row ", r, ": point ", merged.values(r, 0), ", LC", merged.values(r, 2), " at ", merged.values(r, 3),
               " m/s: MC_y_Nm merged ", merged.Column("MC_y_Nm")(r), " unsharded ", whole.Column("MC_y_Nm")(r), "; ",
               merged.values.cols(), " columns ", equal ? "equal" : "DIFFER"));
    EXPECT_TRUE(equal) << "row " << r;
  }
  // The shards computed their passages (not copied), and reused the stages.
  for (const char* passage : {"points/point-0/run/simulate/lc6_v2.20", "points/point-1/run/simulate/lc6_v2.60"})
    EXPECT_TRUE(fs::exists(dir / passage / "summary.json")) << passage;
}

TEST_F(SweepOnSlurm, AFailedArrayTaskMakesTheMergeRefuseNamingTheMissingShard) {
  const fs::path dir = PrepareShardedSweep("failing");
  // Task 2 (point 1) cannot create its point directory: a file stands there.
  fs::create_directories(dir / "points");
  std::ofstream(dir / "points/point-1") << "in the way\n";
  const std::string array = SubmitArray(dir);
  ASSERT_FALSE(array.empty());
  // Two merges, both submitted now: with afterok (it never becomes eligible)
  // and with afterany (it runs once the array has ended, and refuses). Polled
  // every 0.25 s: sbatch --wait, above, polls at 2 s and then 8 s.
  const fs::path merge_script = dir / "slurm/sweep-merge.sh";
  const auto anyway = RunShell("sbatch --parsable --dependency=afterany:" + array + " '" + merge_script.string() + "'");
  const std::string anyway_id = Trim(anyway.output.substr(0, anyway.output.find(';')));
  Say("$ sbatch --parsable --dependency=afterany:" + array + " " + merge_script.string() + "  -> merge job " + anyway_id);
  const auto afterok = RunShell("sbatch --parsable --dependency=afterok:" + array + " '" + merge_script.string() + "'");
  const std::string afterok_id = Trim(afterok.output.substr(0, afterok.output.find(';')));
  Say("$ sbatch --parsable --dependency=afterok:" + array + " " + merge_script.string() + "  -> merge job " + afterok_id);
  ASSERT_FALSE(anyway_id.empty() || afterok_id.empty()) << anyway.output << afterok.output;
  std::string reason, anyway_state = "?";
  for (int i = 0; i < 480; ++i) {  // at most 120 s
    reason = Trim(RunShell("squeue -h -j " + afterok_id + " -o '%T %r'").output);
    anyway_state = Trim(RunShell("squeue -h -j " + anyway_id + " -o %T").output);  // empty once ended
    if (reason.find("DependencyNeverSatisfied") != std::string::npos && anyway_state.empty()) break;
    std::this_thread::sleep_for(std::chrono::milliseconds(250));
  }
  Say("merge job " + afterok_id + " (afterok): " + reason);
  for (const std::string& state : JobStates(array)) Say("array job " + array + " " + state);
  EXPECT_EQ(reason, "PENDING DependencyNeverSatisfied");
  RunShell("scancel " + afterok_id);
  const std::vector<std::string> states = JobStates(array);
  ASSERT_EQ(states.size(), 2u);
  EXPECT_THAT(states[0], ::testing::StartsWith("task 1: "));
  EXPECT_THAT(states[0], HasSubstr("JobState=COMPLETED"));
  EXPECT_THAT(states[1], ::testing::StartsWith("task 2: "));
  EXPECT_THAT(states[1], HasSubstr("JobState=FAILED"));
  EXPECT_THAT(states[1], HasSubstr("ExitCode=2:0"));  // simchair's exit status for bad input
  EXPECT_THAT(ReadTextFile(dir / "slurm/shard-2-of-2.log"), HasSubstr("point-1: cannot create directory"));
  // ... and the merge run anyway refuses, naming the missing shard.
  const std::string log = ReadTextFile(dir / "slurm/merge.log");
  const std::vector<std::string> merge_states = JobStates(anyway_id);
  for (const std::string& state : merge_states) Say("merge (afterany) " + state);
  Say("merge.log: " + Trim(log));
  ASSERT_EQ(merge_states.size(), 1u);
  EXPECT_THAT(merge_states[0], HasSubstr("JobState=FAILED"));
  EXPECT_THAT(merge_states[0], HasSubstr("ExitCode=2:0"));
  EXPECT_THAT(log, HasSubstr("shard 2 of 2 is missing (run `simchair sweep ... --shard 2/2`)"));
  EXPECT_FALSE(fs::exists(dir / "sweep.csv"));
}

}  // namespace
}  // namespace simchair
