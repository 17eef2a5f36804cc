// `simchair run`: every stage of the chain on one installation, each in
// DIR/<stage>/, then DIR/summary.csv and DIR/report/index.html.
//
//   ring ─────┐
//   rubber ───┴─ combine ──┐
//   fit-liner ─────────────┴─ simulate (load cases x speeds, in parallel)
//
// Incremental: a stage whose input hash (its installation slice, the tables it
// reads, the version) matches its stage.json and whose files are all there is
// reused; anything else reruns it, into a temporary directory that replaces the
// old one only when the stage has succeeded.
#pragma once

#include <atomic>
#include <filesystem>
#include <string>
#include <vector>

#include "core/installation.h"
#include "core/log.h"
#include "pipeline/peak_summary.h"
#include "pipeline/run_directory.h"  // kRunIncompleteFile, CheckRunFinished
#include "stages/simulate_stage.h"   // SimulateRunName

namespace simchair {

struct RunOptions {
  std::filesystem::path out_dir;
  bool force = false;                 // rerun every stage
  int jobs = 0;                       // threads for the simulate runs; 0 = all cores
  std::vector<double> speeds_m_per_s; // empty: rope.speeds of the installation
  std::vector<int> load_case_ids;     // empty: every load case
  bool write_report = true;
  bool full_timeseries = false;       // every sample in timeseries.csv (default: every 10 ms and the peaks)
  std::string timeseries_format = "csv";  // csv | csv.gz | mat (stages/timeseries_file.h)
  bool allow_tension_extrapolation = false;  // fit the liner far outside the pull test's tensions
  // Rerun the rubber stage deeper while passages are on the steel past a
  // curve that could go deeper (pipeline/rubber_extension.h; `simchair run`
  // does unless --no-extend-rubber; sweeps and studies compare designs on the
  // curves asked for).
  bool extend_rubber_curves = false;
  // A sweep point whose grid sets rope.speeds: a [fatigue] spectrum speed
  // may be none of them (the fatigue stage is then skipped, with a warning).
  bool speeds_set_by_sweep_grid = false;
  // Optional content-addressed store of stage results shared between runs
  // (a sweep's points): CACHE/<stage>/<input hash>/.
  std::filesystem::path stage_cache_dir;
  // Another thread's request to stop (Ctrl-C from Python, issue 31): the run
  // stops at its next rubber increment, passage step or stage with Cancelled
  // (core/error.h), the stage running then writes nothing and the directory
  // keeps its run-incomplete marker.
  const std::atomic<bool>* cancel = nullptr;
};

struct StageOutcome {
  std::string stage;                  // "ring", "rubber", "fit-liner", "combine", "simulate/lc6_v2.60"
  bool reused = false;
  double elapsed_s = 0.0;
};

struct RunOutcome {
  std::vector<StageOutcome> stages;
  std::filesystem::path summary_csv;
  std::filesystem::path report_html;
  // Validity (issue 27): the passages (summary rows) that left a table's
  // computed range, "LC6 at 2.8 m/s: hold_down_ring"; empty: every peak of
  // the run came from computed curves only.
  std::vector<std::string> passages_beyond_curves;
  std::vector<SummaryRow> summary_rows;  // summary.csv's rows
  // Issue 26: the rubber curves the run extended itself (reruns of the rubber
  // stage, pipeline/rubber_extension.h), as the log and the report say them.
  std::vector<std::string> rubber_extensions;
};

// `simchair run`'s exit status when the run succeeded and wrote every result
// but some passage left its computed curves (README "Exit status").
inline constexpr int kExitBeyondCurves = 5;

// Checks every choice (load cases, speeds, sections) before any stage, then
// takes the directory's lock (waiting for another run there), removes what an
// interrupted run left, and marks the directory DIR/run-incomplete.txt with
// summary.csv and report/ removed until every stage has succeeded; a failed
// run leaves the marker with its error and the stages that did finish.
RunOutcome RunEndToEnd(const Installation& installation, const RunOptions& options, const Log& log);


}  // namespace simchair
