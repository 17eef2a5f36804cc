// `simchair sensitivity FILE --out DIR [--vary KEY=LOW:HIGH ...] [--jobs N]`
// (pipeline/design_sensitivity.h, docs/sensitivity.md).
#include <cmath>
#include <cstdio>
#include <iostream>

#include "core/installation.h"
#include "pipeline/command.h"
#include "pipeline/design_sensitivity.h"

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
  };
  auto args = std::make_shared<Args>();
  app->add_option("FILE", args->file, kInstallationFileHelp)->required();
  app->add_option("--out", args->out, "directory: the run of FILE as it is, and DIR/sensitivity/ with the study")
      ->required();
  app->add_option("--vary", args->vary,
                  "KEY=LOW:HIGH (absolute, the key's unit) or KEY=xLOW:HIGH (factors on the file's value), "
                  "instead of the file's [sensitivity] table; repeatable");
  app->add_option("--jobs", args->jobs, "threads for the rubber models and the passages (default: all cores)")
      ->check(CLI::NonNegativeNumber);
  return {app, [args](const Log& log) {
            const Installation inst = LoadInstallation(args->file);
            std::vector<SensitivityInput> inputs = inst.sensitivity;
            if (!args->vary.empty()) {
              inputs.clear();
              for (const std::string& v : args->vary) inputs.push_back(ParseSensitivityOption(v));
            }
            const SensitivityPlan plan = PlanSensitivity(args->file, inputs);  // every level checked first
            const SensitivityResult result = RunSensitivity(plan, args->out, args->jobs, log);
            PrintStudy(plan, result, args->out);
            return 0;
          }};
}

}  // namespace simchair
