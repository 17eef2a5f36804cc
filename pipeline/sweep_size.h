// How big a sweep is, said before it starts (issue 25 item 9: a 10^6-point
// grid started silently, `--slurm` still checking points after 60 s): its
// points, each point's passages, how many distinct runs of each stage the
// grid needs (the shared cache computes each once: a stage reruns only for
// the grid keys that reach it, stages/all_stages.h StagesRerunByKey), and an
// estimate of the time from the stage costs measured on the reference.
#pragma once

#include <cstddef>
#include <string>
#include <utility>
#include <vector>

#include "core/installation.h"
#include "pipeline/design_sweep.h"

namespace simchair {

// More points than this are refused unless --allow-large-grid.
inline constexpr std::size_t kMaxSweepPointsUnforced = 10000;

struct SweepSize {
  std::size_t points = 0;
  std::size_t shard_points = 0;          // of them, the shard's
  std::size_t passages_per_point = 0;    // load cases x speeds of a point
  std::vector<std::pair<std::string, std::size_t>> stage_runs;  // distinct runs over the whole grid, run order
  double estimate_s = 0.0;               // the shard's, on one core

  // "sweep: 12 points (this shard 6), 2 passages each; distinct stage runs ...".
  std::string Describe() const;
};

SweepSize SizeOfSweep(const Installation& base, const SweepGrid& grid, const ShardSpec& shard);

// InputError when the grid has more than kMaxSweepPointsUnforced points and
// `allow_large` is not set, naming the count, the keys' value counts and the flag.
void CheckSweepSize(const SweepGrid& grid, bool allow_large);

}  // namespace simchair
