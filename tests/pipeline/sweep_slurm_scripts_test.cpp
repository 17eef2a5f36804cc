// `simchair sweep ... --slurm [--submit]` (pipeline/slurm_sweep_scripts.h):
// the scripts it writes, the options it refuses (exit 2, naming option and
// value), and --submit against a stand-in sbatch that records its arguments.
// No cluster and no stage runs here; tests/pipeline/sweep_slurm_test.cpp
// submits to a real one.
#include <gmock/gmock.h>
#include <gtest/gtest.h>
#include <sys/stat.h>
#include <unistd.h>

#include <filesystem>
#include <fstream>

#include "tests/pipeline/coarse_installation.h"
#include "tests/pipeline/command_runner.h"

namespace simchair::sweep_slurm_scripts_test {
namespace {

namespace fs = std::filesystem;
using testing::Concat;
using testing::RunShell;
using testing::ReadTextFile;
using testing::RunSimchair;
using ::testing::HasSubstr;
using ::testing::Not;

class SweepSlurmScripts : public ::testing::Test {
 protected:
  void SetUp() override {
    root_ = testing::FreshTestDirectory("simchair_sweep_slurm_scripts");
    file_ = testing::WriteCoarseInstallation(root_ / "design");
    grid_ = root_ / "grid.toml";
    std::ofstream(grid_) << "[grid]\n\"guide_ring.steel.feet\" = [12, 16]\n\"rope.speeds\" = [2.2, 2.6]\n"
                            "[run]\nload_cases = [6]\n";
  }
  void TearDown() override { fs::remove_all(root_); }
  std::string Sweep(const std::string& options) const {
    return Concat("--quiet sweep ", file_.string(), " --grid ", grid_.string(), " --out ", (root_ / "sweep").string(),
                  " ", options);
  }
  fs::path root_, file_, grid_;
};

TEST_F(SweepSlurmScripts, WritesTheArrayAndMergeScriptsWithTheOptions) {
  const auto r = RunSimchair(Sweep("--slurm --partition short --time 00:10:00 --cpus-per-task 2"));
  ASSERT_EQ(r.exit_code, 0) << r.output;
  const fs::path array = root_ / "sweep/slurm/sweep-array.sh", merge = root_ / "sweep/slurm/sweep-merge.sh";
  EXPECT_THAT(r.output, HasSubstr("array script: " + array.string() + " (4 tasks)"));
  EXPECT_THAT(r.output, HasSubstr("sbatch --dependency=afterok:$A " + merge.string()));
  const std::string a = ReadTextFile(array), m = ReadTextFile(merge);
  EXPECT_EQ(a.rfind("#!/bin/bash\n", 0), 0u);
  for (const std::string& line :
       {std::string("#SBATCH --array=1-4\n"), std::string("#SBATCH --partition=short\n"),
        std::string("#SBATCH --time=00:10:00\n"), std::string("#SBATCH --cpus-per-task=2\n"),
        "#SBATCH --output=" + (root_ / "sweep/slurm/shard-%a-of-4.log").string() + "\n",
        std::string("--shard \"${SLURM_ARRAY_TASK_ID}/${SLURM_ARRAY_TASK_COUNT}\" --jobs \"${SLURM_CPUS_PER_TASK:-1}\""),
        Concat("exec '", SIMCHAIR_BINARY, "' --quiet sweep '", file_.string(), "' --grid '", grid_.string(), "' --out '",
               (root_ / "sweep").string(), "'")})
    EXPECT_THAT(a, HasSubstr(line));
  EXPECT_THAT(m, HasSubstr("#SBATCH --partition=short\n"));
  EXPECT_THAT(m, HasSubstr("#SBATCH --output=" + (root_ / "sweep/slurm/merge.log").string() + "\n"));
  EXPECT_THAT(m, HasSubstr(Concat("exec '", SIMCHAIR_BINARY, "' sweep-merge '", (root_ / "sweep").string(), "'")));
  for (const fs::path& script : {array, merge}) {
    struct stat st {};
    ASSERT_EQ(::stat(script.c_str(), &st), 0);
    EXPECT_EQ(st.st_mode & 0777, 0755u) << script;
    EXPECT_EQ(RunShell("bash -n '" + script.string() + "'").exit_code, 0) << script;  // valid bash
  }
  EXPECT_FALSE(fs::exists(root_ / "sweep/points"));  // nothing ran
  // Fewer tasks than points: the partition and time default.
  const auto fewer = RunSimchair(Sweep("--slurm --shards 3"));
  ASSERT_EQ(fewer.exit_code, 0) << fewer.output;
  EXPECT_THAT(ReadTextFile(array), HasSubstr("#SBATCH --array=1-3\n"));
  EXPECT_THAT(ReadTextFile(array), HasSubstr("#SBATCH --time=01:00:00\n"));
  EXPECT_THAT(ReadTextFile(array), Not(HasSubstr("--partition")));
}

TEST_F(SweepSlurmScripts, RefusesBadOptionsNamingOptionAndValue) {
  const std::vector<std::pair<std::string, std::string>> cases = {
      {"--slurm --shards 9", "--shards: got 9, expected 1 .. 4"},
      {"--slurm --time 10min", "--time: got '10min', expected a Slurm time limit"},
      {"--slurm --cpus-per-task 0", "--cpus-per-task: got 0, expected 1 or more"},
      {"--slurm --partition 'a;b'", "--partition: got 'a;b'"},
      {"--slurm --shard 1/2", "--shard: got '1/2' with --slurm"},
      {"--submit", "--submit requires --slurm"},
  };
  for (const auto& [options, message] : cases) {
    const auto r = RunSimchair(Sweep(options));
    EXPECT_EQ(r.exit_code, 2) << options << "\n" << r.output;
    EXPECT_THAT(r.output, HasSubstr(message)) << options;
    EXPECT_FALSE(fs::exists(root_ / "sweep/slurm/sweep-array.sh")) << options;
  }
  // A grid point the installation refuses is named before any script is written.
  std::ofstream(grid_) << "[grid]\n\"rope.speeds\" = [2.2, 50]\n";
  const auto r = RunSimchair(Sweep("--slurm"));
  EXPECT_EQ(r.exit_code, 2) << r.output;
  EXPECT_THAT(r.output, HasSubstr("grid point 1 (rope.speeds = 50)"));
  EXPECT_FALSE(fs::exists(root_ / "sweep/slurm"));
}

TEST_F(SweepSlurmScripts, SubmitRunsSbatchForTheArrayThenTheMergeAfterIt) {
  // A stand-in sbatch: records its arguments, answers job ids 41 and 42 (the
  // second with a cluster name, as --parsable prints on a federation).
  const fs::path bin = root_ / "bin";
  fs::create_directories(bin);
  std::ofstream(bin / "sbatch") << "#!/bin/sh\necho \"$*\" >> '" << (root_ / "sbatch.log").string() << "'\n"
                                << "n=$(wc -l < '" << (root_ / "sbatch.log").string() << "')\n"
                                << "if [ \"$n\" = 1 ]; then echo 41; else echo '42;cluster'; fi\n";
  fs::permissions(bin / "sbatch", fs::perms::owner_all);
  const std::string path = Concat("PATH='", bin.string(), "':\"$PATH\" ");
  const auto r = RunShell(Concat(path, "'", SIMCHAIR_BINARY, "' ", Sweep("--slurm --submit")));
  ASSERT_EQ(r.exit_code, 0) << r.output;
  EXPECT_THAT(r.output, HasSubstr("submitted: array job 41 (4 tasks), merge job 42 (afterok:41)"));
  const std::string log = ReadTextFile(root_ / "sbatch.log");
  EXPECT_EQ(log, Concat("--parsable ", (root_ / "sweep/slurm/sweep-array.sh").string(), "\n",  // "$*": unquoted
                        "--parsable --dependency=afterok:41 ", (root_ / "sweep/slurm/sweep-merge.sh").string(), "\n"));
  // An sbatch that refuses: its message, exit 2.
  std::ofstream(bin / "sbatch") << "#!/bin/sh\necho 'sbatch: error: invalid partition specified: short' >&2\nexit 1\n";
  const auto refused = RunShell(Concat(path, "'", SIMCHAIR_BINARY, "' ", Sweep("--slurm --submit")));
  EXPECT_EQ(refused.exit_code, 2) << refused.output;
  EXPECT_THAT(refused.output, HasSubstr("invalid partition specified: short"));
  // No sbatch at all.
  const auto missing = RunShell(Concat("PATH=/nonexistent '", SIMCHAIR_BINARY, "' ", Sweep("--slurm --submit")));
  EXPECT_EQ(missing.exit_code, 2) << missing.output;
  EXPECT_THAT(missing.output, HasSubstr("--submit: sbatch not found on PATH"));
}

}  // namespace
}  // namespace simchair::sweep_slurm_scripts_test
