#include "pipeline/end_to_end_run.h"

#include <unistd.h>

#include <algorithm>
#include <atomic>
#include <chrono>
#include <cmath>
#include <cstdio>
#include <exception>
#include <functional>
#include <mutex>
#include <sstream>
#include <thread>

#include "characteristics/combine_stage.h"
#include "characteristics/fit_liner_stage.h"
#include "core/content_hash.h"
#include "core/error.h"
#include "dynamics/section_stress_history.h"
#include "dynamics/simulate_stage.h"
#include "fe/ring_stage.h"
#include "fe/rubber_stage.h"
#include "pipeline/fatigue_stage.h"
#include "pipeline/peak_summary.h"
#include "pipeline/report.h"
#include "pipeline/stage_stamp.h"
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
    fs::copy(cached, dir, fs::copy_options::recursive);
    log.Verbose("stage " + stage + ": reused from the shared cache " + cached.string());
    return {stage, true, 0.0};
  }
  const auto start = std::chrono::steady_clock::now();
  log.Progress(stage, "running");
  const fs::path temporary = dir.string() + ".tmp." + std::to_string(static_cast<long>(::getpid()));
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
    fs::copy(dir, cached, fs::copy_options::recursive, ec);
  }
  char line[160];
  std::snprintf(line, sizeof(line), "stage %s: ran in %.2f s", stage.c_str(), stamp.elapsed_s);
  log.Info(line);
  return {stage, false, stamp.elapsed_s};
}

}  // namespace

std::string SimulateRunName(int load_case_id, double speed_m_per_s) {
  char name[64];
  std::snprintf(name, sizeof(name), "lc%d_v%.2f", load_case_id, speed_m_per_s);
  return name;
}

RunOutcome RunEndToEnd(const Installation& installation, const RunOptions& options, const Log& log) {
  const auto start = std::chrono::steady_clock::now();
  const fs::path& out = options.out_dir;
  fs::create_directories(out);
  RunOutcome outcome;
  const StageContext context{options.force, options.stage_cache_dir, log};
  // One gnuplot for the ring, passage and report pictures of the run (a start
  // costs ~30 ms, a plot a few), started only if something is drawn. The
  // rubber, fit-liner and combine stages draw with a gnuplot of their own:
  // one start each, on a cold run only.
  GnuplotSession plotter(log, GnuplotSession::Start::kAtFirstPlot);

  outcome.stages.push_back(RunStage("ring", out / "ring", RingStageInputHash(installation), context,
                                    [&](const fs::path& dir) {
                                      RunRingStage(installation, dir, log, RingStageOptions{.plotter = &plotter});
                                    }));
  outcome.stages.push_back(RunStage("rubber", out / "rubber", RubberStageInputHash(installation), context,
                                    [&](const fs::path& dir) { RunRubberStage(installation, dir, log, options.jobs); }));
  outcome.stages.push_back(RunStage("fit-liner", out / "fit-liner", FitLinerStageInputHash(installation),
                                    context,
                                    [&](const fs::path& dir) { RunFitLinerStage(installation, dir, log); }));
  CombineInputs combine_inputs;
  combine_inputs.ring_k1 = out / "ring" / "guide_ring_k1.csv";
  combine_inputs.hold_down_insert = out / "rubber" / "hold_down_insert.csv";
  combine_inputs.guide_ring_cushion = out / "rubber" / "guide_ring_cushion.csv";
  outcome.stages.push_back(RunStage("combine", out / "combine", CombineStageInputHash(installation, combine_inputs),
                                    context, [&](const fs::path& dir) {
                                      RunCombineStage(installation, combine_inputs, dir, log);
                                    }));

  // Simulate: every load case at every speed, on `jobs` threads. Each run has
  // its own directory and stamp; results are gathered in job order, so the
  // summary does not depend on the thread count.
  std::vector<int> ids = options.load_case_ids;
  if (ids.empty())
    for (const LoadCase& lc : installation.load_cases) ids.push_back(lc.id);
  const std::vector<double> speeds =
      options.speeds_m_per_s.empty() ? installation.rope.speeds_m_per_s : options.speeds_m_per_s;
  struct Job {
    SimulateOptions options;
    fs::path dir;
    std::string name;
  };
  // Plots only where the report shows them: the speed closest to the nominal.
  double plotted_speed = speeds.front();
  for (const double v : speeds)
    if (std::abs(v - installation.rope.speed_m_per_s) < std::abs(plotted_speed - installation.rope.speed_m_per_s))
      plotted_speed = v;
  std::vector<Job> jobs;
  for (const int id : ids) {
    installation.FindLoadCase(id);  // InputError for an unknown id before anything runs
    for (const double v : speeds) {
      Job job;
      job.options.load_case_id = id;
      job.options.speed_m_per_s = v;
      job.options.write_plots = v == plotted_speed;
      job.options.plotter = &plotter;
      job.options.liner_table = out / "fit-liner" / "liner_moment.csv";
      job.options.hold_down_table = out / "combine" / "hold_down_ring.csv";
      job.options.guide_ring_table = out / "combine" / "guide_ring_effective.csv";
      job.name = SimulateRunName(id, v);
      job.dir = out / "simulate" / job.name;
      jobs.push_back(std::move(job));
    }
  }
  fs::create_directories(out / "simulate");
  std::vector<StageOutcome> simulate_outcomes(jobs.size());
  std::vector<std::exception_ptr> failures(jobs.size());
  std::atomic<std::size_t> next{0}, done{0};
  const unsigned cores = std::max(1u, std::thread::hardware_concurrency());
  const std::size_t threads =
      std::min<std::size_t>(jobs.size(), options.jobs > 0 ? static_cast<std::size_t>(options.jobs) : cores);
  auto worker = [&] {
    for (std::size_t i = next++; i < jobs.size(); i = next++) {
      try {
        const Job& job = jobs[i];
        simulate_outcomes[i] = RunStage("simulate/" + job.name, job.dir,
                                        SimulateStageInputHash(installation, job.options), context,
                                        [&](const fs::path& dir) { RunSimulateStage(installation, job.options, dir, log); });
      } catch (...) {
        failures[i] = std::current_exception();
      }
      log.Progress("simulate", std::to_string(++done) + "/" + std::to_string(jobs.size()) + " passages");
    }
  };
  std::vector<std::thread> pool;
  for (std::size_t t = 1; t < threads; ++t) pool.emplace_back(worker);
  worker();
  for (std::thread& t : pool) t.join();
  for (const std::exception_ptr& failure : failures)
    if (failure) std::rethrow_exception(failure);
  outcome.stages.insert(outcome.stages.end(), simulate_outcomes.begin(), simulate_outcomes.end());

  // Fatigue of section A-A (issue 18): with [fatigue], from every passage's
  // section cycles; skipped (with a warning) when this run left out a load
  // case or speed of the spectrum.
  std::vector<PassageCyclesFile> cycle_files;
  for (const Job& job : jobs)
    cycle_files.push_back({job.options.load_case_id, job.options.speed_m_per_s, job.dir / kSectionCyclesFile});
  bool fatigue_ran = installation.fatigue.present;
  for (const FatigueSpectrumEntry& e : installation.fatigue.spectrum) {
    const bool simulated = std::any_of(jobs.begin(), jobs.end(), [&](const Job& job) {
      return job.options.load_case_id == e.load_case_id && std::abs(job.options.speed_m_per_s - e.speed_m_per_s) <=
                                                                1e-9 * e.speed_m_per_s;
    });
    if (!simulated && fatigue_ran) {
      std::ostringstream message;
      message << installation.fatigue.where << ": stage skipped: the spectrum's load case " << e.load_case_id
              << " at " << e.speed_m_per_s << " m/s was not simulated in this run (speeds";
      for (const double v : speeds) message << ' ' << v;
      message << " m/s)";
      log.Warning(message.str());
      fatigue_ran = false;
    }
  }
  if (fatigue_ran) {
    outcome.stages.push_back(RunStage("fatigue", out / "fatigue", FatigueStageInputHash(installation, cycle_files),
                                      context, [&](const fs::path& dir) {
                                        RunFatigueStage(installation, cycle_files, dir, plotter, log);
                                      }));
  } else {
    fs::remove_all(out / "fatigue");  // no stale damage table in the report or summary
  }

  std::vector<SummaryRow> rows;
  ContentHash summary_hash;
  for (const Job& job : jobs) {
    rows.push_back(ReadSummaryRow(job.dir / "summary.json"));
    summary_hash.AddFile(job.dir / "summary.json");
  }
  if (fatigue_ran) summary_hash.AddFile(out / "fatigue" / "passage_damage.csv");
  outcome.summary_csv = out / "summary.csv";
  SpringTable summary = SummaryTable(rows, NewTableMetadata("simchair run", summary_hash.Hex()));
  if (fatigue_ran) AppendDamageColumn(out / "fatigue", &summary);
  WriteSpringTable(outcome.summary_csv, summary);
  if (options.write_report) outcome.report_html = WriteReport(installation, out, rows, plotter);

  const std::size_t reused = static_cast<std::size_t>(
      std::count_if(outcome.stages.begin(), outcome.stages.end(), [](const StageOutcome& s) { return s.reused; }));
  char line[200];
  std::snprintf(line, sizeof(line), "%zu of %zu stages reused, %zu rerun; %.2f s in all", reused,
                outcome.stages.size(), outcome.stages.size() - reused, SecondsSince(start));
  log.Info(reused == outcome.stages.size() ? std::string("nothing changed: every stage reused; ") + line : line);
  return outcome;
}

}  // namespace simchair
