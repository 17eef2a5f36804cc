// [hold_down_ring] steel_stiffness (issue 26): the ring's steel behind the
// insert, N/m, optional with the reference's closed-form value, and a clear
// error for a value outside 1e6 .. 1e11 N/m or of the wrong type.
#include <gtest/gtest.h>
#include <gmock/gmock.h>

#include <string>

#include "tests/core/reference_installation.h"

namespace simchair::installation_steel_stiffness_test {
namespace {

using ::testing::AllOf;
using ::testing::HasSubstr;

std::string WithSteelStiffness(const std::string& value) {
  std::string text = testing::ReferenceInstallationText();
  const std::string anchor = "rubber = \"hold_down_rubber\"";
  const std::size_t at = text.find(anchor);
  EXPECT_NE(at, std::string::npos);
  text.insert(at, "steel_stiffness = " + value + "\n");
  return text;
}

TEST(InstallationSteelStiffness, DefaultIsTheReferenceClosedForm) {
  const Installation inst = LoadInstallation(testing::kReferenceInstallation);
  EXPECT_DOUBLE_EQ(inst.hold_down_ring.steel_stiffness_N_per_m, 4.0e7);
  EXPECT_DOUBLE_EQ(HoldDownRingParameters::kReferenceSteelStiffness_N_per_m, 4.0e7);
}

TEST(InstallationSteelStiffness, ReadsAValueInRange) {
  const Installation inst = ParseInstallation(WithSteelStiffness("2.5e8"), testing::kReferenceInstallation);
  EXPECT_DOUBLE_EQ(inst.hold_down_ring.steel_stiffness_N_per_m, 2.5e8);
}

TEST(InstallationSteelStiffness, RefusesValuesOutsideItsRange) {
  for (const char* bad : {"5e5", "1e12"}) {
    EXPECT_THAT(testing::InstallationErrorOf(WithSteelStiffness(bad)),
                AllOf(HasSubstr("saloberkopf-like.toml"), HasSubstr("hold_down_ring.steel_stiffness"),
                      HasSubstr("N/m"), HasSubstr("1e6 .. 1e11")))
        << bad;
  }
  EXPECT_THAT(testing::InstallationErrorOf(WithSteelStiffness("-4e7")),
              AllOf(HasSubstr("hold_down_ring.steel_stiffness"), HasSubstr("-4")));
  EXPECT_THAT(testing::InstallationErrorOf(WithSteelStiffness("\"stiff\"")),
              HasSubstr("hold_down_ring.steel_stiffness"));
}

}  // namespace
}  // namespace simchair::installation_steel_stiffness_test
