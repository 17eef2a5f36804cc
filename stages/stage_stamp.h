// The record a stage leaves in its output directory (stage.json): the hash of
// everything it read and the files it wrote. A rerun whose inputs hash to the
// same value, with every file still present, reuses the stage instead of
// recomputing it; a different hash, a missing file or --force reruns it.
#pragma once

#include <filesystem>
#include <optional>
#include <string>
#include <vector>

namespace simchair {

struct StageStamp {
  std::string stage;                     // "ring", "rubber", ...
  std::string input_hash;
  std::string version;
  std::vector<std::string> files;        // relative to the stage directory
  double elapsed_s = 0.0;                // wall time of the run that produced it
};

inline constexpr const char* kStageStampFile = "stage.json";

std::optional<StageStamp> ReadStageStamp(const std::filesystem::path& stage_dir);  // nullopt if absent/corrupt
void WriteStageStamp(const std::filesystem::path& stage_dir, const StageStamp& stamp);  // atomic

// True when stage_dir holds a stamp with this input hash and program version
// and every file it lists still exists.
bool StageIsCurrent(const std::filesystem::path& stage_dir, const std::string& input_hash);

// The regular files of a directory (relative names, sorted), for the stamp.
std::vector<std::string> FilesIn(const std::filesystem::path& dir);

}  // namespace simchair
