// `simchair check`: exit 0 and the per-load-case table on the reference;
// exit non-zero with the parser's message on bad input.
#include <gmock/gmock.h>
#include <gtest/gtest.h>

#include <filesystem>
#include <fstream>

#include "tests/pipeline/command_runner.h"

namespace simchair::check_command_test {
namespace {

using ::testing::AllOf;
using ::testing::HasSubstr;
using testing::RunSimchair;
using testing::SourcePath;

TEST(CheckCommand, ReferenceIsValidAndPrintsTheTable) {
  const auto result = RunSimchair("check " + SourcePath("data/reference/saloberkopf-like.toml"));
  EXPECT_EQ(result.exit_code, 0) << result.output;
  EXPECT_THAT(result.output, AllOf(HasSubstr("valid installation"), HasSubstr("phi_static_deg"),
                                   HasSubstr("chi_static_deg"), HasSubstr("phi0_deg"), HasSubstr("fully loaded chair")));
  // LC 6: 483.13 kg, symmetric payload -> phi_static 0, Table 1 phi0 0.00.
  EXPECT_THAT(result.output, HasSubstr("483.13"));
}

// Issue 14: the rings are placed on the wheel; check prints the positions
// and the contact angles derived from them (the reference: placed for -11 and
// 9 deg, data/reference/SOURCE.md).
TEST(CheckCommand, PrintsTheRingPlacesAndTheDerivedContactAngles) {
  const auto result = RunSimchair("check " + SourcePath("data/reference/saloberkopf-like.toml"));
  EXPECT_EQ(result.exit_code, 0) << result.output;
  EXPECT_THAT(result.output, AllOf(HasSubstr("hold-down ring: insert at r = 2.498556 m, z = -0.154381 m"),
                                   HasSubstr("normal 30.944 deg"), HasSubstr("lead-in 5 deg"),
                                   HasSubstr("contact angle -6.5000 deg (derived, nominal state)")));
  EXPECT_THAT(result.output, AllOf(HasSubstr("guide ring: tube centre line at r = 2.242328 m, z = -0.904563 m"),
                                   HasSubstr("contact angle 9.0000 deg (derived, nominal state)")));
}

TEST(CheckCommand, BadFileExitsNonZeroWithTheMessage) {
  const auto dir = std::filesystem::temp_directory_path() / "simchair_check_test";
  std::filesystem::create_directories(dir);
  std::ifstream in(SourcePath("data/reference/saloberkopf-like.toml"));
  std::string text{std::istreambuf_iterator<char>(in), std::istreambuf_iterator<char>()};
  text.replace(text.find("mass = 14.0"), 11, "mass = -1.0");
  // Keep the pull-test paths valid from the temporary directory.
  text.replace(text.find("\"pulltest/liner"), 15, testing::Concat("\"", SourcePath("data/reference/pulltest/liner")));
  text.replace(text.find("\"pulltest/pulltest-geometry"), 27,
               testing::Concat("\"", SourcePath("data/reference/pulltest/pulltest-geometry")));
  std::ofstream(dir / "bad.toml") << text;
  const auto result = RunSimchair("check " + (dir / "bad.toml").string());
  EXPECT_EQ(result.exit_code, 2);
  EXPECT_THAT(result.output, AllOf(HasSubstr("bad.toml"), HasSubstr("grip.mass"), HasSubstr("-1"),
                                   HasSubstr("expected a positive number")));
  const auto missing = RunSimchair("check " + (dir / "absent.toml").string());
  EXPECT_NE(missing.exit_code, 0);
  EXPECT_THAT(missing.output, HasSubstr("absent.toml"));
  std::filesystem::remove_all(dir);
}

TEST(CheckCommand, HelpListsEveryCommand) {
  const auto result = RunSimchair("--help");
  EXPECT_EQ(result.exit_code, 0);
  for (const char* command : {"check", "ring", "rubber", "fit-liner", "combine", "simulate", "run", "compare", "sweep",
                              "sensitivity"})
    EXPECT_THAT(result.output, HasSubstr(command));
}

}  // namespace
}  // namespace simchair::check_command_test

namespace simchair::check_command_issue27_test {
namespace {

using ::testing::HasSubstr;
using testing::RunSimchair;
using testing::SourcePath;

// Issue 27: with the entry-swing envelope, load case 4's other turning point
// (+10.5 deg) reaches the guide ring's 9 deg; check says so, and whether the
// ring's lead-in starts it clear.
TEST(CheckCommand, WarnsWhenAnEntrySwingReachesARingsContactAngle) {
  const auto dir = std::filesystem::temp_directory_path() / "simchair_check_issue27_test";
  std::filesystem::create_directories(dir);
  std::ifstream in(SourcePath("data/reference/saloberkopf-like.toml"));
  std::string text{std::istreambuf_iterator<char>(in), std::istreambuf_iterator<char>()};
  text.replace(text.find("\"pulltest/liner"), 15, testing::Concat("\"", SourcePath("data/reference/pulltest/liner")));
  text.replace(text.find("\"pulltest/pulltest-geometry"), 27,
               testing::Concat("\"", SourcePath("data/reference/pulltest/pulltest-geometry")));
  text.replace(text.find("entry_swing_phases = 0"), 22, "entry_swing_phases = 16");
  std::ofstream(dir / "envelope.toml") << text;
  const auto result = RunSimchair("check " + (dir / "envelope.toml").string());
  EXPECT_EQ(result.exit_code, 0) << result.output;
  EXPECT_THAT(result.output, HasSubstr("load case 4: its entry swing reaches phi = +10.5"));
  EXPECT_THAT(result.output, HasSubstr("past the guide ring's contact angle +8.6"));  // 9 deg nominal, 8.6 before the lift
  EXPECT_THAT(result.output, HasSubstr("load case 5: its entry swing reaches phi = -8.48"));
  EXPECT_THAT(result.output, HasSubstr("at the entry (A not yet lifted)"));
  // Table 1's phi0 alone (no envelope) reaches neither ring.
  const auto single = RunSimchair("check " + SourcePath("data/reference/saloberkopf-like.toml"));
  EXPECT_EQ(single.exit_code, 0);
  EXPECT_EQ(single.output.find("its entry swing reaches"), std::string::npos) << single.output;
  std::filesystem::remove_all(dir);
}

}  // namespace
}  // namespace simchair::check_command_issue27_test
