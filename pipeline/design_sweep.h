// Design sweeps: `simchair sweep FILE --grid GRID.toml --out DIR [--shard K/N]`
// runs the whole chain for every point of a grid of installation-key values
// (e.g. feet x cushion c10 x speed). Points are independent; shard K of N takes
// points i with i mod N = K - 1, so a Slurm job array or GNU parallel can run
// the shards anywhere, and `simchair sweep-merge DIR` joins the shard tables.
//
// GRID.toml:
//   [grid]                                  # dotted key = list of numbers
//   "guide_ring.steel.feet" = [12, 16]
//   "rubbers.guide_ring_rubber.c10" = [0.3e6, 0.4e6]
//   "rope.speeds" = [2.2, 2.6]              # an array key takes one value per point
//   [run]                                   # optional
//   load_cases = [6]
#pragma once

#include <atomic>
#include <filesystem>
#include <string>
#include <vector>

#include "core/log.h"

namespace simchair {

struct SweepGrid {
  std::filesystem::path file;                  // the grid file, for messages (empty: built in code)
  std::vector<std::string> keys;               // dotted installation keys
  std::vector<std::vector<double>> values;     // per key
  std::vector<int> load_case_ids;              // empty: all
  std::size_t PointCount() const;
  std::vector<double> Point(std::size_t index) const;  // last key varies fastest
};

SweepGrid LoadSweepGrid(const std::filesystem::path& grid_file);  // InputError naming file and key

struct ShardSpec {
  int index = 1;  // 1-based
  int count = 1;
};
ShardSpec ParseShard(const std::string& text);  // "K/N"

// The installation text of one grid point: the base file with the keys set
// (created where the table exists but the key does not) and its relative
// paths made absolute, so the variant can live in another directory.
std::string SweepPointInstallation(const std::filesystem::path& base_file, const SweepGrid& grid,
                                   std::size_t point_index);

// InputError unless every point of the grid makes a valid installation (what
// RunSweep checks of its shard's points before it runs any).
void CheckSweepGrid(const std::filesystem::path& base_file, const SweepGrid& grid);

// Runs this shard's points; writes DIR/shard-K-of-N.csv (or DIR/sweep.csv when
// N = 1). Stage results are shared between points through DIR/cache.
// `cancel`: another thread's request to stop (Ctrl-C from Python), as
// RunOptions::cancel, checked before each point as well.
std::filesystem::path RunSweep(const std::filesystem::path& base_file, const SweepGrid& grid, const ShardSpec& shard,
                               const std::filesystem::path& out_dir, int jobs, const Log& log,
                               const std::atomic<bool>* cancel = nullptr);

// Joins DIR/shard-*-of-N.csv into DIR/sweep.csv; InputError naming a missing shard.
std::filesystem::path MergeSweepShards(const std::filesystem::path& out_dir);

}  // namespace simchair
