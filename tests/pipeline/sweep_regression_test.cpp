// Design sweeps: the merge of --shard 1/3 .. 3/3 equals the unsharded sweep,
// and the grid's values reach the installation of each point.
#include <gmock/gmock.h>
#include <gtest/gtest.h>

#include <filesystem>
#include <fstream>
#include <unistd.h>

#include <string>
#include <vector>

#include "core/spring_table.h"
#include "tests/pipeline/coarse_installation.h"
#include "tests/pipeline/command_runner.h"

namespace simchair {
namespace {

namespace fs = std::filesystem;
using testing::RunSimchair;

TEST(Sweep, MergedShardsEqualTheUnshardedSweep) {
  const fs::path root = fs::temp_directory_path() / ("simchair_sweep_" + std::to_string(::getpid()));
  fs::remove_all(root);
  const fs::path file = testing::WriteCoarseInstallation(root / "design");
  const fs::path grid = root / "grid.toml";
  std::ofstream(grid) << "[grid]\n\"guide_ring.steel.feet\" = [12, 16]\n\"rope.speeds\" = [2.2, 2.6]\n"
                         "[run]\nload_cases = [6]\n";
  const auto whole = RunSimchair("--quiet sweep " + file.string() + " --grid " + grid.string() + " --out " +
                                 (root / "whole").string());
  ASSERT_EQ(whole.exit_code, 0) << whole.output;
  for (int k = 1; k <= 3; ++k) {
    const auto shard = RunSimchair("--quiet sweep " + file.string() + " --grid " + grid.string() + " --out " +
                                   (root / "sharded").string() + " --shard " + std::to_string(k) + "/3");
    ASSERT_EQ(shard.exit_code, 0) << shard.output;
  }
  const auto merge = RunSimchair("sweep-merge " + (root / "sharded").string());
  ASSERT_EQ(merge.exit_code, 0) << merge.output;

  TableReadOptions options;
  options.layout = TableLayout::kFree;
  options.required_columns = {"point_index", "guide_ring.steel.feet", "rope.speeds", "MC_y_Nm"};
  const SpringTable a = ReadSpringTable(root / "whole" / "sweep.csv", options);
  const SpringTable b = ReadSpringTable(root / "sharded" / "sweep.csv", options);
  EXPECT_EQ(a.columns, b.columns);
  ASSERT_EQ(a.values.rows(), 4);  // 2 feet x 2 speeds, one load case
  EXPECT_EQ(a.values, b.values);  // bit-identical: every point is deterministic
  // The grid values reached the points: the speed column equals the run's speed.
  EXPECT_EQ(a.Column("rope.speeds"), a.Column("speed_m_per_s"));
  EXPECT_EQ(a.Column("guide_ring.steel.feet"), (Eigen::VectorXd(4) << 12, 12, 16, 16).finished());
  // Issue 25 item 9: every point copied the rubber stage (20 points: 187 MB).
  // The four points and the cache share one file, as hard links.
  const auto rubber = [&](const std::string& point) {
    return root / "whole" / "points" / point / "run" / "rubber" / "hold_down_insert.csv";
  };
  EXPECT_TRUE(fs::equivalent(rubber("point-0"), rubber("point-3")));
  EXPECT_EQ(fs::hard_link_count(rubber("point-0")), 5u);
  // A missing shard is named.
  fs::remove(root / "sharded" / "shard-2-of-3.csv");
  const auto incomplete = RunSimchair("sweep-merge " + (root / "sharded").string());
  EXPECT_NE(incomplete.exit_code, 0);
  EXPECT_THAT(incomplete.output, ::testing::HasSubstr("shard 2 of 3 is missing"));
  fs::remove_all(root);
}

// Issue 25 item 2: shard 1/2 of one design and 2/2 of another (same grid,
// same --out) merged with exit 0. Now sweep-merge refuses, naming both base
// installations, whichever shard was written first; a shard of another grid
// likewise. Each shard on two threads.
TEST(Sweep, ShardsOfTwoDesignsOrTwoGridsAreNotMerged) {
  const fs::path root = fs::temp_directory_path() / ("simchair_sweep_mix_" + std::to_string(::getpid()));
  fs::remove_all(root);
  const fs::path a = testing::WriteCoarseInstallation(root / "a");
  const fs::path b = testing::WriteCoarseInstallation(root / "b", {{"swing_damping = 1.5e3", "swing_damping = 2.5e3"}});
  const fs::path grid = root / "grid.toml", other_grid = root / "other-grid.toml";
  std::ofstream(grid) << "[grid]\n\"rope.speeds\" = [2.2, 2.6]\n[run]\nload_cases = [6]\n";
  std::ofstream(other_grid) << "[grid]\n\"rope.speeds\" = [2.2, 2.8]\n[run]\nload_cases = [6]\n";
  auto shard = [&](const fs::path& file, const fs::path& grid_file, const fs::path& out, const char* k) {
    const auto r = RunSimchair("--quiet sweep " + file.string() + " --grid " + grid_file.string() + " --out " +
                               out.string() + " --shard " + k + " --jobs 2");
    ASSERT_EQ(r.exit_code, 0) << r.output;
  };
  auto expect_refused = [&](const fs::path& out, const std::vector<std::string>& named) {
    const auto merge = RunSimchair("sweep-merge " + out.string());
    EXPECT_EQ(merge.exit_code, 2) << merge.output;
    EXPECT_THAT(merge.output, ::testing::HasSubstr("shards of two sweeps"));
    for (const std::string& n : named) EXPECT_THAT(merge.output, ::testing::HasSubstr(n));
    EXPECT_FALSE(fs::exists(out / "sweep.csv")) << merge.output;
  };
  shard(a, grid, root / "ab", "1/2");
  shard(b, grid, root / "ab", "2/2");
  expect_refused(root / "ab", {a.string(), b.string(), "different base installations"});
  shard(b, grid, root / "ba", "2/2");
  shard(a, grid, root / "ba", "1/2");
  expect_refused(root / "ba", {a.string(), b.string(), "different base installations"});
  shard(a, grid, root / "grids", "2/2");
  shard(a, other_grid, root / "grids", "1/2");
  expect_refused(root / "grids", {grid.string(), other_grid.string(), "different grids"});
  // One design, one grid: merged.
  shard(a, grid, root / "grids", "1/2");
  const auto merge = RunSimchair("sweep-merge " + (root / "grids").string());
  EXPECT_EQ(merge.exit_code, 0) << merge.output;
  fs::remove_all(root);
}

}  // namespace
}  // namespace simchair
