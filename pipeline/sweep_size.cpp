#include "pipeline/sweep_size.h"

#include <algorithm>
#include <cmath>
#include <cstdio>
#include <map>
#include <sstream>

#include "core/error.h"
#include "stages/all_stages.h"

namespace simchair {
namespace {

// One run of each stage on the reference, CPU time (docs/performance*.md):
// ring 0.04 s, rubber 7 s (the frictional contact solves; 4.5 s wall on 2
// cores, session 13; it was 15 s), fit-liner 0.13 s, combine 0.24 s, a passage 0.025 s (30 in
// 0.7 s), fatigue ~0.1 s. An estimate, not a promise: finer models cost more.
double StageCost_s(const StageDescriptor& stage) {
  static const std::map<const StageDescriptor*, double> cost = {
      {&RingStage(), 0.04},    {&RubberStage(), 7.0},  {&FitLinerStage(), 0.13},
      {&CombineStage(), 0.24}, {&SimulateStage(), 0.025}, {&FatigueStage(), 0.1}};
  const auto it = cost.find(&stage);
  return it == cost.end() ? 1.0 : it->second;
}

}  // namespace

SweepSize SizeOfSweep(const Installation& base, const SweepGrid& grid, const ShardSpec& shard) {
  SweepSize size;
  size.points = grid.PointCount();
  size.shard_points = size.points / static_cast<std::size_t>(shard.count) +
                      (static_cast<std::size_t>(shard.index - 1) < size.points % static_cast<std::size_t>(shard.count));
  const bool grid_sets_speeds = std::find(grid.keys.begin(), grid.keys.end(), "rope.speeds") != grid.keys.end();
  size.passages_per_point = (grid.load_case_ids.empty() ? base.load_cases.size() : grid.load_case_ids.size()) *
                            (grid_sets_speeds ? 1 : base.rope.speeds_m_per_s.size());
  // A stage's distinct runs: the product of the value counts of the grid keys
  // that rerun it (rope.speeds chooses the passages: simulate and fatigue).
  std::map<std::string, std::size_t> runs;
  for (const StageDescriptor* stage : AllStages()) runs[stage->name] = 1;
  for (std::size_t k = 0; k < grid.keys.size(); ++k) {
    std::vector<std::string> rerun;
    if (grid.keys[k] == "rope.speeds") rerun = {SimulateStage().name, FatigueStage().name};
    else
      for (const StageDescriptor* stage : StagesRerunByKey(base, grid.keys[k])) rerun.push_back(stage->name);
    for (const std::string& name : rerun) runs[name] = std::min(size.points, runs[name] * grid.values[k].size());
  }
  const double share = static_cast<double>(size.shard_points) / static_cast<double>(std::max<std::size_t>(size.points, 1));
  for (const StageDescriptor* stage : AllStages()) {
    const std::size_t n = runs[stage->name];
    size.stage_runs.emplace_back(stage->name, n);
    const double per_run = StageCost_s(*stage) * (RunsPerLoadCase(*stage) ? size.passages_per_point : 1.0);
    // The shard's part: every distinct run at most once per shard, at least its share.
    size.estimate_s += per_run * std::min(static_cast<double>(size.shard_points),
                                          std::max(1.0, std::ceil(share * static_cast<double>(n))));
  }
  return size;
}

std::string SweepSize::Describe() const {
  std::ostringstream out;
  out << "sweep: " << points << " points";
  if (shard_points != points) out << " (this shard " << shard_points << ")";
  out << ", " << passages_per_point << " passages each; distinct stage runs over the grid:";
  for (const auto& [stage, n] : stage_runs) out << " " << stage << " " << n;
  char estimate[96];
  std::snprintf(estimate, sizeof estimate, "; estimate %.3g s on one core (the reference's stage costs)", estimate_s);
  out << estimate;
  return out.str();
}

void CheckSweepSize(const SweepGrid& grid, bool allow_large) {
  const std::size_t points = grid.PointCount();
  if (allow_large || points <= kMaxSweepPointsUnforced) return;
  std::ostringstream message;
  message << (grid.file.empty() ? std::string("grid") : grid.file.string()) << ": " << points << " points (";
  for (std::size_t k = 0; k < grid.keys.size(); ++k)
    message << (k ? " x " : "") << grid.values[k].size() << " " << grid.keys[k];
  message << "), more than the " << kMaxSweepPointsUnforced
          << " a sweep runs without --allow-large-grid; expected a coarser grid, or the flag to run it anyway";
  throw InputError(message.str());
}

}  // namespace simchair
