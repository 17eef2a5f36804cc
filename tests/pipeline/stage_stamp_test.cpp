// Stage stamps decide reuse: same hash and version with every file present.
#include "stages/stage_stamp.h"

#include <gtest/gtest.h>

#include <filesystem>
#include <fstream>
#include <unistd.h>

#include "pipeline/design_sweep.h"
#include "core/error.h"
#include "simchair/version.h"

namespace simchair::stage_stamp_test {
namespace {

namespace fs = std::filesystem;

TEST(StageStamp, CurrentOnlyWithSameHashVersionAndFiles) {
  const fs::path dir = fs::temp_directory_path() / ("simchair_stamp_" + std::to_string(::getpid()));
  fs::remove_all(dir);
  fs::create_directories(dir / "sub");
  std::ofstream(dir / "a.csv") << "x";
  std::ofstream(dir / "sub" / "b.vtu") << "y";
  EXPECT_FALSE(StageIsCurrent(dir, "abc"));  // no stamp yet
  WriteStageStamp(dir, {"ring", "abc", kVersion, FilesIn(dir), 0.1});
  EXPECT_EQ(FilesIn(dir), (std::vector<std::string>{"a.csv", "sub/b.vtu"}));
  EXPECT_TRUE(StageIsCurrent(dir, "abc"));
  EXPECT_FALSE(StageIsCurrent(dir, "abd"));
  fs::remove(dir / "sub" / "b.vtu");
  EXPECT_FALSE(StageIsCurrent(dir, "abc"));
  WriteStageStamp(dir, {"ring", "abc", "0.0.0-other", FilesIn(dir), 0.1});
  EXPECT_FALSE(StageIsCurrent(dir, "abc"));
  std::ofstream(dir / kStageStampFile) << "{ not json";
  EXPECT_FALSE(StageIsCurrent(dir, "abc"));  // damaged stamp: rerun, no crash
  fs::remove_all(dir);
}

TEST(SweepGrid, PointsAndShards) {
  SweepGrid grid;
  grid.keys = {"a", "b"};
  grid.values = {{1, 2}, {10, 20, 30}};
  EXPECT_EQ(grid.PointCount(), 6u);
  EXPECT_EQ(grid.Point(0), (std::vector<double>{1, 10}));
  EXPECT_EQ(grid.Point(2), (std::vector<double>{1, 30}));
  EXPECT_EQ(grid.Point(5), (std::vector<double>{2, 30}));
  EXPECT_EQ(ParseShard("2/8").index, 2);
  EXPECT_EQ(ParseShard("2/8").count, 8);
  EXPECT_THROW(ParseShard("9/8"), InputError);
  EXPECT_THROW(ParseShard("0/8"), InputError);
  EXPECT_THROW(ParseShard("x"), InputError);
}

}  // namespace
}  // namespace simchair::stage_stamp_test
