// `simchair sensitivity FILE --out DIR --slurm [--submit]`: the study as a
// Slurm job array, as `simchair sweep --slurm` runs a sweep
// (pipeline/slurm_sweep_scripts.h; its options, checks and submission):
//
//   DIR/sensitivity/slurm/levels-array.sh   #SBATCH --array=0-L; task K runs
//                                           simchair sensitivity FILE --out DIR --level K
//                                           (0: the file as it is; 1 .. L: the levels)
//   DIR/sensitivity/slurm/study.sh          simchair sensitivity FILE --out DIR: every run
//                                           is there, so it reuses every stage and writes
//                                           the table, the charts and the report
//
// All tasks share DIR/sensitivity/cache (a shared file system). Every path is absolute.
#pragma once

#include <filesystem>
#include <string>
#include <vector>

#include "pipeline/slurm_sweep_scripts.h"

namespace simchair {

// `vary`: the --vary options to pass on (empty: the file's [sensitivity]).
SlurmSweepScripts WriteSlurmSensitivityScripts(const std::filesystem::path& simchair_executable,
                                               const std::filesystem::path& installation_file,
                                               const std::filesystem::path& out_dir,
                                               const std::vector<std::string>& vary, const SlurmSweepOptions& options,
                                               std::size_t levels);

}  // namespace simchair
