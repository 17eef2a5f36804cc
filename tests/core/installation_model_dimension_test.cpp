// [hold_down_ring.model] dimension and [guide_ring.cushion.model] dimension
// (issue 28): which indentation model the rubber stage builds
// (fe/indentation_model.h). Default 2, the planar section; 3 the hold-down
// insert's 3-D segment (issue 30), refused for the cushion, which stays 2-D;
// with it the keys segment_deg and [hold_down_ring] head_length.
#include <gtest/gtest.h>
#include <gmock/gmock.h>

#include <string>

#include "tests/core/reference_installation.h"

namespace simchair::installation_model_dimension_test {
namespace {

using ::testing::AllOf;
using ::testing::HasSubstr;

// The reference file with `lines` after the line `anchor`.
std::string WithLines(const std::string& anchor, const std::string& lines) {
  std::string text = testing::ReferenceInstallationText();
  const std::size_t at = text.find(anchor);
  EXPECT_NE(at, std::string::npos) << anchor;
  text.insert(at + anchor.size(), "\n" + lines + "\n");
  return text;
}

std::string WithInsertDimension(const std::string& value) {
  return WithLines("[hold_down_ring.model]", "dimension = " + value);
}
std::string WithCushionDimension(const std::string& value) {
  return WithLines("thickness = 0.020             # m, rubber sleeve around the ring tube (assumed)",
                   "[guide_ring.cushion.model]\ndimension = " + value);
}

TEST(InstallationModelDimension, DefaultIsThePlanarModel) {
  const Installation inst = LoadInstallation(testing::kReferenceInstallation);
  EXPECT_EQ(inst.hold_down_ring.model.dimension, 2);
  EXPECT_EQ(inst.guide_ring.model.dimension, 2);
}

TEST(InstallationModelDimension, ReadsTwo) {
  const Installation inst = ParseInstallation(WithInsertDimension("2"), testing::kReferenceInstallation);
  EXPECT_EQ(inst.hold_down_ring.model.dimension, 2);
  const Installation cushion = ParseInstallation(WithCushionDimension("2"),
                                                 testing::kReferenceInstallation);
  EXPECT_EQ(cushion.guide_ring.model.dimension, 2);
}

TEST(InstallationModelDimension, ReadsThreeForTheInsertAndRefusesItForTheCushion) {
  const Installation inst = ParseInstallation(WithInsertDimension("3"), testing::kReferenceInstallation);
  EXPECT_EQ(inst.hold_down_ring.model.dimension, 3);
  EXPECT_DOUBLE_EQ(inst.hold_down_ring.model.segment_deg, 5.0);
  EXPECT_DOUBLE_EQ(inst.hold_down_ring.head_length_m, 0.0);
  EXPECT_THAT(testing::InstallationErrorOf(WithCushionDimension("3")),
              AllOf(HasSubstr("guide_ring.cushion.model.dimension"), HasSubstr("got 3"), HasSubstr("expected 2")));
}

TEST(InstallationModelDimension, SegmentAndHeadLengthAreReadAndChecked) {
  const Installation inst = ParseInstallation(
      WithLines("[hold_down_ring.model]", "dimension = 3\nsegment_deg = 4.0"), testing::kReferenceInstallation);
  EXPECT_DOUBLE_EQ(inst.hold_down_ring.model.segment_deg, 4.0);
  for (const char* bad : {"0.0", "-1.0", "30.5"})
    EXPECT_THAT(testing::InstallationErrorOf(WithLines("[hold_down_ring.model]", std::string("segment_deg = ") + bad)),
                AllOf(HasSubstr("saloberkopf-like.toml"), HasSubstr("hold_down_ring.model.segment_deg"),
                      HasSubstr(std::string("got ") + (bad[0] == '0' ? "0" : bad[0] == '-' ? "-1" : "30.5"))));
  const std::string anchor = "friction = 0.5                # rubber on steel                   (assumed)";
  const Installation capsule = ParseInstallation(WithLines(anchor, "head_length = 0.05"), testing::kReferenceInstallation);
  EXPECT_DOUBLE_EQ(capsule.hold_down_ring.head_length_m, 0.05);
  // The segment's arc at the reference's insert radius 2.4986 m over 5 deg: 0.218 m.
  for (const char* bad : {"-0.01", "0.25"})
    EXPECT_THAT(testing::InstallationErrorOf(WithLines(anchor, std::string("head_length = ") + bad)),
                AllOf(HasSubstr("hold_down_ring.head_length"), HasSubstr(std::string("got ") + bad),
                      HasSubstr("0.218")));
}

TEST(InstallationModelDimension, SweepIsArcOrStraight) {
  EXPECT_EQ(ParseInstallation(WithInsertDimension("3"), testing::kReferenceInstallation).hold_down_ring.model.sweep,
            "arc");
  const Installation straight = ParseInstallation(
      WithLines("[hold_down_ring.model]", "dimension = 3\nsweep = \"straight\""), testing::kReferenceInstallation);
  EXPECT_EQ(straight.hold_down_ring.model.sweep, "straight");
  EXPECT_THAT(testing::InstallationErrorOf(WithLines("[hold_down_ring.model]", "sweep = \"helix\"")),
              AllOf(HasSubstr("saloberkopf-like.toml"), HasSubstr("hold_down_ring.model.sweep"),
                    HasSubstr("got \"helix\""), HasSubstr("expected \"arc\"")));
  EXPECT_THAT(testing::InstallationErrorOf(WithLines("[hold_down_ring.model]", "sweep = 3")),
              AllOf(HasSubstr("hold_down_ring.model.sweep"), HasSubstr("expected a string")));
}

TEST(InstallationModelDimension, RefusesOtherValuesAndTypes) {
  EXPECT_THAT(testing::InstallationErrorOf(WithInsertDimension("1")),
              AllOf(HasSubstr("hold_down_ring.model.dimension"), HasSubstr("got 1"), HasSubstr("expected 2")));
  EXPECT_THAT(testing::InstallationErrorOf(WithInsertDimension("4")),
              AllOf(HasSubstr("hold_down_ring.model.dimension"), HasSubstr("got 4"), HasSubstr("or 3")));
  EXPECT_THAT(testing::InstallationErrorOf(WithInsertDimension("2.0")),
              AllOf(HasSubstr("hold_down_ring.model.dimension"), HasSubstr("expected an integer")));
}

}  // namespace
}  // namespace simchair::installation_model_dimension_test
