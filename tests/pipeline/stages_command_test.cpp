// `simchair stages FILE [--key KEY]`: the stages' declarations as an
// engineer reads them, and the stages a key's change reruns -- the same
// answer StageKeyMap checks against the hashes.
#include <gmock/gmock.h>
#include <gtest/gtest.h>

#include <string>

#include "tests/pipeline/command_runner.h"

namespace simchair::stages_command_test {
namespace {

using ::testing::AllOf;
using ::testing::HasSubstr;
using testing::RunSimchair;

const std::string kReference = std::string(SIMCHAIR_SOURCE_DIR) + "/data/reference/saloberkopf-like.toml";

TEST(StagesCommand, ListsWhatEachStageReadsAndWrites) {
  const auto r = RunSimchair("stages " + kReference);
  ASSERT_EQ(r.exit_code, 0) << r.output;
  EXPECT_THAT(r.output, AllOf(HasSubstr("ring (`simchair ring`)\n  reads guide_ring.steel\n"),
                              HasSubstr("rubbers.{hold_down_ring.rubber}"), HasSubstr("rubbers.hold_down_rubber"),
                              HasSubstr("  after ring rubber"),
                              HasSubstr("  writes hold_down_ring.csv: phi_rad M_Nm depth_m force_N\n"),
                              HasSubstr("guide_ring.position_deg [absent: default]"),
                              HasSubstr("(for load case 1:"), HasSubstr("load_cases[0].payload")));
}

// Issue 25 item 6: the stages downstream of the one that reads the key were
// left out (guide_ring.steel.feet -> ring combine, while a run reruns ring,
// combine, every passage and fatigue).
TEST(StagesCommand, NamesEveryStageAKeyReruns) {
  const std::string downstream = "; the others rerun because a stage whose tables they read does)\n";
  auto r = RunSimchair("stages " + kReference + " --key hold_down_ring.insert_radius");
  EXPECT_EQ(r.exit_code, 0) << r.output;
  EXPECT_EQ(r.output, "hold_down_ring.insert_radius -> combine simulate fatigue\n  (read by combine simulate" +
                          downstream);
  r = RunSimchair("stages " + kReference + " --key 'guide_ring.steel.ring_section'");
  EXPECT_EQ(r.output, "guide_ring.steel.ring_section -> ring rubber combine simulate fatigue\n"
                      "  (read by ring rubber simulate" + downstream);
  r = RunSimchair("stages " + kReference + " --key guide_ring.steel.feet");
  EXPECT_EQ(r.output, "guide_ring.steel.feet -> ring combine simulate fatigue\n  (read by ring combine" + downstream);
  r = RunSimchair("stages " + kReference + " --key liner.swing_damping");
  EXPECT_EQ(r.output, "liner.swing_damping -> simulate fatigue\n  (read by simulate" + downstream);
  r = RunSimchair("stages " + kReference + " --key liner.pulltest");
  EXPECT_EQ(r.output, "liner.pulltest -> fit-liner simulate fatigue\n  (read by fit-liner" + downstream);
  // An optional key ("...loss_factor?" in simulate's declaration) is read too.
  r = RunSimchair("stages " + kReference + " --key rubbers.guide_ring_rubber.loss_factor");
  EXPECT_EQ(r.output, "rubbers.guide_ring_rubber.loss_factor -> simulate fatigue\n  (read by simulate" + downstream);
  r = RunSimchair("stages " + kReference + " --key 'load_cases[2].description'");
  EXPECT_EQ(r.output, "load_cases[2].description -> fatigue\n");
  r = RunSimchair("stages " + kReference + " --key rope.diameter");
  EXPECT_EQ(r.output, "rope.diameter: read by no stage\n");
  r = RunSimchair("stages " + kReference + " --key rope.speed");
  EXPECT_THAT(r.output, HasSubstr("chooses the passages `simchair run` draws"));
}

// Issue 25 item 6: an unknown key was answered "read by no stage", exit 0.
TEST(StagesCommand, AnUnknownKeyIsAnErrorNamingTheNearest) {
  auto r = RunSimchair("stages " + kReference + " --key guide_ring.steel.feat");
  EXPECT_EQ(r.exit_code, 2) << r.output;
  EXPECT_THAT(r.output, AllOf(HasSubstr("--key guide_ring.steel.feat: not a key of the file nor one a stage reads"),
                              HasSubstr("did you mean 'guide_ring.steel.feet'?")));
  // A key a stage reads that the file leaves at its default is known.
  r = RunSimchair("stages " + kReference + " --key guide_ring.position_deg");
  EXPECT_EQ(r.exit_code, 0) << r.output;
}

TEST(StagesCommand, AMissingFileIsAnError) {
  const auto r = RunSimchair("stages /no/such/file.toml");
  EXPECT_NE(r.exit_code, 0) << r.output;
  EXPECT_THAT(r.output, HasSubstr("/no/such/file.toml"));
}

}  // namespace
}  // namespace simchair::stages_command_test
