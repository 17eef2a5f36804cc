// The checks of the parameter types, once per type (core/parameter_checks.h,
// issue 28): the reference installation's values pass; a bad value is named
// by its key with the reader's words, and the installation reader reports
// exactly that message with the file and the table's path (one check, two
// front ends); what the rubber stage used to check again (the offsets given
// twice) is now the reader's, at load time.
#include "core/parameter_checks.h"

#include <gtest/gtest.h>
#include <gmock/gmock.h>

#include <cmath>
#include <limits>
#include <string>

#include "core/error.h"
#include "tests/core/reference_installation.h"

namespace simchair::parameter_checks_test {
namespace {

using ::testing::HasSubstr;

std::string ValidateError(const std::function<void()>& validate) {
  try {
    validate();
  } catch (const InputError& e) {
    return e.what();
  }
  ADD_FAILURE() << "expected an InputError";
  return {};
}

std::string Edited(const std::string& from, const std::string& to) {
  std::string text = testing::ReferenceInstallationText();
  const std::size_t at = text.find(from);
  EXPECT_NE(at, std::string::npos) << from;
  return text.replace(at, from.size(), to);
}

TEST(ParameterChecks, TheReferenceInstallationIsValid) {
  const Installation inst = LoadInstallation(testing::kReferenceInstallation);
  EXPECT_TRUE(IsValid(inst.hold_down_ring));
  EXPECT_TRUE(IsValid(inst.guide_ring));
  EXPECT_TRUE(IsValid(inst.guide_ring.steel));
  EXPECT_TRUE(IsValid(inst.hold_down_ring.model));
  for (const auto& [name, rubber] : inst.rubbers) EXPECT_TRUE(IsValid(rubber)) << name;
}

TEST(ParameterChecks, ValidateNamesTheTableTheKeyAndTheValue) {
  HoldDownRingParameters ring = LoadInstallation(testing::kReferenceInstallation).hold_down_ring;
  ring.insert_thickness_m = 0.0;
  EXPECT_FALSE(IsValid(ring));
  EXPECT_EQ(ValidateError([&] { Validate(ring, "hold_down_ring"); }),
            "hold_down_ring.insert_thickness: got 0, expected a positive number");
  ring.insert_thickness_m = std::numeric_limits<double>::quiet_NaN();  // a setter can give what TOML cannot
  EXPECT_THAT(ValidateError([&] { Validate(ring, "hold_down_ring"); }),
              HasSubstr("hold_down_ring.insert_thickness: got nan, expected a finite number"));
  ring.insert_thickness_m = 0.025;
  ring.model.depth_increments = 1;
  EXPECT_EQ(ValidateError([&] { Validate(ring, "hold_down_ring"); }),
            "hold_down_ring.model.depth_increments: got 1, expected an integer in 2..10000");
  ring.model.depth_increments = 10;
  ring.model.dimension = 3;
  EXPECT_THAT(ValidateError([&] { Validate(ring, "hold_down_ring"); }),
              HasSubstr("hold_down_ring.model.dimension: got 3, expected 2"));
}

// The reader's message is the check's, after the file's name.
TEST(ParameterChecks, TheReaderReportsTheChecksMessage) {
  const std::string file = testing::kReferenceInstallation.string() + ": ";
  EXPECT_EQ(testing::InstallationErrorOf(Edited("max_depth_fraction = 0.65", "max_depth_fraction = 0.95")),
            file + "hold_down_ring.model.max_depth_fraction: got 0.95, expected a fraction of the rubber thickness "
                   "below 0.9");
  EXPECT_EQ(testing::InstallationErrorOf(Edited("feet = 12 ", "feet = 2 ")),
            file + "guide_ring.steel.feet: got 2, expected an integer in 3..360");
  EXPECT_EQ(testing::InstallationErrorOf(Edited("arm_radius = 0.0445", "arm_radius = -0.0445")),
            file + "guide_ring.arm_radius: got -0.0445, expected a positive number");
}

TEST(ParameterChecks, AnOffsetGivenTwiceIsRefusedWhenTheFileIsRead) {
  const std::string text = Edited("thickness = 0.020 ", "thickness = 0.020\napproach_offsets = [0.0, 0.02, 0.0] #");
  EXPECT_EQ(testing::InstallationErrorOf(text), testing::kReferenceInstallation.string() +
                                                    ": guide_ring.cushion.approach_offsets: offset 0 m given twice");
}

}  // namespace
}  // namespace simchair::parameter_checks_test
