// `simchair stages FILE [--key KEY]`: what each stage reads and writes, from
// the same declarations that make its input hash and decide its reruns
// (stages/stage_descriptor.h): the installation keys (as declared, and as
// they are in FILE), the files, the upstream stages, the tables with their
// columns. With --key: the stages a change of that key reruns.
#include <algorithm>
#include <iostream>
#include <map>
#include <set>
#include <sstream>
#include <vector>

#include "core/error.h"
#include "core/installation.h"
#include "pipeline/command.h"
#include "stages/all_stages.h"

namespace simchair {
namespace {

// A stage run per load case (simulate) is shown for the file's first.
StageInputs InputsFor(const StageDescriptor& stage, const Installation& installation) {
  StageInputs inputs;
  if (RunsPerLoadCase(stage) && !installation.load_cases.empty())
    inputs.load_case_id = installation.load_cases.front().id;
  return inputs;
}

// Whether the stage's own declaration (keys, files) reads `key`, as
// StageReadsKey without the upstream stages.
bool DeclarationReads(const StageDescriptor& stage, const Installation& installation, const std::string& key) {
  auto contains = [&](std::string declared) {
    if (declared.ends_with('?')) declared.pop_back();  // an optional key (stages/stage_descriptor.h)
    return key.compare(0, declared.size(), declared) == 0 &&
           (key.size() == declared.size() || key[declared.size()] == '.' || key[declared.size()] == '[');
  };
  std::vector<StageInputs> runs(1);
  if (RunsPerLoadCase(stage)) {
    runs.clear();
    for (const LoadCase& lc : installation.load_cases) runs.push_back(StageInputs{lc.id, {}, ""});
  }
  for (const StageInputs& run : runs)
    for (const std::string& declared : DeclaredKeys(stage, installation, run))
      if (contains(declared)) return true;
  return std::any_of(stage.files.begin(), stage.files.end(), [&](const InputFileKey& f) { return contains(f.key); });
}

std::size_t EditDistance(const std::string& a, const std::string& b) {
  std::vector<std::size_t> row(b.size() + 1);
  for (std::size_t j = 0; j <= b.size(); ++j) row[j] = j;
  for (std::size_t i = 1; i <= a.size(); ++i) {
    std::size_t diagonal = row[0];
    row[0] = i;
    for (std::size_t j = 1; j <= b.size(); ++j) {
      const std::size_t substitution = diagonal + (a[i - 1] == b[j - 1] ? 0 : 1);
      diagonal = row[j];
      row[j] = std::min({row[j] + 1, row[j - 1] + 1, substitution});
    }
  }
  return row[b.size()];
}

// InputError unless `key` is a key of FILE or one a stage declares (absent,
// with its default); naming the nearest of those.
void CheckKnownKey(const Installation& installation, const std::string& key,
                   const std::map<std::string, std::string>& run_keys) {
  std::set<std::string> known;
  for (const auto& [path, text] : installation.canonical_sections) known.insert(path);
  for (const StageDescriptor* stage : AllStages()) {
    std::vector<StageInputs> runs(1);
    if (RunsPerLoadCase(*stage)) {
      runs.clear();
      for (const LoadCase& lc : installation.load_cases) runs.push_back(StageInputs{lc.id, {}, ""});
    }
    for (const StageInputs& run : runs)
      for (const std::string& declared : DeclaredKeys(*stage, installation, run)) known.insert(declared);
  }
  for (const auto& [run_key, what] : run_keys) known.insert(run_key);
  if (known.count(key)) return;
  std::string nearest;
  std::size_t best = std::string::npos;
  for (const std::string& candidate : known)
    if (const std::size_t d = EditDistance(candidate, key); d < best) best = d, nearest = candidate;
  throw InputError(installation.source.string() + ": --key " + key + ": not a key of the file nor one a stage "
                   "reads; did you mean '" + nearest + "'?");
}

std::string Describe(const StageDescriptor& stage, const Installation& installation) {
  std::ostringstream out;
  out << stage.name << " (`simchair " << (stage.name == "fatigue" ? "run`, its fatigue stage" : stage.name + "`")
      << ")\n  reads";
  for (const std::string& key : stage.keys) out << " " << key;
  if (!stage.not_read.empty()) {
    out << "\n  not";
    for (const std::string& key : stage.not_read) out << " " << key;
  }
  out << "\n";
  const StageInputs inputs = InputsFor(stage, installation);
  if (inputs.load_case_id) out << "  (for load case " << *inputs.load_case_id << ":";
  else out << "  (in " << installation.source.filename().string() << ":";
  for (const std::string& key : DeclaredKeys(stage, installation, inputs)) {
    out << " " << key;
    const std::string path = key.back() == '?' ? key.substr(0, key.size() - 1) : key;
    if (installation.CanonicalSection(path).empty()) out << " [absent: default]";
  }
  out << ")\n";
  if (!stage.files.empty()) {
    out << "  files";
    for (const InputFileKey& file : stage.files) out << " " << file.key << " = " << file.path(installation).string();
    out << "\n";
  }
  if (!stage.upstream.empty()) {
    out << "  after";
    for (const StageDescriptor* up : stage.upstream) out << " " << up->name;
    out << " (their tables, and their keys through them)\n";
  }
  for (const TableContract* table : stage.writes) {
    out << "  writes " << table->file << ":";
    for (const std::string& column : table->columns) out << " " << column;
    if (table->more_columns) out << " ...";
    out << "\n";
  }
  return out.str();
}

}  // namespace

Command RegisterStagesCommand(CLI::App& parent) {
  CLI::App* app = parent.add_subcommand(
      "stages", "what each stage reads and writes (its declaration: the input hash and the reruns follow it)");
  struct Args {
    std::string installation_file, key;
  };
  auto args = std::make_shared<Args>();
  app->add_option("FILE", args->installation_file, kInstallationFileHelp)->required()->check(CLI::ExistingFile);
  app->add_option("--key", args->key,
                  "a dotted key of FILE (hold_down_ring.insert_radius, grip.joint_c[0]): the stages its change reruns");
  return {app, [args](const Log&) {
            const Installation installation = LoadInstallation(args->installation_file);
            if (args->key.empty()) {
              for (const StageDescriptor* stage : AllStages()) std::cout << Describe(*stage, installation);
              return 0;
            }
            // Keys `simchair run` reads to choose its passages, not a stage.
            static const std::map<std::string, std::string> kRunKeys = {
                {"rope.speeds", "chooses the passages `simchair run` runs (each hashes its own speed)"},
                {"rope.speed", "chooses the passages `simchair run` draws, the speed of rope.speeds closest to it "
                               "(those passages rerun)"}};
            CheckKnownKey(installation, args->key, kRunKeys);
            std::string stages, readers;
            for (const StageDescriptor* stage : StagesRerunByKey(installation, args->key)) {
              stages += (stages.empty() ? "" : " ") + stage->name;
              if (DeclarationReads(*stage, installation, args->key))
                readers += (readers.empty() ? "" : " ") + stage->name;
            }
            const std::string base = args->key.substr(0, args->key.find('['));
            if (const auto run = kRunKeys.find(base); stages.empty() && run != kRunKeys.end()) {
              std::cout << args->key << ": " << run->second << "\n";
            } else if (stages.empty()) {
              std::cout << args->key << ": read by no stage\n";
            } else {
              std::cout << args->key << " -> " << stages << "\n";
              if (readers != stages)
                std::cout << "  (read by " << readers << "; the others rerun because a stage whose tables they "
                          << "read does)\n";
            }
            return 0;
          }};
}

}  // namespace simchair
