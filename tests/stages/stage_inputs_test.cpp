// Every field of every stage's inputs value (stages/stage_inputs.h), the
// simulate stage's options included, moves that stage's input hash (issue 28):
// the field lists (core/parameter_fields.h) drive it, so a field added to a
// value and its list is checked at once, and one missing from a list is what
// the key-map test (tests/pipeline/stage_key_map_test.cpp) finds, as a key of
// the file whose change reruns no stage. Each field is changed to another
// value of its type (a double x 1.1 + 1e-3, an integer + 1, a flag flipped, a
// string appended to, an enum to its other value, an absent optional given, a
// path to a file of other contents, a list one element longer); the other
// stages' hashes, from the same unchanged installation, stay what they were.
#include <gtest/gtest.h>

#include <filesystem>
#include <fstream>
#include <functional>
#include <map>
#include <string>
#include <type_traits>
#include <unistd.h>

#include "core/canonical_text.h"
#include "core/installation.h"
#include "stages/combine_stage.h"
#include "stages/fatigue_stage.h"
#include "stages/fit_liner_stage.h"
#include "stages/ring_stage.h"
#include "stages/rubber_stage.h"
#include "stages/simulate_stage.h"
#include "stages/stage_inputs.h"

namespace simchair::stage_inputs_test {
namespace {

namespace fs = std::filesystem;

// Changes the `target`-th leaf or list of `value` (counting in ForEachLeaf's
// order) to another valid value of its type; returns the key changed, "" when
// there are fewer targets.
template <class T>
std::string ChangeTarget(T& value, int target, const fs::path& scratch) {
  int n = 0;
  std::string changed;
  auto leaf = [&](const std::string& key, auto& v) {
    if (n++ != target) return;
    changed = key;
    using L = std::remove_cvref_t<decltype(v)>;
    auto change = [&](auto& x) {
      using X = std::remove_cvref_t<decltype(x)>;
      if constexpr (std::is_same_v<X, double>) x = x * 1.1 + 1e-3;
      else if constexpr (std::is_same_v<X, bool>) x = !x;
      else if constexpr (std::is_same_v<X, int>) x += 1;
      else if constexpr (std::is_same_v<X, std::string>) x += " (changed)";
      else if constexpr (std::is_enum_v<X>) x = static_cast<X>(static_cast<int>(x) == 0 ? 1 : 0);
      else if constexpr (std::is_same_v<X, fs::path>) {
        x = scratch / ("other_" + std::to_string(target));
        std::ofstream(x) << "other contents " << target << "\n";
      } else static_assert(sizeof(X) == 0, "a leaf type ChangeTarget cannot change");
    };
    if constexpr (requires { v.has_value(); }) {
      if (!v) v.emplace();
      change(*v);
    } else {
      change(v);
    }
    (void)sizeof(L);
  };
  auto sequence = [&](const std::string& key, auto& vector) {
    if (n++ != target) return;
    changed = key + "#";
    vector.emplace_back();
  };
  ForEachLeaf(value, "", leaf, sequence);
  return changed;
}

// Each field of `base` changed in turn: `hash` of the changed value differs
// from that of `base`. Returns the number of fields changed.
template <class T>
int ExpectEveryFieldMovesTheHash(const std::string& stage, const T& base,
                                 const std::function<std::string(const T&)>& hash, const fs::path& scratch) {
  const std::string base_hash = hash(base);
  int target = 0;
  for (;; ++target) {
    T changed = base;
    const std::string key = ChangeTarget(changed, target, scratch);
    if (key.empty()) break;
    EXPECT_NE(hash(changed), base_hash) << stage << ": changing " << key << " leaves its input hash as it was";
  }
  return target;
}

fs::path Scratch() {
  const fs::path dir = fs::temp_directory_path() / ("simchair_stage_inputs_test_" + std::to_string(::getpid()));
  fs::create_directories(dir);
  return dir;
}

const Installation& Reference() {
  static const Installation installation = LoadInstallation(SIMCHAIR_SOURCE_DIR "/data/reference/saloberkopf-like.toml");
  return installation;
}

SimulateOptions SimulateRun(const Installation& inst) {
  const fs::path tables = fs::path(SIMCHAIR_SOURCE_DIR) / "tests/dynamics/reference_tables";
  SimulateOptions o;
  o.load_case_id = inst.load_cases.front().id;
  o.speed_m_per_s = inst.rope.speed_m_per_s;
  o.liner_table = tables / "liner_moment.csv";
  o.hold_down_table = tables / "hold_down_ring.csv";
  o.guide_ring_table = tables / "guide_ring_effective_offsets.csv";
  return o;
}

// The hashes of every stage of the reference, as `simchair run` makes them.
std::map<std::string, std::string> ReferenceHashes() {
  const Installation& inst = Reference();
  return {{"ring", RingStageInputHash(inst)},
          {"rubber", RubberStageInputHash(inst)},
          {"fit-liner", FitLinerStageInputHash(inst)},
          {"combine", CombineStageInputHash(inst, CombineInputs::InDirectory("no-such-dir"))},
          {"simulate", SimulateStageInputHash(inst, SimulateRun(inst))},
          {"fatigue", FatigueStageInputHash(inst, {})}};
}

// The stage's hash from its inputs value (and run), as DeclaredInputHash makes it from the installation.
template <class T>
std::function<std::string(const T&)> HashFromInputs(const StageDescriptor& stage, const StageInputs& run) {
  return [&stage, run](const T& inputs) {
    std::vector<std::string> upstream;
    for (const StageDescriptor* up : stage.upstream) upstream.push_back(DeclaredInputHash(*up, Reference(), {}));
    return InputHashOf(stage, upstream, CanonicalText(inputs), run);
  };
}

TEST(StageInputs, EveryFieldOfEveryStagesInputsMovesItsHashAndNoOtherStages) {
  const Installation& inst = Reference();
  const fs::path scratch = Scratch();
  const std::map<std::string, std::string> before = ReferenceHashes();
  StageInputs combine_run;
  const CombineInputs tables = CombineInputs::InDirectory("no-such-dir");
  combine_run.tables = {tables.ring_k1, tables.hold_down_insert, tables.guide_ring_cushion};
  const SimulateOptions options = SimulateRun(inst);
  StageInputs simulate_run;
  simulate_run.load_case_id = options.load_case_id;
  simulate_run.options = CanonicalText(options, "options");

  // The hashes from the inputs values are the stages' own.
  EXPECT_EQ(HashFromInputs<RingStageInputs>(RingStage(), {})(RingStageInputs::From(inst)), before.at("ring"));
  EXPECT_EQ(HashFromInputs<RubberStageInputs>(RubberStage(), {})(RubberStageInputs::From(inst)), before.at("rubber"));
  EXPECT_EQ(HashFromInputs<FitLinerStageInputs>(FitLinerStage(), {})(FitLinerStageInputs::From(inst)),
            before.at("fit-liner"));
  EXPECT_EQ(HashFromInputs<CombineStageInputs>(CombineStage(), combine_run)(CombineStageInputs::From(inst)),
            before.at("combine"));
  EXPECT_EQ(HashFromInputs<SimulateStageInputs>(SimulateStage(), simulate_run)(
                SimulateStageInputs::From(inst, options.load_case_id)),
            before.at("simulate"));
  EXPECT_EQ(HashFromInputs<FatigueStageInputs>(FatigueStage(), {})(FatigueStageInputs::From(inst)),
            before.at("fatigue"));

  std::map<std::string, int> fields;
  fields["ring"] = ExpectEveryFieldMovesTheHash<RingStageInputs>(
      "ring", RingStageInputs::From(inst), HashFromInputs<RingStageInputs>(RingStage(), {}), scratch);
  fields["rubber"] = ExpectEveryFieldMovesTheHash<RubberStageInputs>(
      "rubber", RubberStageInputs::From(inst), HashFromInputs<RubberStageInputs>(RubberStage(), {}), scratch);
  fields["fit-liner"] = ExpectEveryFieldMovesTheHash<FitLinerStageInputs>(
      "fit-liner", FitLinerStageInputs::From(inst), HashFromInputs<FitLinerStageInputs>(FitLinerStage(), {}),
      scratch);
  fields["combine"] = ExpectEveryFieldMovesTheHash<CombineStageInputs>(
      "combine", CombineStageInputs::From(inst), HashFromInputs<CombineStageInputs>(CombineStage(), combine_run),
      scratch);
  fields["simulate"] = ExpectEveryFieldMovesTheHash<SimulateStageInputs>(
      "simulate", SimulateStageInputs::From(inst, options.load_case_id),
      HashFromInputs<SimulateStageInputs>(SimulateStage(), simulate_run), scratch);
  fields["fatigue"] = ExpectEveryFieldMovesTheHash<FatigueStageInputs>(
      "fatigue", FatigueStageInputs::From(inst), HashFromInputs<FatigueStageInputs>(FatigueStage(), {}), scratch);
  // The options are fields too: each moves the passage's hash.
  fields["simulate options"] = ExpectEveryFieldMovesTheHash<SimulateOptions>(
      "simulate options", options,
      [&](const SimulateOptions& o) { return SimulateStageInputHash(inst, o); }, scratch);
  for (const auto& [stage, n] : fields) {
    EXPECT_GT(n, 2) << stage;
    std::printf("  %s: %d fields and lists, each moves the hash\n", stage.c_str(), n);
  }
  // Nothing of the above reached another stage: their hashes, from the same
  // installation, are what they were.
  EXPECT_EQ(ReferenceHashes(), before);
  fs::remove_all(scratch);
}

// A stage that read a value outside its inputs would not compile: every
// stage's code runs on its inputs value (and, for combine and simulate, what
// it knows of its upstream: hashes and made_for values, no parameter), and a
// value holds only what its stage reads. The rubber stage's has the insert's
// geometry but not where the ring sits on the wheel; the ring stage's the
// steel ring only; fit-liner's neither ring; combine's no rubber and no rope
// tension; the passage's (simulate's) no rubber elastic constants, no FE
// controls and no pull test; fatigue's no carrier.
template <class T>
concept HasInsertPlace = requires(const T& t) { t.hold_down_ring.insert_radius_m; };
template <class T>
concept HasCushion = requires(const T& t) { t.guide_ring.cushion_thickness_m; };
template <class T>
concept HasHeadRadius = requires(const T& t) { t.hold_down_ring.head_radius_m; };
template <class T>
concept HasRubberModulus = requires(const T& t) { t.hold_down_ring.rubber.c10_Pa; };
template <class T>
concept HasRopeTension = requires(const T& t) { t.rope.tension_N; } || requires(const T& t) { t.rope_tension_N; };
template <class T>
concept HasPullTest = requires(const T& t) { t.liner.pulltest; } || requires(const T& t) { t.pulltest; };
template <class T>
concept HasCarrier = requires(const T& t) { t.hanger_chair.mass_kg; };
static_assert(HasInsertPlace<Installation> && !HasInsertPlace<RubberStageInputs>);
static_assert(HasCushion<Installation> && HasCushion<RubberStageInputs> && !HasCushion<RingStageInputs>);
static_assert(!HasInsertPlace<FitLinerStageInputs> && !HasCushion<FitLinerStageInputs>);
static_assert(!HasRubberModulus<CombineStageInputs> && !HasRopeTension<CombineStageInputs>);
static_assert(HasInsertPlace<SimulateStageInputs> && !HasHeadRadius<SimulateStageInputs> &&
              !HasRubberModulus<SimulateStageInputs> && !HasPullTest<SimulateStageInputs>);
static_assert(HasRopeTension<Installation> && HasPullTest<Installation> && HasCarrier<Installation> &&
              HasCarrier<SimulateStageInputs> && !HasCarrier<FatigueStageInputs>);
// The typed entry points `simchair run` calls (stages/stage_tasks.cpp): each
// cast compiles only if the stage has that overload.
[[maybe_unused]] constexpr auto kRunRubber =
    static_cast<void (*)(const RubberStageInputs&, const fs::path&, const Log&, int)>(&RunRubberStage);
[[maybe_unused]] constexpr auto kRunFitLiner = static_cast<void (*)(
    const FitLinerStageInputs&, const fs::path&, const Log&, const FitLinerOptions&)>(&RunFitLinerStage);
[[maybe_unused]] constexpr auto kRunCombine = static_cast<void (*)(
    const CombineStageInputs&, const CombineUpstream&, const CombineInputs&, const fs::path&, const Log&)>(
    &RunCombineStage);
[[maybe_unused]] constexpr auto kRunSimulate = static_cast<PassageSummary (*)(
    const SimulateStageInputs&, const SimulateUpstream&, const SimulateOptions&, const fs::path&, const Log&)>(
    &RunSimulateStage);
[[maybe_unused]] constexpr auto kRunFatigue = static_cast<void (*)(
    const FatigueStageInputs&, const std::vector<PassageCyclesFile>&, const fs::path&, GnuplotSession&, const Log&)>(
    &RunFatigueStage);
// The passage itself is built from its parameters alone (dynamics/passage_simulation.h).
[[maybe_unused]] constexpr auto kSimulatePassage =
    static_cast<PassageSimulation (*)(const PassageParameters&, const PassageOptions&, const PassageTables&)>(
        &SimulatePassage);

// C++ cannot list a struct's members, so a field added to the simulate
// options and forgotten in their field list (stages/simulate_stage.h) would
// be left out of the hash with every test above green (the key-map test
// changes the file's keys, not the options): this trips on the size
// instead. On a new field: add it to VisitFields(SimulateOptions), then
// update the sizes (x86-64, GCC/Clang). Not listed, on purpose: `cancel`
// (issue 31: another thread's request to stop; no result depends on it).
static_assert(sizeof(PassageOptions) == 152,
              "PassageOptions changed: list the new field in VisitFields(SimulateOptions), then update this size");
static_assert(sizeof(SimulateOptions) == 296,
              "SimulateOptions changed: list the new field in VisitFields(SimulateOptions), then update this size");

TEST(StageInputs, CanonicalTextWritesEveryLeafWithItsKey) {
  const std::string text = CanonicalText(RingStageInputs::From(Reference()));
  EXPECT_NE(text.find("guide_ring.steel.feet=12\n"), std::string::npos) << text;
  EXPECT_NE(text.find("guide_ring.steel.ring_section=\"CHS 114.3x5\"\n"), std::string::npos) << text;
  EXPECT_NE(text.find("guide_ring.steel.foot_support=clamped\n"), std::string::npos) << text;
  EXPECT_NE(text.find("guide_ring.steel.youngs_modulus=210000000000\n"), std::string::npos) << text;
  const std::string rubber = CanonicalText(RubberStageInputs::From(Reference()));
  EXPECT_EQ(rubber.find("loss_factor"), std::string::npos) << "the FE is elastic: " << rubber;
  EXPECT_NE(rubber.find("hold_down_ring.rubber.model=mooney-rivlin\n"), std::string::npos) << rubber;
}

}  // namespace
}  // namespace simchair::stage_inputs_test
