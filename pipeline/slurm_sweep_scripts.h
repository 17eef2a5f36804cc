// `simchair sweep FILE --grid GRID --out DIR --slurm [--submit]`: the Slurm
// batch scripts that run a design sweep (pipeline/design_sweep.h) as a job
// array, one shard per array task, and merge the shard tables afterwards.
//
//   DIR/slurm/sweep-array.sh   #SBATCH --array=1-N; each task runs
//                              simchair sweep ... --shard ${SLURM_ARRAY_TASK_ID}/${SLURM_ARRAY_TASK_COUNT}
//   DIR/slurm/sweep-merge.sh   simchair sweep-merge DIR
//
// submitted as (what --submit does, and docs/sweeps.md shows):
//   A=$(sbatch --parsable DIR/slurm/sweep-array.sh)
//   sbatch --parsable --dependency=afterok:$A DIR/slurm/sweep-merge.sh
//
// Every path in the scripts is absolute (the simchair executable, the
// installation, the grid, DIR), so they run from any directory of a cluster
// that shares the file system. Logs: DIR/slurm/shard-K-of-N.log, DIR/slurm/merge.log.
#pragma once

#include <filesystem>
#include <string>

#include "core/log.h"

namespace simchair {

struct SlurmSweepOptions {
  int shards = 0;              // N array tasks; 0: one per grid point
  std::string partition;       // empty: the cluster's default partition
  std::string time = "01:00:00";  // per task, Slurm's format: MM, MM:SS, HH:MM:SS, D-HH[:MM[:SS]]
  int cpus_per_task = 1;       // also each task's --jobs
};

struct SlurmSweepScripts {
  std::filesystem::path array_script, merge_script;
  int shards = 0;
};

// InputError naming the option and the value: --shards outside 1 .. points,
// --time not a Slurm time limit, --cpus-per-task < 1, a --partition name with
// characters Slurm does not take.
void CheckSlurmSweepOptions(const SlurmSweepOptions& options, std::size_t points);

// Writes the two scripts (atomically, executable).
SlurmSweepScripts WriteSlurmSweepScripts(const std::filesystem::path& simchair_executable,
                                         const std::filesystem::path& installation_file,
                                         const std::filesystem::path& grid_file, const std::filesystem::path& out_dir,
                                         const SlurmSweepOptions& options, std::size_t points);

struct SlurmSubmission {
  std::string array_job_id, merge_job_id;
};

// Runs sbatch (from PATH) for both scripts, the merge after the array
// (--dependency=afterok). InputError when sbatch is missing or refuses, with
// its output.
SlurmSubmission SubmitSlurmSweep(const SlurmSweepScripts& scripts);

}  // namespace simchair
