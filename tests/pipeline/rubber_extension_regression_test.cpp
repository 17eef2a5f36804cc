// `simchair run` extends a rubber curve itself (issue 26): the coarse insert
// asked for 20 % of its thickness (5 mm), which load case 6 at 2.6 m/s presses
// past onto the steel; the run reruns the rubber stage deeper (0.2 -> 0.35 ->
// 0.5 of the thickness, the second round because the passage was still on the
// steel at 8.75 mm), recombines and resimulates, says so in the log and the
// report, and the passage ends inside the deeper curve: within its curves,
// not on the steel, exit 0. Slow (three coarse rubber stages, ~20 s).
#include <gmock/gmock.h>
#include <gtest/gtest.h>

#include <filesystem>
#include <fstream>
#include <nlohmann/json.hpp>
#include <unistd.h>

#include "core/error.h"
#include "core/spring_table.h"
#include "pipeline/end_to_end_run.h"
#include "pipeline/rubber_extension.h"
#include "stages/table_contract.h"
#include "tests/pipeline/coarse_installation.h"
#include "tests/pipeline/command_runner.h"

namespace simchair {
namespace {

namespace fs = std::filesystem;
using ::testing::HasSubstr;
using testing::ReadTextFile;
using testing::RunSimchair;

TEST(RubberExtension, RunRerunsTheRubberDeeperWhenAPassageIsOnTheSteel) {
  const fs::path root = fs::temp_directory_path() / ("simchair_rubber_extension_" + std::to_string(::getpid()));
  fs::remove_all(root);
  const fs::path file = testing::WriteCoarseInstallation(
      root / "design", {{"model = { element_size = 0.0125,", "model = { max_depth_fraction = 0.2, element_size = 0.0125,"},
                        // A stiffer insert than the reference's calibrated one (issue 30): the
                        // 80 mm contact length assumed before, which this scenario was made with.
                        {"contact_length = 0.018 ", "contact_length = 0.080 "}});
  const fs::path out = root / "out";
  const auto run = RunSimchair("run " + file.string() + " --out " + out.string() + " --load-cases 6 --speeds 2.6 --jobs 2");
  ASSERT_EQ(run.exit_code, 0) << run.output;
  EXPECT_THAT(run.output, HasSubstr("on the steel of the hold_down_ring"));
  EXPECT_THAT(run.output, HasSubstr("rerunning the rubber stage: hold_down_ring.model.max_depth_fraction 0.2 -> 0.35"));
  EXPECT_THAT(run.output, HasSubstr("rubber curve extended (rerun 2 of at most 2): hold_down_ring.model."
                                    "max_depth_fraction 0.35 -> 0.5"));
  EXPECT_THAT(ReadTextFile(out / "report" / "index.html"), HasSubstr("The run extended rubber curves itself"));
  // The tables the passage read are the deeper curve's: 0.5 x 25 mm.
  const SpringTable insert = ReadSpringTable(out / "rubber" / HoldDownInsertContract().file,
                                             HoldDownInsertContract().ReadOptions());
  EXPECT_NEAR(insert.Column("depth_m").maxCoeff(), 0.0125, 1e-9);
  const SpringTable hold_down = ReadSpringTable(out / "combine" / HoldDownRingContract().file,
                                                HoldDownRingContract().ReadOptions());
  ASSERT_NE(hold_down.metadata.Find("steel_from_depth_m"), nullptr);
  EXPECT_NEAR(std::stod(*hold_down.metadata.Find("steel_from_depth_m")), 0.0125, 1e-9);
  // The passage ends inside the rubber: neither off a table nor on the steel.
  std::ifstream in(out / "simulate" / "lc6_v2.60" / "summary.json");
  const nlohmann::json j = nlohmann::json::parse(in);
  EXPECT_TRUE(j.at("within_curves").get<bool>());
  EXPECT_TRUE(j.at("on_the_steel").empty()) << j.at("on_the_steel");
  fs::remove_all(root);
}

TEST(RubberExtension, NothingToExtendAtTheMaximumOrOffTheSteel) {
  // The reference's insert is computed to the maximum (issue 30): a design computed to 65 %.
  const fs::path root = fs::temp_directory_path() / ("simchair_rubber_extension_65_" + std::to_string(::getpid()));
  fs::remove_all(root);
  const Installation inst = LoadInstallation(testing::WriteCoarseInstallation(
      root, {{"model = { element_size = 0.0125,", "model = { max_depth_fraction = 0.65, element_size = 0.0125,"}}));
  ASSERT_DOUBLE_EQ(inst.hold_down_ring.model.max_depth_fraction, 0.65);
  SummaryRow row;
  row.load_case_id = 6;
  row.speed_m_per_s = 12.0;
  EXPECT_TRUE(RubberExtensionsNeeded(inst, {row}).empty());  // not on the steel
  row.hold_down_ring_on_steel_m = 0.018;
  const std::vector<RubberExtension> e = RubberExtensionsNeeded(inst, {row});
  ASSERT_EQ(e.size(), 1u);
  EXPECT_EQ(e[0].model_key, "hold_down_ring.model");
  EXPECT_DOUBLE_EQ(e[0].from_fraction, 0.65);
  EXPECT_DOUBLE_EQ(e[0].to_fraction, kMaximumExtendedDepthFraction);  // 0.65 + 18/25, capped
  Installation at_maximum = inst;
  at_maximum.hold_down_ring.model.max_depth_fraction = kMaximumExtendedDepthFraction;
  EXPECT_TRUE(RubberExtensionsNeeded(at_maximum, {row}).empty());
  // The deeper installation is the file's with the key set.
  const Installation deeper = ExtendedInstallation(inst, e);
  EXPECT_DOUBLE_EQ(deeper.hold_down_ring.model.max_depth_fraction, kMaximumExtendedDepthFraction);
  EXPECT_DOUBLE_EQ(deeper.guide_ring.model.max_depth_fraction, inst.guide_ring.model.max_depth_fraction);
  // An installation that is not its file's (a study level in memory) is refused.
  const std::string text = ReadTextFile(inst.source);
  const std::string from = "max_depth_fraction = 0.65";
  ASSERT_NE(text.find(from), std::string::npos);
  const Installation edited =
      ParseInstallation(std::string(text).replace(text.find(from), from.size(), "max_depth_fraction = 0.6"), inst.source);
  EXPECT_THROW(ExtendedInstallation(edited, e), InputError);
  fs::remove_all(root);
}

}  // namespace
}  // namespace simchair
