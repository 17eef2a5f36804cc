#include "pipeline/sensitivity_slurm.h"

#include <sys/stat.h>

#include <sstream>

#include "core/atomic_file.h"
#include "core/error.h"

namespace simchair {
namespace {

namespace fs = std::filesystem;

// A word for bash, single-quoted ('it'\''s').
std::string BashWord(const std::string& text) {
  std::string quoted = "'";
  for (const char c : text) quoted += c == '\'' ? std::string("'\\''") : std::string(1, c);
  return quoted + "'";
}

void WriteScript(const fs::path& file, const std::string& text) {
  WriteFileAtomically(file, text);
  if (::chmod(file.c_str(), 0755) != 0) throw InputError(file.string() + ": cannot make it executable");
}

std::string SbatchHeader(const std::string& job_name, const SlurmSweepOptions& options, const fs::path& log) {
  std::ostringstream s;
  s << "#!/bin/bash\n#SBATCH --job-name=" << job_name << "\n";
  if (!options.partition.empty()) s << "#SBATCH --partition=" << options.partition << "\n";
  s << "#SBATCH --time=" << options.time << "\n#SBATCH --output=" << log.string() << "\n";
  return s.str();
}

}  // namespace

SlurmSweepScripts WriteSlurmSensitivityScripts(const fs::path& simchair_executable, const fs::path& installation_file,
                                               const fs::path& out_dir, const std::vector<std::string>& vary,
                                               const SlurmSweepOptions& options, std::size_t levels) {
  CheckSlurmSweepOptions(options, levels + 1);
  const fs::path exe = fs::absolute(simchair_executable).lexically_normal();
  const fs::path file = fs::absolute(installation_file).lexically_normal();
  const fs::path dir = fs::absolute(out_dir).lexically_normal();
  const fs::path slurm = dir / "sensitivity" / "slurm";
  std::string command = BashWord(exe.string()) + " --quiet sensitivity " + BashWord(file.string()) + " --out " +
                        BashWord(dir.string());
  for (const std::string& v : vary) command += " --vary " + BashWord(v);
  SlurmSweepScripts scripts{slurm / "levels-array.sh", slurm / "study.sh", static_cast<int>(levels + 1)};

  std::ostringstream array;
  array << SbatchHeader("simchair-sensitivity", options, slurm / "level-%a.log");
  array << "#SBATCH --array=0-" << levels << "\n#SBATCH --cpus-per-task=" << options.cpus_per_task << "\n";
  array << "# Written by `simchair sensitivity --slurm`: task 0 runs " << file.string() << " as it is, task K the\n"
        << "# study's level K of " << levels << " (DIR/sensitivity/levels/). Then " << scripts.merge_script.string()
        << ".\n";
  array << "set -euo pipefail\nexec " << command
        << " \\\n  --level \"${SLURM_ARRAY_TASK_ID}\" --jobs \"${SLURM_CPUS_PER_TASK:-1}\"\n";
  WriteScript(scripts.array_script, array.str());

  std::ostringstream study;
  study << SbatchHeader("simchair-sensitivity-study", options, slurm / "study.log");
  study << "#SBATCH --cpus-per-task=1\n"
        << "# Written by `simchair sensitivity --slurm`: once the array has finished (afterok), every run of the\n"
        << "# study is there; this reuses their stages and writes sensitivity.csv, the charts and the report.\n";
  study << "set -euo pipefail\nexec " << command << " --jobs 1\n";
  WriteScript(scripts.merge_script, study.str());
  return scripts;
}

}  // namespace simchair
