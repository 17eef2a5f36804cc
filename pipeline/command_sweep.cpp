// `simchair sweep` and `simchair sweep-merge` (pipeline/design_sweep.h), and
// `simchair sweep ... --slurm [--submit]`: the job-array and merge scripts of
// pipeline/slurm_sweep_scripts.h (docs/sweeps.md).
#include <filesystem>
#include <iostream>

#include "core/error.h"
#include "core/installation.h"
#include "pipeline/command.h"
#include "pipeline/design_sweep.h"
#include "pipeline/slurm_sweep_scripts.h"
#include "pipeline/sweep_size.h"

namespace simchair {

void RegisterSweepCommands(CLI::App& parent, std::vector<Command>& commands) {
  CLI::App* sweep = parent.add_subcommand(
      "sweep", "run the chain for every point of a grid of installation-key values (SI units as in the file), "
               "optionally one shard K/N of it; or (--slurm) write the Slurm job-array and merge scripts");
  struct SweepArgs {
    std::string file, grid, out, shard;
    int jobs = 0;
    bool slurm = false, submit = false, allow_large_grid = false;
    SlurmSweepOptions slurm_options;
  };
  auto args = std::make_shared<SweepArgs>();
  sweep->add_option("FILE", args->file, kInstallationFileHelp)->required();
  sweep->add_option("--grid", args->grid, "grid file (TOML): [grid] \"dotted.key\" = [values], [run] load_cases")
      ->required();
  sweep->add_option("--out", args->out, "sweep directory (shard tables, points/, shared cache/)")->required();
  sweep->add_option("--shard", args->shard, "run shard K of N (points i with i mod N = K - 1), e.g. 3/8");
  sweep->add_option("--jobs", args->jobs, "threads for the simulate runs of a point (default: all cores)")
      ->check(ThreadCount());
  sweep->add_flag("--allow-large-grid", args->allow_large_grid,
                  "run (or write the Slurm scripts for) a grid of more than 10000 points");
  CLI::Option* slurm = sweep->add_flag(
      "--slurm", args->slurm,
      "write DIR/slurm/sweep-array.sh (a job array, one shard per task) and DIR/slurm/sweep-merge.sh instead of "
      "running; prints the sbatch commands");
  sweep->add_flag("--submit", args->submit,
                  "with --slurm: submit both (sbatch; the merge with --dependency=afterok) and print the job ids")
      ->needs(slurm);
  sweep->add_option("--shards", args->slurm_options.shards,
                    "with --slurm: number of array tasks N (default: one per grid point)")
      ->needs(slurm);
  sweep->add_option("--partition", args->slurm_options.partition, "with --slurm: Slurm partition (default: the cluster's)")
      ->needs(slurm);
  sweep->add_option("--time", args->slurm_options.time,
                    "with --slurm: time limit per array task, HH:MM:SS or D-HH:MM:SS (default 01:00:00)")
      ->needs(slurm);
  sweep->add_option("--cpus-per-task", args->slurm_options.cpus_per_task,
                    "with --slurm: CPUs per array task, also its --jobs (default 1)")
      ->needs(slurm);
  commands.push_back({sweep, [args](const Log& log) {
                        const SweepGrid grid = LoadSweepGrid(args->grid);
                        const ShardSpec shard = ParseShard(args->shard.empty() ? "1/1" : args->shard);
                        // Its size first: a whole grid (or its Slurm scripts) past the limit is
                        // refused; a --shard is what the scripts run, already agreed to.
                        if (args->shard.empty() || args->slurm) CheckSweepSize(grid, args->allow_large_grid);
                        log.Info(SizeOfSweep(LoadInstallation(args->file), grid, shard).Describe());
                        if (!args->slurm) {
                          RunSweep(args->file, grid, shard, args->out, args->jobs, log);
                          return 0;
                        }
                        if (!args->shard.empty())
                          throw InputError("--shard: got '" + args->shard +
                                           "' with --slurm; the array tasks choose their shards (--shards N sets N)");
                        CheckSlurmSweepOptions(args->slurm_options, grid.PointCount());
                        CheckSweepGrid(args->file, grid);  // every point, before anything is submitted
                        const SlurmSweepScripts scripts =
                            WriteSlurmSweepScripts(std::filesystem::read_symlink("/proc/self/exe"), args->file,
                                                   args->grid, args->out, args->slurm_options, grid.PointCount());
                        std::cout << "array script: " << scripts.array_script.string() << " (" << scripts.shards
                                  << " tasks)\nmerge script: " << scripts.merge_script.string() << "\n";
                        if (!args->submit) {
                          std::cout << "submit with:\n  A=$(sbatch --parsable " << scripts.array_script.string()
                                    << ")\n  sbatch --dependency=afterok:$A " << scripts.merge_script.string() << "\n";
                          return 0;
                        }
                        const SlurmSubmission submitted = SubmitSlurmSweep(scripts);
                        std::cout << "submitted: array job " << submitted.array_job_id << " (" << scripts.shards
                                  << " tasks), merge job " << submitted.merge_job_id << " (afterok:"
                                  << submitted.array_job_id << ")\n";
                        return 0;
                      }});

  CLI::App* merge = parent.add_subcommand("sweep-merge", "join the shard tables of a sweep into DIR/sweep.csv");
  auto dir = std::make_shared<std::string>();
  merge->add_option("DIR", *dir, "sweep directory holding shard-K-of-N.csv")->required();
  commands.push_back({merge, [dir](const Log& log) {
                        log.Info("merged: " + MergeSweepShards(*dir).string());
                        return 0;
                      }});
}

}  // namespace simchair
