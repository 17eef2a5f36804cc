// Files and directories the user names on the command line or in a file:
// read whole only when they are regular files of a sane size (`check
// /dev/urandom` read for 100 s into 15.8 GB; a directory gave
// "basic_filebuf::underflow"), and output directories made or refused with a
// plain message instead of a filesystem exception.
#pragma once

#include <cstdint>
#include <filesystem>
#include <string>

namespace simchair {

// Largest input file of each kind (bytes): an installation or grid TOML, a
// pull-test CSV, a table (a --full-timeseries passage is ~140 MB).
inline constexpr std::uintmax_t kMaxTomlFileBytes = std::uintmax_t{16} << 20;
inline constexpr std::uintmax_t kMaxCsvFileBytes = std::uintmax_t{64} << 20;
inline constexpr std::uintmax_t kMaxTableFileBytes = std::uintmax_t{1} << 30;

// The whole content of `file`. InputError naming the file and `what` it
// should be ("the installation file") when it is missing, not a regular file
// (a directory, a device, a pipe) or larger than `max_bytes`.
std::string ReadUserFile(const std::filesystem::path& file, const std::string& what, std::uintmax_t max_bytes);

// Creates `dir` (and its parents) if absent. InputError naming `option`
// ("--out") and the directory when it names something that is not a
// directory, cannot be created, or is not writable.
void PrepareOutputDirectory(const std::filesystem::path& dir, const std::string& option);

}  // namespace simchair
