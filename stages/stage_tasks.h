// What `simchair run` runs of each stage (its declaration's `tasks`,
// stages/stage_descriptor.h): for one installation and one run, the stage's
// tasks -- a folder of the run directory each, the hash it is kept under and
// what writes it. The plumbing (pipeline/end_to_end_run.cpp) iterates
// AllStages(), asks each for its tasks when the stages before it have run
// (a stage's hash includes its upstream tables' contents), reuses a task
// whose folder holds its hash and runs the others, a stage's tasks side by
// side; it knows no stage by name.
#pragma once

#include <algorithm>
#include <atomic>
#include <cmath>
#include <filesystem>
#include <functional>
#include <string>
#include <vector>

#include "core/gnuplot.h"
#include "core/installation.h"
#include "core/log.h"
#include "stages/stage_descriptor.h"
#include "stages/timeseries_file.h"

namespace simchair {

struct StageTask {
  std::string name;             // "rubber", "simulate/lc6_v2.60": in the log and the folder's stage.json
  std::filesystem::path dir;    // its folder in the run
  std::string input_hash;       // the input_hash its tables carry
  std::string key;              // what its stage.json must hold to be reused: the hash (with the
                                // time-series format where that is not csv)
  std::function<void(const std::filesystem::path& dir)> write;  // its files, into a fresh directory
};

// What a run gives every stage besides the installation.
struct StageRunContext {
  std::filesystem::path run_dir;        // the tables of the stages before are at their contracts' InRun(run_dir)
  std::vector<int> load_case_ids;       // the passages: every load case at every speed, in that order
  std::vector<double> speeds_m_per_s;
  bool full_timeseries = false;         // simulate: every sample in timeseries.csv
  TimeseriesFormat timeseries_format = TimeseriesFormat::kCsv;
  bool allow_tension_extrapolation = false;  // fit-liner: fit far outside the pull test's tensions
  int jobs = 0;                         // threads of a stage's own (the rubber models); 0: one per core
  GnuplotSession* plotter = nullptr;    // the run's gnuplot for the ring's, passages' and fatigue's pictures
  const Log* log = nullptr;
  // Another thread's request to stop (Ctrl-C from Python, issue 31): the
  // rubber models stop before their next increment, a passage at its next
  // step, the run before its next task (core/error.h Cancelled). Not in any
  // hash: it changes no number, a stopped task writes nothing.
  const std::atomic<bool>* cancel = nullptr;
  // A sweep's or study's store of stage results (CACHE/<stage>/<hash>/), or
  // empty; the rubber stage keeps its FE solutions in CACHE/rubber-fe/
  // (stages/rubber_fe_cache.h). Not in any hash: it changes no number.
  std::filesystem::path stage_cache_dir;
};

// The stages' tasks, as their declarations hold them.
std::vector<StageTask> RingStageTasks(const Installation& installation, const StageRunContext& run);
std::vector<StageTask> RubberStageTasks(const Installation& installation, const StageRunContext& run);
std::vector<StageTask> FitLinerStageTasks(const Installation& installation, const StageRunContext& run);
std::vector<StageTask> CombineStageTasks(const Installation& installation, const StageRunContext& run);
// One per passage, in the context's order; plots only at the speed closest
// to rope.speed (where the report shows them).
std::vector<StageTask> SimulateStageTasks(const Installation& installation, const StageRunContext& run);
// None without [fatigue], or (with a warning naming the first one missing)
// when the run left out a load case or speed of the spectrum.
std::vector<StageTask> FatigueStageTasks(const Installation& installation, const StageRunContext& run);

// Two rope speeds (m/s) the same run's: equal to 1e-9 relative (a speed read
// back from a table, or from rope.speeds, has its round-off).
inline bool SameSpeed(double a_m_per_s, double b_m_per_s) {
  return std::abs(a_m_per_s - b_m_per_s) <= 1e-9 * std::max(std::abs(a_m_per_s), std::abs(b_m_per_s));
}

// `stage` with its tasks.
inline StageDescriptor WithTasks(StageDescriptor stage,
                                 std::vector<StageTask> (*tasks)(const Installation&, const StageRunContext&)) {
  stage.tasks = tasks;
  return stage;
}

}  // namespace simchair
