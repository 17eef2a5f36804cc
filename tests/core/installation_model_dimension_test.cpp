// [hold_down_ring.model] dimension and [guide_ring.cushion.model] dimension
// (issue 28): which indentation model the rubber stage builds
// (fe/indentation_model.h). Default and only accepted value 2, the planar
// section; 3 is refused with a clear error until issue 30 adds the 3-D model.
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

TEST(InstallationModelDimension, RefusesThreeAsIssue30s) {
  EXPECT_THAT(testing::InstallationErrorOf(WithInsertDimension("3")),
              AllOf(HasSubstr("saloberkopf-like.toml"), HasSubstr("hold_down_ring.model.dimension"),
                    HasSubstr("got 3"), HasSubstr("expected 2"), HasSubstr("issue 30")));
  EXPECT_THAT(testing::InstallationErrorOf(WithCushionDimension("3")),
              AllOf(HasSubstr("guide_ring.cushion.model.dimension"), HasSubstr("got 3"), HasSubstr("issue 30")));
}

TEST(InstallationModelDimension, RefusesOtherValuesAndTypes) {
  EXPECT_THAT(testing::InstallationErrorOf(WithInsertDimension("1")),
              AllOf(HasSubstr("hold_down_ring.model.dimension"), HasSubstr("got 1"), HasSubstr("expected 2")));
  EXPECT_THAT(testing::InstallationErrorOf(WithInsertDimension("2.0")),
              AllOf(HasSubstr("hold_down_ring.model.dimension"), HasSubstr("expected an integer")));
}

}  // namespace
}  // namespace simchair::installation_model_dimension_test
