// What a run was computed from, kept in its directory (issue 29), so that
// `simchair compare A B` can name the inputs that differ key by key:
//
//   DIR/installation.toml   the installation file as run, byte for byte
//   DIR/input_files.csv     each file a key names (the pull test): key, path,
//                           content hash (core/content_hash.h, FNV-1a 64)
//
// `simchair run` writes both before its stages run; a run directory of an
// older simchair has neither and compare says so.
#pragma once

#include <filesystem>
#include <optional>
#include <string>
#include <vector>

#include "core/installation.h"

namespace simchair {

inline constexpr const char* kRunInstallationFile = "installation.toml";
inline constexpr const char* kRunInputFilesFile = "input_files.csv";

void WriteRunInputs(const Installation& installation, const std::filesystem::path& run_dir);

// One input of a run: a dotted key (load cases by id, `load_cases[6].total_mass`)
// and its value as TOML writes it; a file key's value is its content hash.
struct RunInput {
  std::string key;
  std::string value;    // what is compared
  std::string shown;    // what is printed (a file: path and hash)
};

// The run's inputs in file order; nullopt when the directory has no
// installation.toml (a run of an older simchair). InputError for a file that
// is there but unreadable.
std::optional<std::vector<RunInput>> ReadRunInputs(const std::filesystem::path& run_dir);

struct InputDifference {
  std::string key;
  std::string a, b;  // shown values; "(absent)" where one file lacks the key
};

std::vector<InputDifference> DifferingInputs(const std::vector<RunInput>& a, const std::vector<RunInput>& b);

}  // namespace simchair
