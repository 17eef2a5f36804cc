// `simchair stages FILE [--key KEY]`: what each stage reads and writes, from
// the same declarations that make its input hash and decide its reruns
// (stages/stage_descriptor.h): the installation keys (as declared, and as
// they are in FILE), the files, the upstream stages, the tables with their
// columns. With --key: the stages a change of that key reruns.
#include <iostream>
#include <map>
#include <sstream>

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

// Whether a change of `key` reruns the stage in some run of FILE (a stage
// run per load case: in the runs of some load case).
bool ReadsKey(const StageDescriptor& stage, const Installation& installation, const std::string& key) {
  if (!RunsPerLoadCase(stage)) return StageReadsKey(stage, installation, {}, key);
  for (const LoadCase& lc : installation.load_cases) {
    StageInputs run;
    run.load_case_id = lc.id;
    if (StageReadsKey(stage, installation, run, key)) return true;
  }
  return false;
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
            std::string stages;
            for (const StageDescriptor* stage : AllStages())
              if (ReadsKey(*stage, installation, args->key)) stages += (stages.empty() ? "" : " ") + stage->name;
            // Keys `simchair run` reads to choose its passages, not a stage.
            static const std::map<std::string, std::string> kRunKeys = {
                {"rope.speeds", "chooses the passages `simchair run` runs (each hashes its own speed)"},
                {"rope.speed", "chooses the passages `simchair run` draws, the speed of rope.speeds closest to it "
                               "(those passages rerun)"}};
            const std::string base = args->key.substr(0, args->key.find('['));
            if (const auto run = kRunKeys.find(base); stages.empty() && run != kRunKeys.end()) {
              std::cout << args->key << ": " << run->second << "\n";
            } else if (stages.empty()) {
              std::cout << args->key << ": read by no stage\n";
            } else {
              std::cout << args->key << " -> " << stages << "\n";
            }
            return 0;
          }};
}

}  // namespace simchair
