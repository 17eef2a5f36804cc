// `simchair sensitivity FILE --out DIR [--vary KEY=LOW:HIGH ...] [--jobs N]`
// (pipeline/design_sensitivity.h, docs/sensitivity.md).
#include <cmath>
#include <cstdio>
#include <filesystem>
#include <iostream>

#include "core/installation.h"
#include "pipeline/command.h"
#include "pipeline/design_sensitivity.h"
#include "pipeline/sensitivity_slurm.h"

namespace simchair {

namespace {

void PrintStudy(const SensitivityPlan& plan, const SensitivityResult& result, const std::string& out) {
  std::printf("inputs ranked by their largest change of a governing quantity (%% change at low / high):\n");
  for (const std::size_t i : RankInputs(plan, result)) {
    std::printf("  %-36s", plan.inputs[i].name.c_str());
    for (std::size_t l = 0; l < plan.levels.size(); ++l) {
      if (plan.levels[l].input != i || plan.levels[l].high) continue;
      for (std::size_t q = 0; q < 2; ++q) {  // |C| and |M_C|, the rest in the table
        const double lo = 100.0 * (result.levels[l][q] - result.base[q]) / result.base[q];
        const double hi = 100.0 * (result.levels[l + 1][q] - result.base[q]) / result.base[q];
        std::printf("  %s %+6.1f / %+6.1f", StudyQuantities()[q].column, lo, hi);
      }
    }
    std::printf("\n");
  }
  std::printf("table: %s/sensitivity/sensitivity.csv\nreport: %s/report/index.html\n", out.c_str(), out.c_str());
}

template <typename Args>
int WriteSlurm(const Args& args, const SensitivityPlan& plan) {
  const SlurmSweepScripts scripts =
      WriteSlurmSensitivityScripts(std::filesystem::read_symlink("/proc/self/exe"), args.file, args.out, args.vary,
                                   args.slurm_options, plan.levels.size());
  std::cout << "array script: " << scripts.array_script.string() << " (" << scripts.shards
            << " tasks)\nstudy script: " << scripts.merge_script.string() << "\n";
  if (!args.submit) {
    std::cout << "submit with:\n  A=$(sbatch --parsable " << scripts.array_script.string()
              << ")\n  sbatch --dependency=afterok:$A " << scripts.merge_script.string() << "\n";
    return 0;
  }
  const SlurmSubmission submitted = SubmitSlurmSweep(scripts);
  std::cout << "submitted: array job " << submitted.array_job_id << " (" << scripts.shards << " tasks), study job "
            << submitted.merge_job_id << " (afterok:" << submitted.array_job_id << ")\n";
  return 0;
}

}  // namespace

Command RegisterSensitivityCommand(CLI::App& parent) {
  CLI::App* app = parent.add_subcommand(
      "sensitivity", "vary the inputs of the installation's [sensitivity] table (or --vary) one at a time at their "
                     "low and high levels and show how the governing loads (N, N m, MPa), the damage and the fatigue "
                     "life change: DIR/sensitivity/sensitivity.csv, tornado charts, the run's report");
  struct Args {
    std::string file, out;
    std::vector<std::string> vary;
    int jobs = 0;
    int level = -1;
    bool slurm = false, submit = false;
    SlurmSweepOptions slurm_options;
  };
  auto args = std::make_shared<Args>();
  app->add_option("FILE", args->file, kInstallationFileHelp)->required();
  app->add_option("--out", args->out, "directory: the run of FILE as it is, and DIR/sensitivity/ with the study")
      ->required();
  app->add_option("--vary", args->vary,
                  "KEY=LOW:HIGH (absolute, the key's unit) or KEY=xLOW:HIGH (factors on the file's value), "
                  "instead of the file's [sensitivity] table; repeatable");
  app->add_option("--jobs", args->jobs, "threads for the rubber models and the passages (default: all cores)")
      ->check(ThreadCount());
  app->add_option("--level", args->level,
                  "run only one run of the study (0: the file as it is; K: level K), as a Slurm array task does");
  CLI::Option* slurm = app->add_flag(
      "--slurm", args->slurm,
      "write DIR/sensitivity/slurm/levels-array.sh (one array task per run) and study.sh (the outputs, "
      "afterwards) instead of running; prints the sbatch commands");
  app->add_flag("--submit", args->submit, "with --slurm: submit both (the study after the array) and print the job ids")
      ->needs(slurm);
  app->add_option("--partition", args->slurm_options.partition, "with --slurm: Slurm partition")->needs(slurm);
  app->add_option("--time", args->slurm_options.time, "with --slurm: time limit per task (default 01:00:00)")
      ->needs(slurm);
  app->add_option("--cpus-per-task", args->slurm_options.cpus_per_task,
                  "with --slurm: CPUs per task, also its --jobs (default 1)")
      ->needs(slurm);
  return {app, [args](const Log& log) {
            const Installation inst = LoadInstallation(args->file);
            std::vector<SensitivityInput> inputs = inst.sensitivity;
            if (!args->vary.empty()) {
              inputs.clear();
              for (const std::string& v : args->vary) inputs.push_back(ParseSensitivityOption(v));
            }
            const SensitivityPlan plan = PlanSensitivity(args->file, inputs);  // every level checked first
            if (args->slurm) return WriteSlurm(*args, plan);
            if (args->level >= 0) {
              RunSensitivityLevel(plan, static_cast<std::size_t>(args->level), args->out, args->jobs, log);
              return 0;
            }
            const SensitivityResult result = RunSensitivity(plan, args->out, args->jobs, log);
            PrintStudy(plan, result, args->out);
            return 0;
          }};
}

}  // namespace simchair
