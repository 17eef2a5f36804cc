// The layers' one-way data flow, checked on the sources: a file in a layer
// includes only its own layer and the layers before it
// (core -> meshes -> fe -> characteristics -> dynamics -> stages -> pipeline), and no
// product layer includes the test-only peers (peers/, last).
#include <gtest/gtest.h>

#include <filesystem>
#include <fstream>
#include <regex>
#include <string>
#include <vector>

namespace {

namespace fs = std::filesystem;

TEST(Layering, NoLayerIncludesAHigherOne) {
  const std::vector<std::string> layers = {"core",     "meshes", "fe",       "characteristics",
                                           "dynamics", "stages", "pipeline", "peers"};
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

}  // namespace
