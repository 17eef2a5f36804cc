// `simchair run FILE --out DIR`: the whole chain, incrementally (see
// pipeline/end_to_end_run.h), then the summary table and the report.
#include <cstdint>
#include <iostream>

#include "core/installation.h"
#include "pipeline/command.h"
#include "pipeline/end_to_end_run.h"

namespace simchair {

Command RegisterRunCommand(CLI::App& parent) {
  CLI::App* app = parent.add_subcommand(
      "run", "run ring, rubber, fit-liner, combine and simulate (every load case x rope.speeds), reusing unchanged "
             "stages; write DIR/summary.csv and DIR/report/index.html");
  struct Args {
    std::string file;
    RunOptions options;
    std::string out;
  };
  auto args = std::make_shared<Args>();
  app->add_option("FILE", args->file, kInstallationFileHelp)->required();
  app->add_option("--out", args->out, "output directory; each stage writes DIR/<stage>/")->required();
  app->add_flag("--force", args->options.force, "rerun every stage even if its inputs are unchanged");
  args->options.extend_rubber_curves = true;
  app->add_flag("--no-extend-rubber", [args](std::int64_t) { args->options.extend_rubber_curves = false; },
                "do not rerun the rubber stage deeper when a passage is on the steel past a rubber curve that could "
                "go deeper (default: up to 2 reruns, each said in the log and the report)");
  app->add_option("--jobs", args->options.jobs, "threads for the rubber models and the simulate runs (default: all cores)")
      ->check(ThreadCount());
  // Checked by RunEndToEnd against the modelled range, with a message of ours
  // (CLI11's PositiveNumber named a 309-digit upper bound).
  app->add_option("--speeds", args->options.speeds_m_per_s,
                  "rope speeds to simulate, m/s, 0.2 .. 12 (default: rope.speeds)");
  app->add_flag("--allow-tension-extrapolation", args->options.allow_tension_extrapolation,
                kAllowTensionExtrapolationHelp);
  app->add_option("--load-cases", args->options.load_case_ids, "load case ids to simulate (default: all)");
  app->add_flag("--full-timeseries", args->options.full_timeseries,
                "write every sample to each timeseries.csv (default: one row per 10 ms plus each column's peak)");
  app->add_option("--timeseries-format", args->options.timeseries_format,
                  "file format of each passage's time series: csv (timeseries.csv, default), csv.gz "
                  "(timeseries.csv.gz) or mat (timeseries.mat, MAT v7.3: one variable per column, units struct)");
  return {app, [args](const Log& log) {
            const Installation inst = LoadInstallation(args->file);
            args->options.out_dir = args->out;
            const RunOutcome outcome = RunEndToEnd(inst, args->options, log);
            log.Info("summary: " + outcome.summary_csv.string());
            if (!outcome.report_html.empty()) log.Info("report: " + outcome.report_html.string());
            for (const std::string& note : outcome.rubber_extensions) log.Info(note);
            if (outcome.passages_beyond_curves.empty()) return 0;
            // Results written, but not every peak is the model's (README "Exit status").
            std::string list;
            for (const std::string& p : outcome.passages_beyond_curves) list += "\n  " + p;
            log.Warning(std::to_string(outcome.passages_beyond_curves.size()) +
                        " passage(s) left a table's computed range (its linear extension acted; summary.csv "
                        "within_curves = 0, the report marks the rows); exit status " +
                        std::to_string(kExitBeyondCurves) + ":" + list);
            return kExitBeyondCurves;
          }};
}

}  // namespace simchair
