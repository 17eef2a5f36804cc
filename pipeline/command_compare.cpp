#include <iostream>

#include "pipeline/command.h"
#include "pipeline/design_compare.h"

namespace simchair {

Command RegisterCompareCommand(CLI::App& parent) {
  CLI::App* app = parent.add_subcommand(
      "compare", "which of two `simchair run` directories' designs is better and why: the verdict, the inputs that "
                 "differ, the governing case (|C| N, |M_C| N m, stress at A-A MPa, fatigue life years), every load "
                 "case and speed by change; with --out a report (index.html, SVGs, comparison.csv)");
  struct Args {
    std::string a, b, out;
    bool common_only = false;
  };
  auto args = std::make_shared<Args>();
  app->add_option("DIR_A", args->a, "run directory of design A (holds summary.csv)")->required();
  app->add_option("DIR_B", args->b, "run directory of design B")->required();
  app->add_option("--out", args->out, "write the comparison report there: index.html, its SVGs, comparison.csv");
  app->add_flag("--common-only", args->common_only,
                "compare the load cases and speeds both runs have (default: refuse runs whose cases differ)");
  return {app, [args](const Log& log) {
            CompareOptions options;
            options.report_dir = args->out;
            options.common_only = args->common_only;
            std::cout << CompareRuns(args->a, args->b, options, log);
            return 0;
          }};
}

}  // namespace simchair
