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

std::string SimulateRunName(int load_case_id, double speed_m_per_s) {
  // Two decimals where they give the speed back exactly (every speed of the
  // reference: "lc6_v2.60"), else as many as it takes, so that two distinct
  // speeds never share a folder (2.601 and 2.604 were both "lc6_v2.60").
  char name[64];
  for (int decimals = 2; decimals <= 17; ++decimals) {
    char speed[40];
    std::snprintf(speed, sizeof(speed), "%.*f", decimals, speed_m_per_s);
    std::snprintf(name, sizeof(name), "lc%d_v%s", load_case_id, speed);
    if (std::strtod(speed, nullptr) == speed_m_per_s) break;
  }
  return name;
}

namespace {

// One passage of a run: its options, its directory and its name.
struct Job {
  SimulateOptions options;
  fs::path dir;
  std::string name;
};

// Every load case at every speed, in that order, reading the run's tables.
std::vector<Job> SimulateJobs(const Installation& installation, const RunOptions& options,
                              const std::vector<int>& ids, const std::vector<double>& speeds,
                              TimeseriesFormat format, GnuplotSession* plotter) {
  // Plots only where the report shows them: the speed closest to the nominal.
  double plotted_speed = speeds.front();
  for (const double v : speeds)
    if (std::abs(v - installation.rope.speed_m_per_s) < std::abs(plotted_speed - installation.rope.speed_m_per_s))
      plotted_speed = v;
  std::vector<Job> jobs;
  for (const int id : ids) {
    for (const double v : speeds) {
      Job job;
      job.options.load_case_id = id;
      job.options.speed_m_per_s = v;
      job.options.write_plots = v == plotted_speed;
      job.options.full_timeseries = options.full_timeseries;
      job.options.timeseries_format = format;
      job.options.plotter = plotter;
      job.options.liner_table = LinerMomentContract().InRun(options.out_dir);
      job.options.hold_down_table = HoldDownRingContract().InRun(options.out_dir);
      job.options.guide_ring_table = GuideRingEffectiveOffsetsContract().InRun(options.out_dir);
      job.name = SimulateRunName(id, v);
      job.dir = StageFolder(SimulateStage(), options.out_dir) / job.name;
      jobs.push_back(std::move(job));
    }
  }
  return jobs;
}

// Whether the run simulated every load case and speed of the fatigue
// spectrum; a warning naming the first one it left out if not.
bool SpectrumSimulated(const Installation& installation, const std::vector<Job>& jobs, const std::vector<int>& ids,
                       const std::vector<double>& speeds, const Log& log) {
  for (const FatigueSpectrumEntry& e : installation.fatigue.spectrum) {
    const bool simulated = std::any_of(jobs.begin(), jobs.end(), [&](const Job& job) {
      return job.options.load_case_id == e.load_case_id && std::abs(job.options.speed_m_per_s - e.speed_m_per_s) <=
                                                                1e-9 * e.speed_m_per_s;
    });
    if (!simulated) {
      std::ostringstream message;
      message << installation.fatigue.where << ": stage skipped: the spectrum's load case " << e.load_case_id
              << " at " << e.speed_m_per_s << " m/s was not simulated in this run (";
      // Say what left it out: the load case (--load-cases), else the speed.
      if (std::find(ids.begin(), ids.end(), e.load_case_id) == ids.end()) {
        message << "load cases";
        for (const int id : ids) message << ' ' << id;
      } else {
        message << "speeds";
        for (const double v : speeds) message << ' ' << v;
        message << " m/s";
      }
      message << ")";
      log.Warning(message.str());
      return false;
    }
  }
  return true;
}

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
// out/summary.csv: one row per passage, in job order, with the fatigue
// damage when the fatigue stage ran; the rows for the report.
std::vector<SummaryRow> WriteRunSummary(const std::vector<Job>& jobs, const std::vector<std::string>& input_hashes,
                                        bool fatigue_ran, const fs::path& out) {
  std::vector<SummaryRow> rows;
  ContentHash summary_hash;
  // The summary's hash is of its inputs (each passage's input hash), not of
  // the summary.json files: those hold compute times, and two correct runs
  // must give the same summary.csv byte for byte.
  summary_hash.Add("simchair run summary");
  for (std::size_t i = 0; i < jobs.size(); ++i) {
    rows.push_back(ReadSummaryRow(jobs[i].dir / "summary.json"));
    summary_hash.Add(input_hashes[i]);
  }
  if (fatigue_ran) summary_hash.AddFile(PassageDamageContract().InRun(out));
  SpringTable summary = SummaryTable(rows, NewTableMetadata("simchair run", summary_hash.Hex()));
  if (fatigue_ran) AppendDamageColumn(StageFolder(FatigueStage(), out), &summary);
  WriteSpringTable(out / "summary.csv", summary, kSummarySignificantDigits);
  return rows;
}

// Long function: the run's stages in their order, each a RunStage call; split, the order would be hidden.
RunOutcome RunStages(const Installation& installation, const RunOptions& options, const Log& log,
                     const std::vector<int>& ids, const std::vector<double>& speeds, TimeseriesFormat format,
                     const std::vector<std::string>& notes) {
  const auto start = std::chrono::steady_clock::now();
  const fs::path& out = options.out_dir;
  RunOutcome outcome;
  const StageContext context{options.force, options.stage_cache_dir, log};
  // One gnuplot for the ring, passage and report pictures of the run (a start
  // costs ~30 ms, a plot a few), started only if something is drawn. The
  // rubber, fit-liner and combine stages draw with a gnuplot of their own:
  // one start each, on a cold run only.
  GnuplotSession plotter(log, GnuplotSession::Start::kAtFirstPlot);

  // A stage's name and folder come from its declaration (stages/all_stages.h).
  const auto run_stage = [&](const StageDescriptor& stage, const std::string& input_hash,
                             const std::function<void(const fs::path&)>& body) {
    outcome.stages.push_back(RunStage(stage.name, StageFolder(stage, out), input_hash, context, body));
  };
  const RingStageInputs ring = RingStageInputs::From(installation);
  run_stage(RingStage(), RingStageInputHash(ring),
            [&](const fs::path& dir) { RunRingStage(ring, dir, log, RingStageOptions{.plotter = &plotter}); });
  const RubberStageInputs rubber = RubberStageInputs::From(installation);
  run_stage(RubberStage(), RubberStageInputHash(rubber), [&](const fs::path& d) { RunRubberStage(rubber, d, log, options.jobs); });
  const FitLinerOptions fit_liner{.allow_far_tension_extrapolation = options.allow_tension_extrapolation};
  run_stage(FitLinerStage(), FitLinerStageInputHash(installation),
            [&](const fs::path& dir) { RunFitLinerStage(installation, dir, log, fit_liner); });
  CombineInputs combine_inputs;
  combine_inputs.ring_k1 = GuideRingK1Contract().InRun(out);
  combine_inputs.hold_down_insert = HoldDownInsertContract().InRun(out);
  combine_inputs.guide_ring_cushion = GuideRingCushionContract().InRun(out);
  run_stage(CombineStage(), CombineStageInputHash(installation, combine_inputs),
            [&](const fs::path& dir) { RunCombineStage(installation, combine_inputs, dir, log); });

  // Simulate: every load case at every speed, on `jobs` threads. Each run has
  // its own directory and stamp; results are gathered in job order, so the
  // summary does not depend on the thread count.
  const std::vector<Job> jobs = SimulateJobs(installation, options, ids, speeds, format, &plotter);
  fs::create_directories(StageFolder(SimulateStage(), out));
  std::vector<StageOutcome> simulate_outcomes(jobs.size());
  std::vector<std::string> input_hashes(jobs.size());
  ParallelFor(
      jobs.size(), options.jobs,
      [&](std::size_t i) {
        const Job& job = jobs[i];
        input_hashes[i] = SimulateStageInputHash(installation, job.options);
        simulate_outcomes[i] = RunStage(
            SimulateStage().name + "/" + job.name, job.dir,
            SimulateStageKey(input_hashes[i], job.options.timeseries_format), context,
            [&](const fs::path& dir) { RunSimulateStage(installation, job.options, dir, log); });
      },
      [&](std::size_t done) {
        log.Progress("simulate", std::to_string(done) + "/" + std::to_string(jobs.size()) + " passages");
      });
  outcome.stages.insert(outcome.stages.end(), simulate_outcomes.begin(), simulate_outcomes.end());

  // Fatigue of section A-A (issue 18): with [fatigue], from every passage's
  // section cycles; skipped (with a warning) when this run left out a load
  // case or speed of the spectrum.
  std::vector<PassageCyclesFile> cycle_files;
  for (const Job& job : jobs)
    cycle_files.push_back({job.options.load_case_id, job.options.speed_m_per_s, job.dir / SectionCyclesContract().file});
  const bool fatigue_ran = installation.fatigue.present && SpectrumSimulated(installation, jobs, ids, speeds, log);
  if (fatigue_ran) {
    run_stage(FatigueStage(), FatigueStageInputHash(installation, cycle_files),
              [&](const fs::path& dir) { RunFatigueStage(installation, cycle_files, dir, plotter, log); });
  } else {
    fs::remove_all(StageFolder(FatigueStage(), out));  // no stale damage table in the report or summary
  }

  const std::vector<SummaryRow> rows = WriteRunSummary(jobs, input_hashes, fatigue_ran, out);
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
