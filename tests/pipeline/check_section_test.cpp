// `simchair check` on the section A-A (issue 18): it prints the section's
// properties, and a designation the parser does not know is exit 2 naming the
// file and key before anything runs.
#include <gmock/gmock.h>
#include <gtest/gtest.h>

#include <filesystem>
#include <unistd.h>

#include "tests/pipeline/coarse_installation.h"
#include "tests/pipeline/command_runner.h"

namespace simchair::check_section_test {
namespace {

namespace fs = std::filesystem;
using ::testing::HasSubstr;

TEST(CheckSection, PrintsTheSectionAndRejectsAnUnknownDesignation) {
  const fs::path dir = fs::temp_directory_path() / ("simchair_check_aa_" + std::to_string(::getpid()));
  fs::remove_all(dir);
  const fs::path good = testing::WriteCoarseInstallation(dir / "good");
  const auto ok = testing::RunSimchair("check " + good.string());
  EXPECT_EQ(ok.exit_code, 0) << ok.output;
  EXPECT_THAT(ok.output, HasSubstr("section A-A: ROUND 70: A = 0.00384845 m^2"));
  const fs::path bad = testing::WriteCoarseInstallation(dir / "bad", {{"\"ROUND 70\"", "\"IPE 200\""}});
  const auto error = testing::RunSimchair("check " + bad.string());
  EXPECT_EQ(error.exit_code, 2) << error.output;
  EXPECT_THAT(error.output, HasSubstr(bad.string() + ": grip.section_aa.designation: designation \"IPE 200\""));
  fs::remove_all(dir);
}

}  // namespace
}  // namespace simchair::check_section_test
