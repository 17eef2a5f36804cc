#include "python/installation_handle.h"

#include <sstream>

#include "core/atomic_file.h"
#include "core/error.h"
#include "core/user_files.h"
#include "pipeline/input_checks.h"
#include "stages/all_stages.h"
#include "stages/combine_stage.h"
#include "stages/fatigue_stage.h"
#include "stages/fit_liner_stage.h"
#include "stages/ring_stage.h"
#include "stages/rubber_stage.h"
#include "stages/simulate_stage.h"
#include "stages/table_contract.h"

namespace simchair::python {
namespace {

namespace fs = std::filesystem;

// "a.b[2].c" -> the table or array holding the leaf, and the leaf ("c" or "[2]").
std::pair<std::string, std::string> SplitLeaf(const std::string& key) {
  const std::size_t dot = key.rfind('.');
  const std::size_t bracket = key.rfind('[');
  if (bracket != std::string::npos && (dot == std::string::npos || bracket > dot) && key.back() == ']')
    return {key.substr(0, bracket), key.substr(bracket)};
  if (dot == std::string::npos) return {"", key};
  return {key.substr(0, dot), key.substr(dot + 1)};
}

// The reader, then the checks `simchair check` and `run` make before any
// stage that need a later layer (the sections, the pull-test files); a far
// tension extrapolation is left to fit_liner, which takes the allowance.
std::shared_ptr<const Installation> Read(const std::string& text, const fs::path& source) {
  auto installation = std::make_shared<const Installation>(ParseInstallation(text, source));
  StageInputChecks checks;
  checks.allow_tension_extrapolation = true;
  CheckStageInputs(*installation, checks);
  return installation;
}

}  // namespace

InstallationHandle InstallationHandle::Load(const fs::path& file) {
  InstallationHandle h;
  h.source_ = fs::absolute(file).lexically_normal();
  const std::string text = ReadUserFile(file, "an installation file (TOML)", kMaxTomlFileBytes);
  h.installation_ = Read(text, h.source_);  // the reader's messages, syntax errors included
  h.document_ = std::make_shared<const toml::table>(toml::parse(text, h.source_.string()));
  return h;
}

const toml::node* InstallationHandle::Find(const std::string& key) const {
  return document_->at_path(key).node();
}

InstallationHandle InstallationHandle::With(const std::string& key, const toml::node& value) const {
  auto document = std::make_shared<toml::table>(*document_);
  const auto [parent_key, leaf] = SplitLeaf(key);
  toml::node* parent = parent_key.empty() ? document.get() : document->at_path(parent_key).node();
  if (leaf.front() == '[') {
    toml::array* array = parent ? parent->as_array() : nullptr;
    const std::size_t index = std::stoul(leaf.substr(1));
    if (array == nullptr || index >= array->size())
      throw InputError(source_.string() + ": " + key + ": no such element in the file");
    array->replace(array->begin() + static_cast<std::ptrdiff_t>(index), value);
  } else {
    toml::table* table = parent ? parent->as_table() : nullptr;
    if (table == nullptr) throw InputError(source_.string() + ": " + key + ": no table " + parent_key + " in the file");
    table->insert_or_assign(leaf, value);
  }
  InstallationHandle h = *this;
  h.document_ = document;
  h.edited_ = true;
  std::ostringstream text;
  text << *document;
  h.installation_ = Read(text.str(), source_);  // relative paths still resolve from the source's folder
  return h;
}

std::string InstallationHandle::Text() const {
  toml::table root = *document_;
  for (const std::string& key : InputFileKeys()) {
    const auto [section_key, leaf] = SplitLeaf(key);
    toml::table* section = root.at_path(section_key).as_table();
    if (section == nullptr) continue;
    if (auto path = (*section)[leaf].value<std::string>(); path && !fs::path(*path).is_absolute())
      section->insert_or_assign(leaf, (source_.parent_path() / *path).lexically_normal().string());
  }
  std::ostringstream os;
  os << "# simchair installation saved from Python; read from " << source_.string() << "\n" << root << "\n";
  return os.str();
}

void InstallationHandle::Save(const fs::path& file) const { WriteFileAtomically(file, Text()); }

std::map<std::string, std::string> InstallationHandle::StageHashes(const fs::path& tables_dir) const {
  const Installation& inst = *installation_;
  std::map<std::string, std::string> h;
  h[RingStage().name] = RingStageInputHash(inst);
  h[RubberStage().name] = RubberStageInputHash(inst);
  h[FitLinerStage().name] = FitLinerStageInputHash(inst);
  h[CombineStage().name] = CombineStageInputHash(inst, CombineInputs::InDirectory(tables_dir));
  for (const LoadCase& lc : inst.load_cases) {
    SimulateOptions o;
    o.load_case_id = lc.id;
    o.speed_m_per_s = inst.rope.speed_m_per_s;
    o.liner_table = tables_dir / LinerMomentContract().file;
    o.hold_down_table = tables_dir / HoldDownRingContract().file;
    o.guide_ring_table = tables_dir / GuideRingEffectiveOffsetsContract().file;
    h[SimulateStage().name + "/lc" + std::to_string(lc.id)] = SimulateStageInputHash(inst, o);
  }
  h[FatigueStage().name] = FatigueStageInputHash(inst, {});
  return h;
}

}  // namespace simchair::python
