#include "pipeline/run_inputs.h"

#include <algorithm>
#include <fstream>
#include <iterator>
#include <map>
#include <sstream>
#include <toml++/toml.h>

#include "core/atomic_file.h"
#include "core/content_hash.h"
#include "core/error.h"
#include "stages/all_stages.h"

namespace simchair {
namespace {

namespace fs = std::filesystem;

std::string ReadBytes(const fs::path& file) {
  std::ifstream in(file, std::ios::binary);
  if (!in) throw InputError(file.string() + ": cannot read");
  return {std::istreambuf_iterator<char>(in), std::istreambuf_iterator<char>()};
}

// The value of a file key, resolved as the installation reader resolves it
// (relative to the installation file's directory).
std::optional<fs::path> FileKeyPath(const toml::table& root, const std::string& key, const fs::path& source) {
  const auto text = root.at_path(key).value<std::string>();
  if (!text) return std::nullopt;
  const fs::path path(*text);
  return path.is_absolute() ? path : (fs::absolute(source).parent_path() / path).lexically_normal();
}

toml::table ParseRunToml(const fs::path& file) {
  try {
    return toml::parse_file(file.string());
  } catch (const toml::parse_error& e) {
    throw InputError(file.string() + ": TOML syntax error: " + std::string(e.description()));
  }
}

// Every leaf of a table as a dotted key; elements of an array of tables by
// their `id` when they have one (load cases), else by index.
void Flatten(const toml::node& node, const std::string& key, std::vector<RunInput>* out) {
  if (const toml::table* table = node.as_table()) {
    for (const auto& [name, child] : *table)
      Flatten(child, key.empty() ? std::string(name.str()) : key + "." + std::string(name.str()), out);
    return;
  }
  if (const toml::array* array = node.as_array(); array != nullptr && !array->empty() && array->is_array_of_tables()) {
    for (std::size_t i = 0; i < array->size(); ++i) {
      const std::optional<int64_t> id = (*(*array)[i].as_table())["id"].value<int64_t>();
      Flatten((*array)[i], key + "[" + std::to_string(id ? *id : static_cast<int64_t>(i)) + "]", out);
    }
    return;
  }
  std::ostringstream text;
  node.visit([&](const auto& value) { text << value; });
  out->push_back({key, text.str(), text.str()});
}

}  // namespace

void WriteRunInputs(const Installation& installation, const fs::path& run_dir) {
  const std::string text = ReadBytes(installation.source);
  const toml::table root = toml::parse(text, installation.source.string());
  std::string files = "# simchair run: the files the installation's keys name, as this run read them\n"
                      "# content_hash: FNV-1a 64 of the file's bytes (core/content_hash.h)\nkey,path,content_hash\n";
  for (const std::string& key : InputFileKeys()) {
    const std::optional<fs::path> path = FileKeyPath(root, key, installation.source);
    if (!path) continue;
    files += key + "," + path->string() + "," + ContentHash().AddFile(*path).Hex() + "\n";
  }
  WriteFileAtomically(run_dir / kRunInstallationFile, text);
  WriteFileAtomically(run_dir / kRunInputFilesFile, files);
}

std::optional<std::vector<RunInput>> ReadRunInputs(const fs::path& run_dir) {
  const fs::path installation = run_dir / kRunInstallationFile;
  if (!fs::exists(installation)) return std::nullopt;
  std::vector<RunInput> inputs;
  Flatten(ParseRunToml(installation), "", &inputs);
  // A file key compares by the file's content: the same pull test under
  // another path is the same input.
  std::map<std::string, std::pair<std::string, std::string>> files;  // key -> (path, hash)
  std::istringstream lines(fs::exists(run_dir / kRunInputFilesFile) ? ReadBytes(run_dir / kRunInputFilesFile) : "");
  for (std::string line; std::getline(lines, line);) {
    if (line.empty() || line[0] == '#' || line == "key,path,content_hash") continue;
    const auto first = line.find(','), last = line.rfind(',');
    if (first == std::string::npos || first == last)
      throw InputError((run_dir / kRunInputFilesFile).string() + ": line '" + line +
                       "': expected key,path,content_hash");
    files[line.substr(0, first)] = {line.substr(first + 1, last - first - 1), line.substr(last + 1)};
  }
  for (RunInput& input : inputs) {
    const auto file = files.find(input.key);
    if (file == files.end()) continue;
    input.value = "content " + file->second.second;
    input.shown = file->second.first + " (content hash " + file->second.second + ")";
  }
  return inputs;
}

std::vector<InputDifference> DifferingInputs(const std::vector<RunInput>& a, const std::vector<RunInput>& b) {
  std::vector<InputDifference> out;
  auto find = [](const std::vector<RunInput>& inputs, const std::string& key) {
    return std::find_if(inputs.begin(), inputs.end(), [&](const RunInput& i) { return i.key == key; });
  };
  for (const RunInput& in_a : a) {
    const auto in_b = find(b, in_a.key);
    if (in_b == b.end()) out.push_back({in_a.key, in_a.shown, "(absent)"});
    else if (in_b->value != in_a.value) out.push_back({in_a.key, in_a.shown, in_b->shown});
  }
  for (const RunInput& in_b : b)
    if (find(a, in_b.key) == a.end()) out.push_back({in_b.key, "(absent)", in_b.shown});
  return out;
}

}  // namespace simchair
