// The stage declarations' key syntax (stages/stage_descriptor.h) on a small
// installation file: a name another key gives, the load case run, a field of
// every element; a key contains its sub-keys and nothing that merely starts
// with its name. StageKeyMap (tests/pipeline) checks the real declarations
// key by key on the reference.
#include "stages/stage_descriptor.h"

#include <gtest/gtest.h>

#include <string>
#include <vector>

#include "core/installation.h"

namespace simchair::stage_descriptor_test {
namespace {

Installation WithSections() {
  Installation inst;
  inst.canonical_sections = {{"hold_down_ring.rubber", "\"soft\""},
                             {"rubbers.soft", "c10 = 1.0"},
                             {"rubbers.hard", "c10 = 2.0"},
                             {"load_cases[0]", "id = 3"},
                             {"load_cases[0].payload", "[]"},
                             {"load_cases[0].description", "\"empty\""},
                             {"load_cases[1]", "id = 7"},
                             {"load_cases[1].payload", "[1]"},
                             {"load_cases[1].description", "\"full\""},
                             {"grip.joint_c", "[0.1, 0.0, -0.22]"}};
  inst.load_cases.resize(2);
  inst.load_cases[0].id = 3;
  inst.load_cases[1].id = 7;
  return inst;
}

const StageDescriptor kStage{"probe", "1",
                             {"rubbers.{hold_down_ring.rubber}", "load_cases[id].payload", "load_cases[*].description",
                              "grip.joint_c"},
                             {}, {}, {}};

TEST(StageDescriptor, KeysAreMadeConcreteForTheInstallationAndTheRun) {
  StageInputs run;
  run.load_case_id = 7;
  EXPECT_EQ(DeclaredKeys(kStage, WithSections(), run),
            (std::vector<std::string>{"rubbers.soft", "load_cases[1].payload", "load_cases[0].description",
                                      "load_cases[1].description", "grip.joint_c"}));
}

TEST(StageDescriptor, AKeyContainsItsSubKeysOnly) {
  StageInputs run;
  run.load_case_id = 7;
  const Installation inst = WithSections();
  EXPECT_TRUE(StageReadsKey(kStage, inst, run, "grip.joint_c[0]"));
  EXPECT_TRUE(StageReadsKey(kStage, inst, run, "rubbers.soft.c10"));
  EXPECT_TRUE(StageReadsKey(kStage, inst, run, "load_cases[1].payload[0].seat"));
  EXPECT_FALSE(StageReadsKey(kStage, inst, run, "load_cases[0].payload[0].seat"));  // another load case
  EXPECT_FALSE(StageReadsKey(kStage, inst, run, "rubbers.hard.c10"));               // not the one named
  EXPECT_FALSE(StageReadsKey(kStage, inst, run, "grip.joint_cx"));                  // a name that only starts so
  EXPECT_FALSE(StageReadsKey(kStage, inst, run, "grip"));                            // the whole holds more
}

TEST(StageDescriptor, TheHashFollowsTheDeclaredTextAndTheUpstreamStages) {
  StageInputs run;
  run.load_case_id = 7;
  const Installation a = WithSections();
  const std::string base = DeclaredInputHash(kStage, a, run);
  Installation b = a;
  b.canonical_sections["rubbers.soft"] = "c10 = 1.5";
  EXPECT_NE(DeclaredInputHash(kStage, b, run), base);
  Installation c = a;
  c.canonical_sections["rubbers.hard"] = "c10 = 3.0";  // not read
  c.canonical_sections["load_cases[0].payload"] = "[2]";  // another load case's
  EXPECT_EQ(DeclaredInputHash(kStage, c, run), base);
  StageInputs other = run;
  other.options = "speed 2.8";
  EXPECT_NE(DeclaredInputHash(kStage, a, other), base);
  const StageDescriptor upstream{"upstream", "1", {"grip.joint_c"}, {}, {}, {}};
  const StageDescriptor downstream{"downstream", "1", {}, {}, {&upstream}, {}};
  Installation d = a;
  d.canonical_sections["grip.joint_c"] = "[0.2, 0.0, -0.22]";
  EXPECT_NE(DeclaredInputHash(downstream, d, {}), DeclaredInputHash(downstream, a, {}));
  EXPECT_TRUE(StageReadsKey(downstream, a, {}, "grip.joint_c[2]"));
}

}  // namespace
}  // namespace simchair::stage_descriptor_test
