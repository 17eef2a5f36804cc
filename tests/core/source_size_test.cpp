// The size rules of the code (issue 16, docs/architecture.md "Size"): no
// source file of a product or peer folder over 400 lines and no function
// over 80, unless the comment above it says why, on a line starting
// "// Long function:". A function is found the way clang-format lays it out:
// its signature starts in column 0 and its body ends at the next "}" in
// column 0 (functions inside a class body are not counted).
#include <gtest/gtest.h>

#include <filesystem>
#include <fstream>
#include <map>
#include <regex>
#include <set>
#include <string>
#include <vector>

namespace simchair::source_size_test {
namespace {

namespace fs = std::filesystem;

constexpr int kMaximumFileLines = 400;
constexpr int kMaximumFunctionLines = 80;

std::vector<std::string> Lines(const fs::path& file) {
  std::ifstream in(file);
  std::vector<std::string> lines;
  for (std::string line; std::getline(in, line);) lines.push_back(line);
  return lines;
}

bool StartsADefinition(const std::string& line) {
  static const std::regex not_a_function(
      R"(^(\s|#|//|\}|namespace|using|struct|class|template|enum|static_assert|extern|typedef|inline constexpr|constexpr))");
  return !line.empty() && line.find('(') != std::string::npos && !std::regex_search(line, not_a_function);
}

bool HasReason(const std::vector<std::string>& lines, std::size_t first) {
  for (std::size_t i = first; i > 0 && lines[i - 1].rfind("//", 0) == 0; --i)
    if (lines[i - 1].rfind("// Long function:", 0) == 0) return true;
  return false;
}

struct Finding {
  std::string where;  // file:line: signature
  std::string name;   // folder/file.cpp:Function
  int lines;
};

// Functions over the limit that wait to be split into named steps, with their
// length when listed: the list may only shrink (a listed function that grows,
// or no longer needs its entry, fails the test too).
const std::map<std::string, int>& WaitingToBeSplit() {
  static const std::map<std::string, int> functions = {};  // none since issue 16
  return functions;
}

std::string FunctionName(const fs::path& file, const std::string& signature) {
  const std::string head = signature.substr(0, signature.find('('));
  const std::size_t space = head.find_last_of(" *&");
  const std::string folder = file.parent_path().filename().string();
  return folder + "/" + file.filename().string() + ":" + (space == std::string::npos ? head : head.substr(space + 1));
}

// Functions longer than kMaximumFunctionLines without a reason.
std::vector<Finding> LongFunctions(const fs::path& file) {
  const std::vector<std::string> lines = Lines(file);
  std::vector<Finding> found;
  for (std::size_t i = 0; i < lines.size(); ++i) {
    if (!StartsADefinition(lines[i])) continue;
    std::size_t open = i;
    while (open < lines.size() && lines[open].find('{') == std::string::npos &&
           lines[open].find(';') == std::string::npos)
      ++open;
    if (open == lines.size() || lines[open].find('{') == std::string::npos) continue;
    int depth = 0;
    for (const char c : lines[open]) depth += c == '{' ? 1 : c == '}' ? -1 : 0;
    if (depth <= 0) continue;  // a one-line body
    std::size_t close = open + 1;
    while (close < lines.size() && lines[close] != "}") ++close;
    const int length = static_cast<int>(close - i + 1);
    if (length > kMaximumFunctionLines && !HasReason(lines, i))
      found.push_back({file.string() + ":" + std::to_string(i + 1) + ": " + lines[i].substr(0, 80),
                       FunctionName(file, lines[i]), length});
    i = close;
  }
  return found;
}

std::vector<fs::path> Sources() {
  std::vector<fs::path> files;
  for (const char* folder :
       {"core", "meshes", "fe", "characteristics", "dynamics", "stages", "pipeline", "python", "peers"})
    for (const auto& entry : fs::recursive_directory_iterator(fs::path(SIMCHAIR_SOURCE_DIR) / folder)) {
      const std::string ext = entry.path().extension().string();
      if (ext == ".h" || ext == ".cpp") files.push_back(entry.path());
    }
  return files;
}

TEST(SourceSize, NoFileOverFourHundredLines) {
  const std::vector<fs::path> files = Sources();
  ASSERT_GT(files.size(), 100u);
  for (const fs::path& file : files) {
    const std::size_t n = Lines(file).size();
    EXPECT_LE(n, static_cast<std::size_t>(kMaximumFileLines)) << file.string() << ": " << n << " lines";
  }
}

TEST(SourceSize, NoFunctionOverEightyLinesWithoutAReason) {
  std::set<std::string> listed_and_found;
  for (const fs::path& file : Sources())
    for (const Finding& f : LongFunctions(file)) {
      const auto listed = WaitingToBeSplit().find(f.name);
      if (listed != WaitingToBeSplit().end()) {
        listed_and_found.insert(f.name);
        EXPECT_LE(f.lines, listed->second) << f.where << ": listed as waiting to be split at " << listed->second
                                           << " lines, it grew to " << f.lines;
        continue;
      }
      ADD_FAILURE() << f.where << " ... (" << f.name << ") is " << f.lines << " lines (over "
                    << kMaximumFunctionLines
                    << "; split it into named steps, or say why not on a '// Long function:' line above it)";
    }
  for (const auto& [name, lines] : WaitingToBeSplit())
    EXPECT_TRUE(listed_and_found.count(name)) << name << " is listed as waiting to be split (" << lines
                                              << " lines) but is no longer over the limit: remove it from the list";
}

// The finder itself: a long function is found, a reason excuses it, a
// one-line body and a class member are not functions of the file.
TEST(SourceSize, TheFinderSeesALongFunction) {
  const fs::path file = fs::temp_directory_path() / "simchair_source_size_probe.cpp";
  {
    std::ofstream out(file);
    out << "int Short() { return 1; }\n\nint Long(int a) {\n";
    for (int i = 0; i < 90; ++i) out << "  a += " << i << ";\n";
    out << "  return a;\n}\n\n// Long function: a table of cards, read as the deck it writes.\nint Excused(int a) {\n";
    for (int i = 0; i < 90; ++i) out << "  a += " << i << ";\n";
    out << "  return a;\n}\n";
  }
  const std::vector<Finding> found = LongFunctions(file);
  fs::remove(file);
  ASSERT_EQ(found.size(), 1u);
  EXPECT_NE(found[0].where.find("int Long(int a)"), std::string::npos) << found[0].where;
  EXPECT_EQ(found[0].lines, 93);
}

}  // namespace
}  // namespace simchair::source_size_test
