#include "stages/stage_descriptor.h"

#include <stdexcept>

#include "core/content_hash.h"
#include "simchair/version.h"

namespace simchair {

std::filesystem::path StageFolder(const StageDescriptor& stage, const std::filesystem::path& run_dir) {
  return run_dir / stage.name;
}

namespace {

namespace fs = std::filesystem;

// The value of a string key as written, without TOML's quotes.
std::string StringValue(const Installation& installation, const std::string& key) {
  std::string text = installation.CanonicalSection(key);
  if (text.size() >= 2 && (text.front() == '"' || text.front() == '\'') && text.back() == text.front())
    text = text.substr(1, text.size() - 2);
  return text;
}

void Expand(const std::string& key, const Installation& installation, const StageInputs& inputs,
            std::vector<std::string>* out) {
  if (const std::size_t open = key.find('{'); open != std::string::npos) {
    const std::size_t close = key.find('}', open);
    if (close == std::string::npos) throw std::logic_error("stage key '" + key + "': no closing brace");
    const std::string named = StringValue(installation, key.substr(open + 1, close - open - 1));
    Expand(key.substr(0, open) + named + key.substr(close + 1), installation, inputs, out);
    return;
  }
  if (const std::size_t id = key.find("[id]"); id != std::string::npos) {
    if (!inputs.load_case_id) throw std::logic_error("stage key '" + key + "': no load case given");
    for (std::size_t i = 0; i < installation.load_cases.size(); ++i)
      if (installation.load_cases[i].id == *inputs.load_case_id)
        Expand(key.substr(0, id) + "[" + std::to_string(i) + "]" + key.substr(id + 4), installation, inputs, out);
    return;
  }
  if (const std::size_t all = key.find("[*]"); all != std::string::npos) {
    const std::string array = key.substr(0, all);
    for (std::size_t i = 0; !installation.CanonicalSection(array + "[" + std::to_string(i) + "]").empty(); ++i)
      Expand(array + "[" + std::to_string(i) + "]" + key.substr(all + 3), installation, inputs, out);
    return;
  }
  out->push_back(key);
}

bool Contains(const std::string& declared, const std::string& key) {
  if (key.size() < declared.size() || key.compare(0, declared.size(), declared) != 0) return false;
  return key.size() == declared.size() || key[declared.size()] == '.' || key[declared.size()] == '[';
}

// A declared key without its optional marker.
std::string KeyPath(const std::string& declared) {
  return !declared.empty() && declared.back() == '?' ? declared.substr(0, declared.size() - 1) : declared;
}

std::vector<std::string> NotRead(const StageDescriptor& stage, const Installation& installation,
                                 const StageInputs& inputs) {
  std::vector<std::string> keys;
  for (const std::string& key : stage.not_read) Expand(key, installation, inputs, &keys);
  return keys;
}

}  // namespace

bool RunsPerLoadCase(const StageDescriptor& stage) {
  for (const std::string& key : stage.keys)
    if (key.find("[id]") != std::string::npos) return true;
  return false;
}

std::vector<std::string> DeclaredKeys(const StageDescriptor& stage, const Installation& installation,
                                      const StageInputs& inputs) {
  std::vector<std::string> keys;
  for (const std::string& key : stage.keys) Expand(key, installation, inputs, &keys);
  return keys;
}

bool StageReadsKey(const StageDescriptor& stage, const Installation& installation, const StageInputs& inputs,
                   const std::string& key) {
  for (const std::string& n : NotRead(stage, installation, inputs))
    if (Contains(n, key)) return false;
  for (const std::string& declared : DeclaredKeys(stage, installation, inputs))
    if (Contains(KeyPath(declared), key)) return true;
  for (const InputFileKey& file : stage.files)
    if (Contains(file.key, key)) return true;
  for (const StageDescriptor* up : stage.upstream)
    if (StageReadsKey(*up, installation, StageInputs{}, key)) return true;
  return false;
}

std::string InputHashOf(const StageDescriptor& stage, const std::vector<std::string>& upstream_hashes,
                        const std::string& inputs_text, const StageInputs& inputs) {
  ContentHash hash;
  hash.Add("simchair " + stage.name).Add(stage.model_version).Add(kVersion);
  for (const std::string& up : upstream_hashes) hash.Add(up);
  hash.Add(inputs_text);
  for (const fs::path& table : inputs.tables) {
    if (fs::exists(table)) hash.AddFile(table);
    else hash.Add("absent: " + table.filename().string());
  }
  hash.Add(inputs.options);
  return hash.Hex();
}

std::string DeclaredInputHash(const StageDescriptor& stage, const Installation& installation,
                              const StageInputs& inputs) {
  if (!stage.inputs_text) throw std::logic_error("stage " + stage.name + ": no inputs_text");
  std::vector<std::string> upstream;
  for (const StageDescriptor* up : stage.upstream) upstream.push_back(DeclaredInputHash(*up, installation, StageInputs{}));
  return InputHashOf(stage, upstream, stage.inputs_text(installation, inputs), inputs);
}

}  // namespace simchair
