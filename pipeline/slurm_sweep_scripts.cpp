#include "pipeline/slurm_sweep_scripts.h"

#include <sys/stat.h>
#include <sys/wait.h>

#include <array>
#include <cstdio>
#include <regex>
#include <sstream>

#include "core/atomic_file.h"
#include "core/error.h"

namespace simchair {
namespace {

namespace fs = std::filesystem;

// A word for bash, single-quoted ('it'\''s').
std::string Quote(const std::string& text) {
  std::string quoted = "'";
  for (const char c : text) quoted += c == '\'' ? std::string("'\\''") : std::string(1, c);
  return quoted + "'";
}

std::string Header(const std::string& job_name, const SlurmSweepOptions& options, const fs::path& log) {
  std::ostringstream s;
  s << "#!/bin/bash\n";
  s << "#SBATCH --job-name=" << job_name << "\n";
  if (!options.partition.empty()) s << "#SBATCH --partition=" << options.partition << "\n";
  s << "#SBATCH --time=" << options.time << "\n";
  s << "#SBATCH --output=" << log.string() << "\n";
  return s.str();
}

void WriteExecutable(const fs::path& file, const std::string& text) {
  WriteFileAtomically(file, text);
  if (::chmod(file.c_str(), 0755) != 0) throw InputError(file.string() + ": cannot make it executable");
}

// Runs a command, returning its exit status and combined output.
std::pair<int, std::string> Run(const std::string& command) {
  std::string output;
  FILE* pipe = ::popen((command + " 2>&1").c_str(), "r");
  if (pipe == nullptr) return {-1, "cannot start: " + command};
  std::array<char, 4096> buffer;
  while (std::fgets(buffer.data(), buffer.size(), pipe) != nullptr) output += buffer.data();
  const int status = ::pclose(pipe);
  return {WIFEXITED(status) ? WEXITSTATUS(status) : -1, output};
}

std::string Sbatch(const std::string& arguments) {
  const auto [status, output] = Run("sbatch --parsable " + arguments);
  if (status == 127) throw InputError("--submit: sbatch not found on PATH (submit the scripts where Slurm is, or leave out --submit)");
  static const std::regex id(R"(^\s*(\d+)(;\S+)?\s*$)");
  std::smatch m;
  if (status != 0 || !std::regex_match(output, m, id))
    throw InputError("--submit: `sbatch --parsable " + arguments + "` failed (exit " + std::to_string(status) +
                     "): " + output);
  return m[1];
}

}  // namespace

void CheckSlurmSweepOptions(const SlurmSweepOptions& options, std::size_t points) {
  if (options.shards < 0 || static_cast<std::size_t>(options.shards) > points)
    throw InputError("--shards: got " + std::to_string(options.shards) + ", expected 1 .. " + std::to_string(points) +
                     " (the grid's points; 0 or left out: one array task per point)");
  static const std::regex time(R"(^(\d+-\d{1,2}(:\d{2}){0,2}|\d+(:\d{2}){0,2})$)");
  if (!std::regex_match(options.time, time))
    throw InputError("--time: got '" + options.time +
                     "', expected a Slurm time limit per task: MM, MM:SS, HH:MM:SS or D-HH[:MM[:SS]], e.g. 00:30:00");
  if (options.cpus_per_task < 1)
    throw InputError("--cpus-per-task: got " + std::to_string(options.cpus_per_task) + ", expected 1 or more");
  static const std::regex partition(R"(^[A-Za-z0-9_.,-]*$)");
  if (!std::regex_match(options.partition, partition))
    throw InputError("--partition: got '" + options.partition +
                     "', expected a partition name (letters, digits, '_', '-', '.'; several separated by ',')");
}

SlurmSweepScripts WriteSlurmSweepScripts(const fs::path& simchair_executable, const fs::path& installation_file,
                                         const fs::path& grid_file, const fs::path& out_dir,
                                         const SlurmSweepOptions& options, std::size_t points) {
  CheckSlurmSweepOptions(options, points);
  const fs::path exe = fs::absolute(simchair_executable).lexically_normal();
  const fs::path file = fs::absolute(installation_file).lexically_normal();
  const fs::path grid = fs::absolute(grid_file).lexically_normal();
  const fs::path dir = fs::absolute(out_dir).lexically_normal();
  const fs::path slurm = dir / "slurm";
  SlurmSweepScripts scripts{slurm / "sweep-array.sh", slurm / "sweep-merge.sh",
                            options.shards > 0 ? options.shards : static_cast<int>(points)};
  const std::string n = std::to_string(scripts.shards);

  std::ostringstream array;
  array << Header("simchair-sweep", options, slurm / ("shard-%a-of-" + n + ".log"));
  array << "#SBATCH --array=1-" << n << "\n";
  array << "#SBATCH --cpus-per-task=" << options.cpus_per_task << "\n";
  array << "# Written by `simchair sweep --slurm`: shard ${SLURM_ARRAY_TASK_ID} of ${SLURM_ARRAY_TASK_COUNT} of the\n"
        << "# sweep of " << grid.string() << " (" << points << " points) over " << file.string() << ".\n"
        << "# Submit: A=$(sbatch --parsable " << scripts.array_script.string() << ")\n"
        << "#         sbatch --dependency=afterok:$A " << scripts.merge_script.string() << "\n";
  array << "set -euo pipefail\n";
  array << "exec " << Quote(exe.string()) << " --quiet sweep " << Quote(file.string()) << " --grid "
        << Quote(grid.string()) << " --out " << Quote(dir.string()) << " \\\n"
        << "  --shard \"${SLURM_ARRAY_TASK_ID}/${SLURM_ARRAY_TASK_COUNT}\" --jobs \"${SLURM_CPUS_PER_TASK:-1}\"\n";
  WriteExecutable(scripts.array_script, array.str());

  std::ostringstream merge;
  merge << Header("simchair-sweep-merge", options, slurm / "merge.log");
  merge << "#SBATCH --cpus-per-task=1\n";
  merge << "# Written by `simchair sweep --slurm`: joins DIR/shard-K-of-" << n << ".csv into DIR/sweep.csv once the\n"
        << "# array has finished (sbatch --dependency=afterok:<array job id>); names a missing shard.\n";
  merge << "set -euo pipefail\n";
  merge << "exec " << Quote(exe.string()) << " sweep-merge " << Quote(dir.string()) << "\n";
  WriteExecutable(scripts.merge_script, merge.str());
  return scripts;
}

SlurmSubmission SubmitSlurmSweep(const SlurmSweepScripts& scripts) {
  SlurmSubmission submission;
  submission.array_job_id = Sbatch(Quote(scripts.array_script.string()));
  submission.merge_job_id =
      Sbatch("--dependency=afterok:" + submission.array_job_id + " " + Quote(scripts.merge_script.string()));
  return submission;
}

}  // namespace simchair
