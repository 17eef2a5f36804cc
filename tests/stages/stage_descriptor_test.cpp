// The stage declarations' key syntax (stages/stage_descriptor.h) on a small
// installation file: a name another key gives, the load case run, a field of
// every element; a key contains its sub-keys and nothing that merely starts
// with its name; the hash follows the stage's inputs value (inputs_text), not
// the file's text. StageKeyMap (tests/pipeline) checks the real declarations
// key by key on the reference.
#include "stages/stage_descriptor.h"

#include <gtest/gtest.h>

#include <stdexcept>
#include <string>
#include <utility>
#include <vector>

#include "core/canonical_text.h"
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

// A stage whose inputs value is the hanger pin's position.
StageDescriptor PinStage(const std::string& name, std::vector<const StageDescriptor*> upstream) {
  StageDescriptor stage{name, "1", {"grip.joint_c"}, {}, std::move(upstream), {}};
  stage.inputs_text = [](const Installation& inst, const StageInputs&) {
    return CanonicalText(inst.grip.p_AC_1, "grip.joint_c");
  };
  return stage;
}

TEST(StageDescriptor, TheHashFollowsTheInputsValueTheTablesTheOptionsAndTheUpstreamStages) {
  const StageDescriptor probe = PinStage("probe", {});
  Installation a = WithSections();
  a.grip.p_AC_1 = Eigen::Vector3d(0.1, 0.0, -0.22);
  const std::string base = DeclaredInputHash(probe, a, {});
  Installation b = a;
  b.grip.p_AC_1.z() = -0.23;
  EXPECT_NE(DeclaredInputHash(probe, b, {}), base);
  Installation c = a;
  c.grip.p_AS_1.z() = -0.05;  // not in its inputs
  c.canonical_sections["grip.joint_c"] = "[0.2, 0.0, -0.22]";  // the file's text is not what it hashes
  EXPECT_EQ(DeclaredInputHash(probe, c, {}), base);
  StageInputs other;
  other.options = "speed 2.8";
  EXPECT_NE(DeclaredInputHash(probe, a, other), base);
  StageInputs table;
  table.tables = {"no-such-table.csv"};
  EXPECT_NE(DeclaredInputHash(probe, a, table), base);
  const StageDescriptor downstream = PinStage("downstream", {&probe});
  EXPECT_NE(DeclaredInputHash(downstream, b, {}), DeclaredInputHash(downstream, a, {}));
  EXPECT_EQ(DeclaredInputHash(downstream, a, {}),
            InputHashOf(downstream, {base}, CanonicalText(a.grip.p_AC_1, "grip.joint_c"), {}));
  EXPECT_TRUE(StageReadsKey(downstream, a, {}, "grip.joint_c[2]"));
  const StageDescriptor undeclared{"undeclared", "1", {}, {}, {}, {}};
  EXPECT_THROW(DeclaredInputHash(undeclared, a, {}), std::logic_error);
}

}  // namespace
}  // namespace simchair::stage_descriptor_test
