// Test helper: runs the simchair executable (or any shell command) and
// captures its exit status and combined output.
#pragma once

#include <sys/wait.h>

#include <gtest/gtest.h>
#include <unistd.h>

#include <array>
#include <cstdio>
#include <filesystem>
#include <fstream>
#include <iterator>
#include <sstream>
#include <string>

namespace simchair::testing {

// The parts as one string, through a stream: GCC 12 warns falsely
// (-Warray-bounds, -Wstringop-overflow) on chains of std::string operator+
// that start with a short literal.
template <typename... Parts>
std::string Concat(const Parts&... parts) {
  std::ostringstream s;
  (s << ... << parts);
  return s.str();
}

struct CommandResult {
  int exit_code = -1;
  std::string output;  // stdout and stderr
};

// A `simchair run` that wrote its results: 0, or 5 (pipeline/end_to_end_run.h
// kExitBeyondCurves) when a passage left a table's computed range -- which
// the coarse installation's LC6 does (its insert curve ends at 10 mm).
inline bool RunWroteItsResults(int exit_code) { return exit_code == 0 || exit_code == 5; }

inline CommandResult RunShell(const std::string& command) {
  CommandResult result;
  FILE* pipe = ::popen((command + " 2>&1").c_str(), "r");
  if (pipe == nullptr) return result;
  std::array<char, 4096> buffer;
  while (std::fgets(buffer.data(), buffer.size(), pipe) != nullptr) result.output += buffer.data();
  const int status = ::pclose(pipe);
  result.exit_code = WIFEXITED(status) ? WEXITSTATUS(status) : -1;
  return result;
}

inline CommandResult RunSimchair(const std::string& arguments) {
  return RunShell(Concat("'", SIMCHAIR_BINARY, "' ", arguments));
}

// The whole file as text ("" when it cannot be read: the caller's
// expectation on the content says what is missing).
inline std::string ReadTextFile(const std::filesystem::path& file) {
  std::ifstream in(file);
  return {std::istreambuf_iterator<char>(in), std::istreambuf_iterator<char>()};
}

// An empty directory for the running test alone: TMPDIR/PREFIX_PID_TESTNAME,
// so that tests run in parallel by ctest never share one.
inline std::filesystem::path FreshTestDirectory(const std::string& prefix) {
  const std::filesystem::path dir =
      std::filesystem::temp_directory_path() /
      Concat(prefix, "_", ::getpid(), "_", ::testing::UnitTest::GetInstance()->current_test_info()->name());
  std::filesystem::remove_all(dir);
  std::filesystem::create_directories(dir);
  return dir;
}

inline std::string SourcePath(const std::string& relative) { return Concat(SIMCHAIR_SOURCE_DIR, "/", relative); }

}  // namespace simchair::testing
