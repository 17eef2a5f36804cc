// Golden files (deal.II's way: output checked in beside the test, compared
// with a stated tolerance): one switch and one writer for every regression
// test. SIMCHAIR_UPDATE_GOLDEN=1 in the environment makes a test rewrite its
// golden file from this run instead of comparing -- a change of golden
// numbers is a reviewed commit that says why.
#pragma once

#include <cstdlib>
#include <filesystem>
#include <fstream>
#include <stdexcept>
#include <string>

namespace simchair::testing {

inline bool UpdatingGoldenFiles() { return std::getenv("SIMCHAIR_UPDATE_GOLDEN") != nullptr; }

// Writes the whole text, or throws naming the file (a half-written golden
// file is never left: written to a temporary name, then renamed).
inline void WriteGoldenFile(const std::filesystem::path& file, const std::string& text) {
  std::filesystem::create_directories(file.parent_path());
  const std::filesystem::path tmp = file.string() + ".tmp";
  {
    std::ofstream out(tmp, std::ios::binary);
    out << text;
    if (!out) throw std::runtime_error("cannot write golden file " + tmp.string());
  }
  std::filesystem::rename(tmp, file);
}

}  // namespace simchair::testing
