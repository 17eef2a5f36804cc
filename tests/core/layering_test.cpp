// The layers' one-way data flow, checked on the sources: a file in a layer
// includes only its own layer and the layers before it
// (core -> meshes -> fe -> characteristics -> dynamics -> stages -> pipeline
// -> python), and no product layer includes the test-only peers (peers/, last).
#include <gtest/gtest.h>

#include <filesystem>
#include <fstream>
#include <map>
#include <regex>
#include <string>
#include <vector>

namespace {

namespace fs = std::filesystem;

TEST(Layering, NoLayerIncludesAHigherOne) {
  const std::vector<std::string> layers = {"core",     "meshes", "fe",       "characteristics",
                                           "dynamics", "stages", "pipeline", "python", "peers"};
  const std::regex include(R"(#include\s+"([a-z_]+)/)");
  int files = 0;
  for (std::size_t rank = 0; rank < layers.size(); ++rank) {
    for (const auto& entry : fs::recursive_directory_iterator(fs::path(SIMCHAIR_SOURCE_DIR) / layers[rank])) {
      const std::string ext = entry.path().extension().string();
      if (ext != ".h" && ext != ".cpp") continue;
      ++files;
      std::ifstream in(entry.path());
      std::string line;
      for (int number = 1; std::getline(in, line); ++number) {
        std::smatch m;
        if (!std::regex_search(line, m, include)) continue;
        const auto it = std::find(layers.begin(), layers.end(), m[1].str());
        if (it == layers.end()) continue;  // "simchair/version.h", "tests/..."
        EXPECT_LE(static_cast<std::size_t>(it - layers.begin()), rank)
            << entry.path().string() << ":" << number << ": " << layers[rank] << " includes " << m[1].str();
      }
    }
  }
  EXPECT_GT(files, 20);
}

// A header whose comment says "Internal to <layer>" (Ceres's internal/, the
// layer's own machinery) is included by no product file of another layer;
// the layers above use the layer's other headers. Tests may include it.
TEST(Layering, NoLayerIncludesAnotherLayersInternalHeader) {
  const std::vector<std::string> layers = {"core",     "meshes", "fe",       "characteristics",
                                           "dynamics", "stages", "pipeline", "python", "peers"};
  const std::regex marker(R"(^// Internal to ([a-z]+))");
  std::map<std::string, std::string> internal;  // "fe/sparse_solvers.h" -> "fe"
  for (const std::string& layer : layers)
    for (const auto& entry : fs::directory_iterator(fs::path(SIMCHAIR_SOURCE_DIR) / layer)) {
      if (entry.path().extension() != ".h") continue;
      std::ifstream in(entry.path());
      std::string line;
      for (int n = 0; n < 30 && std::getline(in, line); ++n) {
        std::smatch m;
        if (std::regex_search(line, m, marker)) {
          EXPECT_EQ(m[1].str(), layer) << entry.path().string() << ": marked internal to another layer";
          internal[layer + "/" + entry.path().filename().string()] = layer;
          break;
        }
      }
    }
  EXPECT_GE(internal.size(), 10u);
  const std::regex include(R"re(#include\s+"([a-z_]+/[a-z0-9_]+\.h)")re");
  for (const std::string& layer : layers)
    for (const auto& entry : fs::recursive_directory_iterator(fs::path(SIMCHAIR_SOURCE_DIR) / layer)) {
      const std::string ext = entry.path().extension().string();
      if (ext != ".h" && ext != ".cpp") continue;
      std::ifstream in(entry.path());
      std::string line;
      for (int number = 1; std::getline(in, line); ++number) {
        std::smatch m;
        if (!std::regex_search(line, m, include)) continue;
        const auto it = internal.find(m[1].str());
        if (it == internal.end()) continue;
        EXPECT_EQ(it->second, layer) << entry.path().string() << ":" << number << ": includes " << it->first
                                     << ", internal to " << it->second << "/";
      }
    }
}

}  // namespace
