// What a stage reads and writes, declared once (docs/architecture.md
// "Stages and the tables between them"): the installation keys it reads, the
// files those keys name, the stages whose tables it consumes and the tables
// it writes. Its input hash -- written into every table it makes, compared
// by `simchair run` to decide whether to rerun it -- is computed from the
// typed value the stage's code takes (stages/stage_inputs.h), so a field a
// stage reads cannot be left out of its hash; tests/pipeline/stage_key_map_test.cpp
// changes every key of the reference installation in turn and checks that
// exactly the stages that declare it rerun.
#pragma once

#include <filesystem>
#include <functional>
#include <optional>
#include <string>
#include <vector>

#include "core/installation.h"
#include "stages/table_contract.h"

namespace simchair {

// A key naming a file whose contents the stage reads (the pull test), with
// where the installation resolved it.
struct InputFileKey {
  std::string key;  // "liner.pulltest"
  std::function<std::filesystem::path(const Installation&)> path;
};

struct StageInputs;
struct StageTask;
struct StageRunContext;

// A stage (docs/architecture.md "Adding a stage"): its declaration -- name,
// keys, files, upstream stages, tables --, its inputs value cut from the
// installation (inputs_text, stages/stage_inputs.h) and what `simchair run`
// runs of it (tasks, stages/stage_tasks.h). AllStages() lists them in run
// order; `simchair run`, `simchair stages`, the key map and the sweep
// iterate that list and know no stage by name.
struct StageDescriptor {
  std::string name;           // "rubber": its folder in a run and its command, `simchair rubber`
  std::string model_version;  // changes when the stage's numerics change although no key did
  // Installation paths it reads (Installation::CanonicalSection): a table
  // ("guide_ring.steel"), a value ("rope.tension"); with the name another
  // key gives in braces ("rubbers.{hold_down_ring.rubber}"); the load case
  // being run ("load_cases[id]"); a field of every element
  // ("load_cases[*].description"). A key ending in "?" is optional: added
  // after runs were made, with a default; while the file does not give it,
  // it adds nothing to the hash, so those runs' hashes stay what they were.
  std::vector<std::string> keys;
  std::vector<InputFileKey> files;
  std::vector<const StageDescriptor*> upstream;  // stages whose tables it reads
  std::vector<const TableContract*> writes;
  // Value keys inside a declared table that the stage does not read (the
  // rubber FE reads a rubber's elastic constants, not its loss_factor), in
  // the keys' notation: left out of its hash and of StageReadsKey.
  std::vector<std::string> not_read = {};
  // The canonical text (core/canonical_text.h) of the stage's typed inputs
  // value cut from the installation for this run (stages/stage_inputs.h):
  // what its input hash is made of besides the tables and the options. The
  // declaration above says which keys that value holds, for `simchair stages
  // --key` and a sweep's size; tests/pipeline/stage_key_map_test.cpp checks
  // the two against each other, key by key of the reference.
  std::function<std::string(const Installation&, const StageInputs&)> inputs_text = {};
  // The runs of the stage that `simchair run` makes for this installation
  // and run: one folder each (one, or one per passage for simulate; none for
  // a stage that has nothing to do in this run, whose folder is removed).
  std::function<std::vector<StageTask>(const Installation&, const StageRunContext&)> tasks = {};
};

// Where `simchair run --out run_dir` keeps the stage's files: run_dir / its name.
std::filesystem::path StageFolder(const StageDescriptor& stage, const std::filesystem::path& run_dir);

// What one run of a stage reads besides its declaration: the load case (for
// "load_cases[id]"), the table files it was given, and its options in text.
struct StageInputs {
  std::optional<int> load_case_id;
  std::vector<std::filesystem::path> tables;  // contents hashed; an absent one by its name
  std::string options;
};

// Whether the stage runs once per load case (a key declared with "[id]"):
// its inputs then name the load case.
bool RunsPerLoadCase(const StageDescriptor& stage);

// The declared keys made concrete for this installation and run
// ("rubbers.hold_down_rubber", "load_cases[5]", ...), in declaration order.
std::vector<std::string> DeclaredKeys(const StageDescriptor& stage, const Installation& installation,
                                      const StageInputs& inputs);

// Whether changing the file's `key` (a leaf path, "grip.joint_c[0]") reruns
// the stage: one of its concrete keys is the key or contains it, or an
// upstream stage's does.
bool StageReadsKey(const StageDescriptor& stage, const Installation& installation, const StageInputs& inputs,
                   const std::string& key);

// ContentHash (hex) of the stage's name and model version, the program
// version, each upstream stage's hash, the canonical text of its inputs value
// (stage.inputs_text: input files by their contents), each table's contents
// and the options.
std::string DeclaredInputHash(const StageDescriptor& stage, const Installation& installation,
                              const StageInputs& inputs);
// The same from its parts: the upstream stages' hashes and the canonical text
// of the stage's inputs value (for a stage run on its inputs value alone).
std::string InputHashOf(const StageDescriptor& stage, const std::vector<std::string>& upstream_hashes,
                        const std::string& inputs_text, const StageInputs& inputs);

}  // namespace simchair
