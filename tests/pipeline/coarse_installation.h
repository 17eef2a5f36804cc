// Test helper: the reference installation with coarse numerical settings
// (coarser rubber meshes, fewer increments and load points, two speeds), so
// that the whole chain runs in seconds. Written into `dir` with absolute
// pull-test paths; `edits` are further (from, to) text replacements.
#pragma once

#include <filesystem>
#include <fstream>
#include <string>
#include <utility>
#include <vector>

namespace simchair::testing {

inline std::string ReplaceOnce(std::string text, const std::string& from, const std::string& to) {
  const auto at = text.find(from);
  if (at == std::string::npos) throw std::runtime_error("coarse installation: '" + from + "' not in the text");
  return text.replace(at, from.size(), to);
}

inline std::filesystem::path WriteCoarseInstallation(const std::filesystem::path& dir,
                                                     const std::vector<std::pair<std::string, std::string>>& edits = {}) {
  const std::string reference_dir = std::string(SIMCHAIR_SOURCE_DIR) + "/data/reference/";
  std::ifstream in(reference_dir + "saloberkopf-like.toml");
  std::string text{std::istreambuf_iterator<char>(in), std::istreambuf_iterator<char>()};
  text = ReplaceOnce(text, "\"pulltest/liner-pulltest.csv\"", "\"" + reference_dir + "pulltest/liner-pulltest.csv\"");
  text = ReplaceOnce(text, "\"pulltest/pulltest-geometry.toml\"",
                     "\"" + reference_dir + "pulltest/pulltest-geometry.toml\"");
  text = ReplaceOnce(text, "speeds = [1.4, 1.8, 2.2, 2.6, 2.8]", "speeds = [2.2, 2.6]");
  text = ReplaceOnce(text, "load_points = 31", "load_points = 7");
  // Frictionless, coarse rubber models: these tests check the pipeline, not
  // the rubber solver (tests/fe has those), and frictional contact costs ~10x.
  text = ReplaceOnce(text, "friction = 0.5                # rubber on steel                   (assumed)", "friction = 0.0");
  text = ReplaceOnce(text, "friction = 0.5                # (assumed)", "friction = 0.0");
  // The reference's [hold_down_ring.model] (the insert pressed to 65 %) gives
  // way to the coarse inline model below, at the default 40 %.
  if (const auto block = text.find("[hold_down_ring.model]\n"); block != std::string::npos)
    text.erase(block, text.find("\n[", block) + 1 - block);
  text = ReplaceOnce(text, "rubber = \"hold_down_rubber\"",
                     "rubber = \"hold_down_rubber\"\nmodel = { element_size = 0.0125, contact_element_size = 0.005, "
                     "depth_increments = 5 }");
  text = ReplaceOnce(text, "thickness = 0.020             # m, rubber sleeve around the ring tube (assumed)",
                     "thickness = 0.020\nmodel = { element_size = 0.01, contact_element_size = 0.004, "
                     "depth_increments = 5 }");
  for (const auto& [from, to] : edits) text = ReplaceOnce(text, from, to);
  std::filesystem::create_directories(dir);
  const std::filesystem::path file = dir / "installation.toml";
  std::ofstream(file) << text;
  return file;
}

}  // namespace simchair::testing
