#include "stages/stage_stamp.h"

#include <algorithm>
#include <fstream>
#include <nlohmann/json.hpp>

#include "core/atomic_file.h"
#include "simchair/version.h"

namespace simchair {

std::optional<StageStamp> ReadStageStamp(const std::filesystem::path& stage_dir) {
  std::ifstream in(stage_dir / kStageStampFile);
  if (!in) return std::nullopt;
  try {
    const nlohmann::json j = nlohmann::json::parse(in);
    StageStamp stamp;
    stamp.stage = j.at("stage").get<std::string>();
    stamp.input_hash = j.at("input_hash").get<std::string>();
    stamp.version = j.at("version").get<std::string>();
    stamp.files = j.at("files").get<std::vector<std::string>>();
    stamp.elapsed_s = j.value("elapsed_s", 0.0);
    return stamp;
  } catch (const nlohmann::json::exception&) {
    return std::nullopt;  // a damaged stamp only means the stage reruns
  }
}

void WriteStageStamp(const std::filesystem::path& stage_dir, const StageStamp& stamp) {
  const nlohmann::json j = {{"stage", stamp.stage},     {"input_hash", stamp.input_hash},
                            {"version", stamp.version}, {"files", stamp.files},
                            {"elapsed_s", stamp.elapsed_s}};
  WriteFileAtomically(stage_dir / kStageStampFile, j.dump(2) + "\n");
}

bool StageIsCurrent(const std::filesystem::path& stage_dir, const std::string& input_hash) {
  const std::optional<StageStamp> stamp = ReadStageStamp(stage_dir);
  if (!stamp || stamp->input_hash != input_hash || stamp->version != kVersion) return false;
  return std::all_of(stamp->files.begin(), stamp->files.end(),
                     [&](const std::string& f) { return std::filesystem::is_regular_file(stage_dir / f); });
}

std::vector<std::string> FilesIn(const std::filesystem::path& dir) {
  std::vector<std::string> files;
  std::error_code ec;
  for (const auto& entry : std::filesystem::recursive_directory_iterator(dir, ec)) {
    if (!entry.is_regular_file()) continue;
    const std::string name = std::filesystem::relative(entry.path(), dir).string();
    if (name == kStageStampFile || name.find(".tmp.") != std::string::npos) continue;
    files.push_back(name);
  }
  std::sort(files.begin(), files.end());
  return files;
}

}  // namespace simchair
