#include "pipeline/end_to_end_run.h"

#include <fcntl.h>
#include <sys/file.h>
#include <unistd.h>

#include <algorithm>
#include <atomic>
#include <cerrno>
#include <chrono>
#include <cmath>
#include <cstdio>
#include <cstdlib>
#include <ctime>
#include <fstream>
#include <sstream>
#include <exception>
#include <functional>
#include <mutex>
#include <sstream>

#include "stages/all_stages.h"
#include "stages/combine_stage.h"
#include "stages/fit_liner_stage.h"
#include "core/content_hash.h"
#include "core/atomic_file.h"
#include "core/error.h"
#include "core/user_files.h"
#include "dynamics/section_stress_history.h"
#include "stages/simulate_stage.h"
#include "stages/ring_stage.h"
#include "stages/rubber_stage.h"
#include "stages/fatigue_stage.h"
#include "pipeline/input_checks.h"
#include "pipeline/peak_summary.h"
#include "pipeline/report.h"
#include "pipeline/run_directory.h"
#include "pipeline/run_inputs.h"
#include "pipeline/rubber_extension.h"
#include "stages/parallel_for.h"
#include "stages/stage_stamp.h"
#include "stages/stage_tasks.h"
#include "stages/table_contract.h"
#include "simchair/version.h"

namespace simchair {
namespace {

namespace fs = std::filesystem;

double SecondsSince(std::chrono::steady_clock::time_point start) {
  return std::chrono::duration<double>(std::chrono::steady_clock::now() - start).count();
}

// Runs `body` into a fresh temporary directory and swaps it in as `dir` only
// on success, so that a failed or interrupted stage never leaves half a result.
struct StageContext {
  bool force = false;
  fs::path cache;  // empty: no shared cache
  const Log& log;
  const std::atomic<bool>* cancel = nullptr;  // RunOptions::cancel
};

// `to` with the files of `from`, as hard links (a sweep's 20 points held 20
// copies of the 5.8 MB rubber stage), copied only across file systems. A
// stage's files are never written in place -- a rerun writes a new
// temporary directory and renames it over the old -- so sharing them is safe.
void LinkOrCopyTree(const fs::path& from, const fs::path& to) {
  fs::create_directories(to);
  for (const fs::directory_entry& entry : fs::recursive_directory_iterator(from)) {
    const fs::path target = to / fs::relative(entry.path(), from);
    if (entry.is_directory()) {
      fs::create_directories(target);
      continue;
    }
    std::error_code ec;
    fs::create_hard_link(entry.path(), target, ec);
    if (ec) fs::copy_file(entry.path(), target, fs::copy_options::overwrite_existing);
  }
}

StageOutcome RunStage(const std::string& stage, const fs::path& dir, const std::string& input_hash,
                      const StageContext& context, const std::function<void(const fs::path&)>& body) {
  const Log& log = context.log;
  if (context.cancel != nullptr && context.cancel->load(std::memory_order_relaxed))
    throw Cancelled("stage " + stage + ": stopped before it ran (interrupted)");
  if (!context.force && StageIsCurrent(dir, input_hash)) {
    log.Verbose("stage " + stage + ": reused (inputs unchanged, hash " + input_hash + ")");
    return {stage, true, 0.0};
  }
  const fs::path cached = context.cache.empty() ? fs::path() : context.cache / stage / input_hash;
  if (!context.force && !cached.empty() && StageIsCurrent(cached, input_hash)) {
    fs::remove_all(dir);
    fs::create_directories(dir.parent_path());
    LinkOrCopyTree(cached, dir);
    log.Verbose("stage " + stage + ": reused from the shared cache " + cached.string());
    return {stage, true, 0.0};
  }
  const auto start = std::chrono::steady_clock::now();
  log.Progress(stage, "running");
  // PID and a number of this process's own: two stages of one run never share
  // a temporary directory, whatever their names.
  static std::atomic<long> next_temporary{0};
  const fs::path temporary = dir.string() + ".tmp." + std::to_string(static_cast<long>(::getpid())) + "." +
                             std::to_string(next_temporary++);
  fs::remove_all(temporary);
  fs::create_directories(temporary);
  try {
    body(temporary);
  } catch (...) {
    std::error_code ec;
    fs::remove_all(temporary, ec);
    throw;
  }
  StageStamp stamp{stage, input_hash, kVersion, FilesIn(temporary), SecondsSince(start)};
  WriteStageStamp(temporary, stamp);
  fs::remove_all(dir);
  fs::rename(temporary, dir);
  if (!cached.empty()) {
    std::error_code ec;  // a cache that cannot be written only costs time later
    fs::remove_all(cached, ec);
    fs::create_directories(cached.parent_path(), ec);
    try {
      LinkOrCopyTree(dir, cached);
    } catch (const fs::filesystem_error&) {
      fs::remove_all(cached, ec);
    }
  }
  char line[160];
  std::snprintf(line, sizeof(line), "stage %s: ran in %.2f s", stage.c_str(), stamp.elapsed_s);
  log.Info(line);
  return {stage, false, stamp.elapsed_s};
}

}  // namespace

namespace {

RunOutcome RunStages(const Installation& installation, const RunOptions& options, const Log& log,
                     const std::vector<int>& ids, const std::vector<double>& speeds, TimeseriesFormat format,
                     const std::vector<std::string>& notes);

// A table of the run directory that a stage refuses is most likely one edited
// by hand: its stage is reused (its stamp is current) and every rerun would
// fail on it again. The way out, for an error that names a file there.
std::string EditedTableHint(const std::string& message, const fs::path& out) {
  if (message.find(out.string() + "/") == std::string::npos) return "";
  return "\n(a table under " + out.string() + " edited by hand is reused as it is: `simchair run --force` "
         "recomputes every stage, or delete that stage's folder)";
}
}  // namespace

RunOutcome RunEndToEnd(const Installation& installation, const RunOptions& options, const Log& log) {
  // Every choice is checked before any stage runs (the stages take a minute).
  std::vector<int> ids = options.load_case_ids;
  if (ids.empty())
    for (const LoadCase& lc : installation.load_cases) ids.push_back(lc.id);
  for (const int id : ids) installation.FindLoadCase(id);  // InputError naming the ids there are
  const bool own_speeds = !options.speeds_m_per_s.empty();
  const std::vector<double> speeds = own_speeds ? options.speeds_m_per_s : installation.rope.speeds_m_per_s;
  if (speeds.empty()) throw InputError(installation.source.string() + ": no rope speeds to simulate");
  CheckEachPassageOnce(ids, speeds);
  for (const std::string& warning : installation.warnings) log.Warning(warning);
  for (const double v : speeds)
    if (own_speeds)
      if (const std::string warning = CheckRopeSpeed(v, "--speeds"); !warning.empty()) log.Warning(warning);
  CheckStageInputs(installation, {.allow_tension_extrapolation = options.allow_tension_extrapolation,
                                   .spectrum_speeds_in_rope_speeds = !options.speeds_set_by_sweep_grid});
  CheckPassages(installation, ids, speeds);
  const TimeseriesFormat timeseries_format = ParseTimeseriesFormat(options.timeseries_format);

  const fs::path& out = options.out_dir;
  PrepareOutputDirectory(out, "--out");
  const RunDirectoryLock lock(out, log);
  RemoveLeftovers(out, log);
  // From here until the summary is written, the marker says that the summary
  // and report there (an earlier run's, if any) are stale; they stay
  // readable until this run replaces them (a failed run must not lose them).
  const fs::path marker = out / kRunIncompleteFile;
  WriteFileAtomically(marker, "run started " + Now() + " (pid " + std::to_string(static_cast<long>(::getpid())) +
                                  ") for " + installation.source.string() +
                                  "\nsummary.csv and report/ are written when every stage has succeeded; while "
                                  "this file exists, those there are STALE (of an earlier run, if any) and "
                                  "`simchair compare` refuses the directory\n");
  MarkReportStale(out / "report" / "index.html");
  SetMarkerForInterruptions(marker);
  WriteRunInputs(installation, out);  // what `simchair compare` names key by key (issue 29)
  try {
    RunOutcome outcome;  // the last round's, the rubber curves extended while passages are on the steel
    const auto run_stages = [&](const Installation& inst, const std::vector<std::string>& notes) {
      outcome = RunStages(inst, options, log, ids, speeds, timeseries_format, notes);
      return outcome.summary_rows;
    };
    std::vector<std::string> extensions;  // not in `outcome`: each round replaces it
    if (options.extend_rubber_curves)
      RunExtendingRubber(installation, run_stages, log, out / "rubber_extensions.txt", &extensions);
    else
      run_stages(installation, {});
    outcome.rubber_extensions = extensions;
    SetMarkerForInterruptions({});
    fs::remove(marker);
    return outcome;
  } catch (const InputError& e) {
    SetMarkerForInterruptions({});
    std::ofstream(marker, std::ios::app) << "failed: " << e.what() << "\n";
    throw InputError(std::string(e.what()) + EditedTableHint(e.what(), out));
  } catch (const std::exception& e) {
    SetMarkerForInterruptions({});
    std::ofstream(marker, std::ios::app) << "failed: " << e.what() << "\n";
    throw;
  }
}

namespace {
// out/summary.csv: one row per passage (the simulate stage's tasks), in
// their order, with the fatigue damage when the fatigue stage ran; the rows
// for the report.
std::vector<SummaryRow> WriteRunSummary(const std::vector<StageTask>& passages, bool fatigue_ran, const fs::path& out) {
  std::vector<SummaryRow> rows;
  ContentHash summary_hash;
  // The summary's hash is of its inputs (each passage's input hash), not of
  // the summary.json files: those hold compute times, and two correct runs
  // must give the same summary.csv byte for byte.
  summary_hash.Add("simchair run summary");
  for (const StageTask& passage : passages) {
    rows.push_back(ReadSummaryRow(passage.dir / "summary.json"));
    summary_hash.Add(passage.input_hash);
  }
  if (fatigue_ran) summary_hash.AddFile(PassageDamageContract().InRun(out));
  SpringTable summary = SummaryTable(rows, NewTableMetadata("simchair run", summary_hash.Hex()));
  if (fatigue_ran) AppendDamageColumn(StageFolder(FatigueStage(), out), &summary);
  WriteSpringTable(out / "summary.csv", summary, kSummarySignificantDigits);
  return rows;
}

// The tasks of one stage, side by side on `jobs` threads (a stage's tasks
// write folders of their own; a passage's progress is counted), in task order.
std::vector<StageOutcome> RunTasks(const StageDescriptor& stage, const std::vector<StageTask>& tasks, int jobs,
                                   const StageContext& context) {
  std::vector<StageOutcome> outcomes(tasks.size());
  if (tasks.size() == 1) {
    outcomes[0] = RunStage(tasks[0].name, tasks[0].dir, tasks[0].key, context, tasks[0].write);
    return outcomes;
  }
  ParallelFor(
      tasks.size(), jobs,
      [&](std::size_t i) { outcomes[i] = RunStage(tasks[i].name, tasks[i].dir, tasks[i].key, context, tasks[i].write); },
      [&](std::size_t done) {
        context.log.Progress(stage.name, std::to_string(done) + "/" + std::to_string(tasks.size()) +
                                             (RunsPerLoadCase(stage) ? " passages" : " runs"));
      });
  return outcomes;
}

// Every stage of AllStages() in its order: its tasks made when the stages
// before it have run (their tables are in its hash), then run or reused.
RunOutcome RunStages(const Installation& installation, const RunOptions& options, const Log& log,
                     const std::vector<int>& ids, const std::vector<double>& speeds, TimeseriesFormat format,
                     const std::vector<std::string>& notes) {
  const auto start = std::chrono::steady_clock::now();
  const fs::path& out = options.out_dir;
  RunOutcome outcome;
  const StageContext context{options.force, options.stage_cache_dir, log, options.cancel};
  // One gnuplot for the ring, passage and report pictures of the run (a start
  // costs ~30 ms, a plot a few), started only if something is drawn. The
  // rubber, fit-liner and combine stages draw with a gnuplot of their own:
  // one start each, on a cold run only.
  GnuplotSession plotter(log, GnuplotSession::Start::kAtFirstPlot);
  const StageRunContext run{.run_dir = out,
                            .load_case_ids = ids,
                            .speeds_m_per_s = speeds,
                            .full_timeseries = options.full_timeseries,
                            .timeseries_format = format,
                            .allow_tension_extrapolation = options.allow_tension_extrapolation,
                            .jobs = options.jobs,
                            .plotter = &plotter,
                            .log = &log,
                            .cancel = options.cancel,
                            .stage_cache_dir = options.stage_cache_dir};
  std::vector<StageTask> passages;
  bool fatigue_ran = false;
  for (const StageDescriptor* stage : AllStages()) {
    const std::vector<StageTask> tasks = stage->tasks(installation, run);
    if (tasks.empty()) {
      fs::remove_all(StageFolder(*stage, out));  // no stale table of an earlier run in the report or summary
      continue;
    }
    const std::vector<StageOutcome> ran = RunTasks(*stage, tasks, options.jobs, context);
    outcome.stages.insert(outcome.stages.end(), ran.begin(), ran.end());
    if (stage == &SimulateStage()) passages = tasks;
    if (stage == &FatigueStage()) fatigue_ran = true;
  }

  const std::vector<SummaryRow> rows = WriteRunSummary(passages, fatigue_ran, out);
  outcome.summary_csv = out / "summary.csv";
  outcome.passages_beyond_curves = PassagesBeyondCurves(rows);
  outcome.summary_rows = rows;
  if (options.write_report) outcome.report_html = WriteReport(installation, out, rows, plotter, notes);

  const std::size_t reused = static_cast<std::size_t>(
      std::count_if(outcome.stages.begin(), outcome.stages.end(), [](const StageOutcome& s) { return s.reused; }));
  char line[200];
  std::snprintf(line, sizeof(line), "%zu of %zu stages reused, %zu rerun; %.2f s in all", reused,
                outcome.stages.size(), outcome.stages.size() - reused, SecondsSince(start));
  log.Info(reused == outcome.stages.size() ? std::string("nothing changed: every stage reused; ") + line : line);
  return outcome;
}
}  // namespace

}  // namespace simchair
