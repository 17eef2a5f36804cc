// The rubber stage's store of FE solutions (stages/rubber_fe_cache.h): a run
// that differs from a stored one only in the effective lengths takes the FE
// from the store and writes the tables a fresh solve writes, byte for byte;
// another input (friction) is solved again; a damaged entry is solved again.
#include "stages/rubber_fe_cache.h"

#include <gtest/gtest.h>

#include <filesystem>
#include <fstream>
#include <iterator>
#include <string>

#include "core/installation.h"
#include "stages/rubber_stage.h"
#include "stages/stage_inputs.h"

namespace simchair::rubber_fe_cache_test {
namespace {

namespace fs = std::filesystem;

RubberStageInputs CoarseInputs() {
  Installation inst = LoadInstallation(fs::path(SIMCHAIR_SOURCE_DIR) / "data/reference/saloberkopf-like.toml");
  for (RubberModelControls* m : {&inst.hold_down_ring.model, &inst.guide_ring.model}) {
    m->max_depth_fraction = 0.15;
    m->depth_increments = 3;
  }
  inst.hold_down_ring.model.element_size_m = inst.hold_down_ring.insert_thickness_m / 2.0;
  inst.hold_down_ring.model.contact_element_size_m = inst.hold_down_ring.insert_thickness_m / 4.0;
  inst.guide_ring.model.element_size_m = inst.guide_ring.cushion_thickness_m / 2.0;
  inst.guide_ring.model.contact_element_size_m = inst.guide_ring.cushion_thickness_m / 4.0;
  return RubberStageInputs::From(inst);
}

std::string Text(const fs::path& f) {
  std::ifstream in(f);
  EXPECT_TRUE(in.good()) << f;
  return {std::istreambuf_iterator<char>(in), std::istreambuf_iterator<char>()};
}

int Entries(const fs::path& cache) {
  int n = 0;
  for (const auto& e : fs::directory_iterator(cache)) n += e.is_directory() && e.path().filename().string()[0] != '.';
  return n;
}

// Both tables equal, except for the input hash (it names the inputs, lengths included).
void ExpectSameTables(const fs::path& a, const fs::path& b) {
  for (const char* f : {"hold_down_insert.csv", "guide_ring_cushion.csv"}) {
    auto body = [](std::string t) { return t.substr(t.find("# model:")); };
    EXPECT_EQ(body(Text(a / f)), body(Text(b / f))) << f;
  }
}

TEST(RubberFeCache, ALengthChangeTakesTheStoredSolutionAndWritesWhatAFreshSolveWrites) {
  const fs::path dir = fs::path(::testing::TempDir()) / "rubber_fe_cache";
  fs::remove_all(dir);
  const Log quiet(Log::Level::kQuiet);
  RubberStageInputs in = CoarseInputs();
  RunRubberStage(in, dir / "first", quiet, 2, nullptr, dir / "cache");
  ASSERT_EQ(Entries(dir / "cache"), 1);

  RubberStageInputs longer = in;
  longer.hold_down_ring.contact_length_m *= 2.0;
  longer.guide_ring.cushion_contact_length_m *= 1.5;
  RunRubberStage(longer, dir / "from_store", quiet, 2, nullptr, dir / "cache");
  EXPECT_EQ(Entries(dir / "cache"), 1) << "no second FE solution for a length";
  RunRubberStage(longer, dir / "fresh", quiet, 2);
  ExpectSameTables(dir / "from_store", dir / "fresh");
  EXPECT_EQ(Text(dir / "from_store" / "guide_ring_cushion_offset_2_001.vtu"),
            Text(dir / "fresh" / "guide_ring_cushion_offset_2_001.vtu"));
  // The length acts: the insert's table is not the first run's.
  EXPECT_NE(Text(dir / "first" / "hold_down_insert.csv"), Text(dir / "from_store" / "hold_down_insert.csv"));

  RubberStageInputs rougher = in;
  rougher.hold_down_ring.friction = 0.7;
  RunRubberStage(rougher, dir / "rougher", quiet, 2, nullptr, dir / "cache");
  EXPECT_EQ(Entries(dir / "cache"), 2) << "another FE problem, solved and stored";

  // A damaged entry (a curve file gone) is solved again, to the same tables.
  for (const auto& e : fs::directory_iterator(dir / "cache"))
    for (const auto& f : fs::directory_iterator(e.path()))
      if (f.path().extension() == ".csv") fs::remove(f.path());
  RunRubberStage(longer, dir / "after_damage", quiet, 2, nullptr, dir / "cache");
  ExpectSameTables(dir / "after_damage", dir / "fresh");
  // ... and the damaged entry replaced: the next run takes it from the store again.
  EXPECT_EQ(Entries(dir / "cache"), 2);
  int readable = 0;
  for (const auto& e : fs::directory_iterator(dir / "cache"))
    readable += std::filesystem::exists(e.path() / "guide_ring_cushion_offset_0.curve.csv");
  EXPECT_EQ(readable, 1) << "the entry solved again is complete (the other one, friction 0.7, stays damaged)";
  fs::remove_all(dir);
}

}  // namespace
}  // namespace simchair::rubber_fe_cache_test
