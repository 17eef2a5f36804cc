#include "stages/stage_tasks.h"

#include <algorithm>
#include <cmath>
#include <sstream>

#include "stages/combine_stage.h"
#include "stages/fatigue_stage.h"
#include "stages/fit_liner_stage.h"
#include "stages/ring_stage.h"
#include "stages/rubber_stage.h"
#include "stages/simulate_stage.h"
#include "stages/stage_inputs.h"
#include "stages/table_contract.h"

namespace simchair {
namespace {

namespace fs = std::filesystem;

// The one task of a stage that runs once per run, into its folder.
std::vector<StageTask> OneTask(const StageDescriptor& stage, const StageRunContext& run, const std::string& hash,
                               std::function<void(const fs::path&)> write) {
  return {{stage.name, StageFolder(stage, run.run_dir), hash, hash, std::move(write)}};
}

// The speed of the run closest to rope.speed: the passages drawn for the report.
double PlottedSpeed(const Installation& installation, const std::vector<double>& speeds) {
  double plotted = speeds.front();
  for (const double v : speeds)
    if (std::abs(v - installation.rope.speed_m_per_s) < std::abs(plotted - installation.rope.speed_m_per_s))
      plotted = v;
  return plotted;
}

// The warning that the run left out the spectrum entry `e`, saying what left it out.
std::string SpectrumEntryNotRun(const Installation& installation, const FatigueSpectrumEntry& e,
                                const StageRunContext& run) {
  std::ostringstream message;
  message << installation.fatigue.where << ": stage skipped: the spectrum's load case " << e.load_case_id << " at "
          << e.speed_m_per_s << " m/s was not simulated in this run (";
  const std::vector<int>& ids = run.load_case_ids;
  if (std::find(ids.begin(), ids.end(), e.load_case_id) == ids.end()) {
    message << "load cases";
    for (const int id : ids) message << ' ' << id;
  } else {
    message << "speeds";
    for (const double v : run.speeds_m_per_s) message << ' ' << v;
    message << " m/s";
  }
  message << ")";
  return message.str();
}

}  // namespace

std::vector<StageTask> RingStageTasks(const Installation& installation, const StageRunContext& run) {
  const RingStageInputs inputs = RingStageInputs::From(installation);
  return OneTask(RingStage(), run, RingStageInputHash(inputs), [inputs, &run](const fs::path& dir) {
    RunRingStage(inputs, dir, *run.log, RingStageOptions{.plotter = run.plotter});
  });
}

std::vector<StageTask> RubberStageTasks(const Installation& installation, const StageRunContext& run) {
  const RubberStageInputs inputs = RubberStageInputs::From(installation);
  return OneTask(RubberStage(), run, RubberStageInputHash(inputs),
                 [inputs, &run](const fs::path& dir) {
                   const fs::path fe_cache = run.stage_cache_dir.empty() ? fs::path() : run.stage_cache_dir / "rubber-fe";
                   RunRubberStage(inputs, dir, *run.log, run.jobs, run.cancel, fe_cache);
                 });
}

std::vector<StageTask> FitLinerStageTasks(const Installation& installation, const StageRunContext& run) {
  const FitLinerStageInputs inputs = FitLinerStageInputs::From(installation);
  const FitLinerOptions options{.allow_far_tension_extrapolation = run.allow_tension_extrapolation};
  return OneTask(FitLinerStage(), run, FitLinerStageInputHash(inputs), [inputs, options, &run](const fs::path& dir) {
    RunFitLinerStage(inputs, dir, *run.log, options);
  });
}

std::vector<StageTask> CombineStageTasks(const Installation& installation, const StageRunContext& run) {
  CombineInputs tables;
  tables.ring_k1 = GuideRingK1Contract().InRun(run.run_dir);
  tables.hold_down_insert = HoldDownInsertContract().InRun(run.run_dir);
  tables.guide_ring_cushion = GuideRingCushionContract().InRun(run.run_dir);
  const CombineStageInputs inputs = CombineStageInputs::From(installation);
  const CombineUpstream upstream = CombineUpstream::From(installation);
  return OneTask(CombineStage(), run, CombineStageInputHash(inputs, upstream, tables),
                 [inputs, upstream, tables, &run](const fs::path& dir) {
                   RunCombineStage(inputs, upstream, tables, dir, *run.log);
                 });
}

std::vector<StageTask> SimulateStageTasks(const Installation& installation, const StageRunContext& run) {
  const double plotted_speed = PlottedSpeed(installation, run.speeds_m_per_s);
  const SimulateUpstream upstream = SimulateUpstream::From(installation);
  std::vector<StageTask> tasks;
  for (const int id : run.load_case_ids) {
    const SimulateStageInputs inputs = SimulateStageInputs::From(installation, id);
    for (const double v : run.speeds_m_per_s) {
      SimulateOptions options;
      options.load_case_id = id;
      options.speed_m_per_s = v;
      options.write_plots = v == plotted_speed;
      options.full_timeseries = run.full_timeseries;
      options.timeseries_format = run.timeseries_format;
      options.plotter = run.plotter;
      options.cancel = run.cancel;
      options.liner_table = LinerMomentContract().InRun(run.run_dir);
      options.hold_down_table = HoldDownRingContract().InRun(run.run_dir);
      options.guide_ring_table = GuideRingEffectiveOffsetsContract().InRun(run.run_dir);
      const std::string name = SimulateRunName(id, v);
      const std::string hash = SimulateStageInputHash(inputs, options);
      tasks.push_back({SimulateStage().name + "/" + name, StageFolder(SimulateStage(), run.run_dir) / name, hash,
                       SimulateStageKey(hash, options.timeseries_format),
                       [inputs, upstream, options, &run](const fs::path& dir) {
                         RunSimulateStage(inputs, upstream, options, dir, *run.log);
                       }});
    }
  }
  return tasks;
}

std::vector<StageTask> FatigueStageTasks(const Installation& installation, const StageRunContext& run) {
  if (!installation.fatigue.present) return {};
  for (const FatigueSpectrumEntry& e : installation.fatigue.spectrum) {
    const bool simulated =
        std::find(run.load_case_ids.begin(), run.load_case_ids.end(), e.load_case_id) != run.load_case_ids.end() &&
        std::any_of(run.speeds_m_per_s.begin(), run.speeds_m_per_s.end(),
                    [&](double v) { return SameSpeed(v, e.speed_m_per_s); });
    if (!simulated) {
      run.log->Warning(SpectrumEntryNotRun(installation, e, run));
      return {};
    }
  }
  std::vector<PassageCyclesFile> cycles;
  for (const int id : run.load_case_ids)
    for (const double v : run.speeds_m_per_s)
      cycles.push_back({id, v, StageFolder(SimulateStage(), run.run_dir) / SimulateRunName(id, v) /
                                   SectionCyclesContract().file});
  const FatigueStageInputs inputs = FatigueStageInputs::From(installation);
  return OneTask(FatigueStage(), run, FatigueStageInputHash(inputs, cycles), [inputs, cycles, &run](const fs::path& dir) {
    RunFatigueStage(inputs, cycles, dir, *run.plotter, *run.log);
  });
}

}  // namespace simchair
