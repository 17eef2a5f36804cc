// Which stages rerun when one key of the installation changes (issue 16: "a
// key added to the installation and forgotten in a hash makes `simchair run`
// reuse a stale table, and no test would notice"). Every leaf value of the
// reference installation is changed in turn (a number by 1 %, an integer by
// one, a string to another valid value, a flag flipped), the file reloaded,
// and each stage's input hash compared with the unchanged file's:
//
//   ring, rubber, fit-liner, combine (with fixed upstream tables),
//   simulate/lcN (load case N at the nominal speed, fixed tables), fatigue.
//
// The map key -> stages is checked against the declaration in
// tests/pipeline/golden/stage_key_map.txt (reviewed by hand: each line says
// which stages read the key). A key that no stage's hash follows must say so
// ("none: ..."), a new key must be declared, and a changed dependency is a
// reviewed change of that file (SIMCHAIR_UPDATE_GOLDEN=1 rewrites it). Only
// the stages' own reads count here: a stage downstream also reruns when the
// tables it reads change, through their contents in its hash.
#include <gtest/gtest.h>

#include <filesystem>
#include <fstream>
#include <functional>
#include <map>
#include <set>
#include <sstream>
#include <string>
#include <toml++/toml.h>
#include <vector>

#include "stages/combine_stage.h"
#include "stages/fit_liner_stage.h"
#include "core/error.h"
#include "core/installation.h"
#include "stages/simulate_stage.h"
#include "stages/ring_stage.h"
#include "stages/rubber_stage.h"
#include "stages/fatigue_stage.h"
#include "stages/all_stages.h"
#include "stages/stage_descriptor.h"
#include "tests/pipeline/command_runner.h"
#include "tests/support/golden_file.h"

namespace simchair::stage_key_map_test {

namespace fs = std::filesystem;

std::map<std::string, std::string> StageHashes(const Installation& inst) {
  std::map<std::string, std::string> h;
  h[RingStage().name] = RingStageInputHash(inst);
  h[RubberStage().name] = RubberStageInputHash(inst);
  h[FitLinerStage().name] = FitLinerStageInputHash(inst);
  h[CombineStage().name] = CombineStageInputHash(inst, CombineInputs::InDirectory(fs::path(SIMCHAIR_SOURCE_DIR) / "no-such-dir"));
  const fs::path tables = fs::path(SIMCHAIR_SOURCE_DIR) / "tests/dynamics/reference_tables";
  for (const LoadCase& lc : inst.load_cases) {
    SimulateOptions o;
    o.load_case_id = lc.id;
    o.speed_m_per_s = inst.rope.speed_m_per_s;
    o.liner_table = tables / "liner_moment.csv";
    o.hold_down_table = tables / "hold_down_ring.csv";
    o.guide_ring_table = tables / "guide_ring_effective_offsets.csv";
    h[SimulateStage().name + "/lc" + std::to_string(lc.id)] = SimulateStageInputHash(inst, o);
  }
  h[FatigueStage().name] = FatigueStageInputHash(inst, {});
  return h;
}

// Each stage's declaration (stages/stage_descriptor.h) with the inputs of
// StageHashes' run of it.
std::map<std::string, std::pair<const StageDescriptor*, StageInputs>> Declarations(const Installation& inst) {
  std::map<std::string, std::pair<const StageDescriptor*, StageInputs>> d;
  for (const StageDescriptor* stage : AllStages()) {
    if (!RunsPerLoadCase(*stage)) {
      d[stage->name] = {stage, {}};
      continue;
    }
    for (const LoadCase& lc : inst.load_cases) {
      StageInputs run;
      run.load_case_id = lc.id;
      d[stage->name + "/lc" + std::to_string(lc.id)] = {stage, run};
    }
  }
  return d;
}

// Keys this test's runs read through the options rather than a declaration:
// StageHashes runs each load case at rope.speed (`simchair run` at each of
// rope.speeds, whose passages each hash their own speed).
const std::map<std::string, std::string> kReadThroughOptions = {{"rope.speed", "simulate/"}};

// The stages that declare `key`, in StageHashes' order.
std::string DeclaredStages(const Installation& inst, const std::string& key) {
  std::string stages;
  for (const auto& [name, declaration] : Declarations(inst)) {
    const auto through = kReadThroughOptions.find(key);
    const bool via_options = through != kReadThroughOptions.end() && name.rfind(through->second, 0) == 0;
    if (via_options || StageReadsKey(*declaration.first, inst, declaration.second, key))
      stages += (stages.empty() ? "" : " ") + name;
  }
  return stages;
}

// Another valid value for a string key.
std::string OtherString(const std::string& value) {
  static const std::map<std::string, std::string> alternatives = {
      {"mooney-rivlin", "neo-hookean"}, {"neo-hookean", "mooney-rivlin"}, {"momentum", "paper"},
      {"entry", "start"},               {"ROUND 70", "ROUND 72"},        {"CHS 114.3x5", "CHS 114.3x6.3"},
      {"CHS 76.1x4", "CHS 76.1x5"},     {"hold_down_rubber", "guide_ring_rubber"},
      {"guide_ring_rubber", "hold_down_rubber"}};
  const auto it = alternatives.find(value);
  if (it != alternatives.end()) return it->second;
  return value + " (changed)";
}

// Every leaf of the document with a way to change it; arrays element by element.
struct Leaf {
  std::string key;
  std::function<bool(toml::node&, bool)> change;  // up (1 %, +1) or down; false: not changed (a path)
  std::vector<std::string> path;            // table keys and "[i]" indices
};

void CollectLeaves(toml::node& node, std::vector<std::string> path, const std::string& key, std::vector<Leaf>* leaves) {
  if (toml::table* t = node.as_table()) {
    for (auto&& [k, v] : *t) {
      auto p = path;
      p.push_back(std::string(k.str()));
      CollectLeaves(v, p, key.empty() ? std::string(k.str()) : key + "." + std::string(k.str()), leaves);
    }
    return;
  }
  if (toml::array* a = node.as_array()) {
    for (std::size_t i = 0; i < a->size(); ++i) {
      auto p = path;
      p.push_back("[" + std::to_string(i) + "]");
      CollectLeaves(*a->get(i), p, key + "[" + std::to_string(i) + "]", leaves);
    }
    return;
  }
  Leaf leaf{key, nullptr, path};
  const std::vector<std::string> files = InputFileKeys();
  const bool is_path = std::find(files.begin(), files.end(), key) != files.end();
  leaf.change = [is_path](toml::node& n, bool down) {
    if (is_path) return false;
    if (auto* d = n.as_floating_point()) {
      *d = d->get() == 0.0 ? (down ? -0.01 : 0.01) : d->get() * (down ? 0.99 : 1.01);
    } else if (auto* i = n.as_integer()) {
      *i = i->get() + (down ? -1 : 1);
    } else if (auto* s = n.as_string()) {
      *s = OtherString(s->get());
    } else if (auto* b = n.as_boolean()) {
      *b = !b->get();
    } else {
      return false;
    }
    return true;
  };
  leaves->push_back(leaf);
}

toml::node* Find(toml::table& root, const std::vector<std::string>& path) {
  toml::node* n = &root;
  for (const std::string& p : path) {
    if (p.front() == '[') {
      n = n->as_array()->get(std::stoul(p.substr(1, p.size() - 2)));
    } else {
      n = n->as_table()->get(p);
    }
  }
  return n;
}

// The keys no stage's input hash follows, and why that is right.
const std::map<std::string, std::string> kReadByNoStage = {
    {"installation.name", "printed by the report and summary, which every run rewrites"},
    {"rope.diameter", "read by no stage (the liner's pull test carries the rope's effect)"},
    {"sensitivity", "what simchair sensitivity varies; each of its levels is a run of its own"},
    {"rope.speeds[0]", "chooses which passages run; each passage's hash has its own speed"},
    {"rope.speeds[1]", "chooses which passages run; each passage's hash has its own speed"},
    {"rope.speeds[2]", "chooses which passages run; each passage's hash has its own speed"},
    {"rope.speeds[3]", "chooses which passages run; each passage's hash has its own speed"},
    {"rope.speeds[4]", "chooses which passages run; each passage's hash has its own speed"},
};

TEST(StageKeyMap, EveryKeyOfTheReferenceRerunsExactlyTheStagesDeclaredForIt) {
  const fs::path dir = testing::FreshTestDirectory("stage_key_map");
  fs::copy(fs::path(SIMCHAIR_SOURCE_DIR) / "data/reference/pulltest", dir / "pulltest");
  const toml::table base = toml::parse_file(SIMCHAIR_SOURCE_DIR "/data/reference/saloberkopf-like.toml");
  const fs::path file = dir / "installation.toml";
  const auto load = [&](const toml::table& t) {
    std::ofstream(file) << t << "\n";
    return LoadInstallation(file);
  };
  const Installation base_installation = load(base);
  const std::map<std::string, std::string> base_hashes = StageHashes(base_installation);
  ASSERT_EQ(Declarations(base_installation).size(), base_hashes.size());
  toml::table scratch = base;
  std::vector<Leaf> leaves;
  CollectLeaves(scratch, {}, "", &leaves);
  ASSERT_GT(leaves.size(), 100u);
  std::ostringstream map;
  for (const Leaf& leaf : leaves) {
    std::string stages = "refused: the changed file is not a valid installation, either way";
    for (const bool down : {false, true}) {  // 1 % up; where that is refused, 1 % down
      toml::table changed = base;
      if (!leaf.change(*Find(changed, leaf.path), down)) {
        stages = "not changed: a file path (the stages hash the file's contents)";
        break;
      }
      try {
        const std::map<std::string, std::string> hashes = StageHashes(load(changed));
        stages.clear();
        for (const auto& [stage, hash] : hashes)
          if (!base_hashes.count(stage) || base_hashes.at(stage) != hash) stages += (stages.empty() ? "" : " ") + stage;
        // What reran is what the stages declare (stages/stage_descriptor.h).
        EXPECT_EQ(stages, DeclaredStages(base_installation, leaf.key))
            << leaf.key << ": the stages whose input hash changed are not those whose declaration reads it";
        if (stages.empty()) {
          // [sensitivity] only says what `simchair sensitivity` varies (issue 29).
          const auto why = leaf.key.rfind("sensitivity.", 0) == 0
                               ? kReadByNoStage.find("sensitivity")
                               : kReadByNoStage.find(leaf.key);
          stages = "none: " + (why != kReadByNoStage.end() ? why->second : std::string("NO REASON GIVEN"));
        }
        break;
      } catch (const InputError&) {
      }
    }
    map << leaf.key << " -> " << stages << "\n";
  }
  const fs::path golden = fs::path(SIMCHAIR_SOURCE_DIR) / "tests/pipeline/golden/stage_key_map.txt";
  const std::string header =
      "# Which stages' input hashes change when one key of data/reference/saloberkopf-like.toml changes\n"
      "# (tests/pipeline/stage_key_map_test.cpp). Reviewed: a change here is a change of what a stage reads.\n";
  if (testing::UpdatingGoldenFiles()) {
    testing::WriteGoldenFile(golden, header + map.str());
    GTEST_SKIP() << "rewrote " << golden;
  }
  std::istringstream expected(testing::ReadTextFile(golden)), actual(map.str());
  std::map<std::string, std::string> want, got;
  std::string line;
  while (std::getline(expected, line))
    if (!line.empty() && line[0] != '#') want[line.substr(0, line.find(" -> "))] = line.substr(line.find(" -> ") + 4);
  while (std::getline(actual, line)) got[line.substr(0, line.find(" -> "))] = line.substr(line.find(" -> ") + 4);
  for (const auto& [key, stages] : got) {
    EXPECT_EQ(stages.find("NO REASON GIVEN"), std::string::npos) << key << ": no stage reads it; say why in kReadByNoStage";
    if (!want.count(key)) {
      ADD_FAILURE() << key << ": a key the declaration does not have (reruns " << stages << ")";
    } else {
      EXPECT_EQ(stages, want.at(key)) << key;
    }
  }
  for (const auto& [key, stages] : want)
    if (!got.count(key)) ADD_FAILURE() << key << ": declared, not in the reference any more";
  std::printf("  %zu keys of the reference checked against their declared stages\n", got.size());
  fs::remove_all(dir);
}

}  // namespace simchair::stage_key_map_test
