// [grip.section_aa] in both its forms and [fatigue] (issue 18): the reference
// reads into SI values; the original array form still reads; bad S-N curves,
// spectra and sections are errors naming the file, the key, the value and
// what was expected.
#include <gmock/gmock.h>
#include <gtest/gtest.h>

#include <filesystem>
#include <fstream>

#include "core/error.h"
#include "core/installation.h"
#include "tests/core/reference_installation.h"

namespace simchair::installation_fatigue_test {
namespace {

using ::testing::HasSubstr;

const std::filesystem::path& kReference = testing::kReferenceInstallation;

std::string ReferenceText() { return testing::ReferenceInstallationText(); }

std::string Edited(std::string text, const std::string& from, const std::string& to) {
  const auto at = text.find(from);
  EXPECT_NE(at, std::string::npos) << from;
  return at == std::string::npos ? text : text.replace(at, from.size(), to);
}
std::string Edited(const std::string& from, const std::string& to) { return Edited(ReferenceText(), from, to); }

// The reference without [fatigue] (everything from its header on).
std::string WithoutFatigue() {
  std::string text = ReferenceText();
  return text.substr(0, text.find("# Fatigue of section A-A"));
}

std::string ErrorOf(const std::string& text) { return testing::InstallationErrorOf(text); }

TEST(InstallationFatigue, ReferenceSectionAndFatigueReadIntoSiValues) {
  const Installation inst = LoadInstallation(kReference);
  const GripSectionParameters& s = inst.grip.section_aa;
  EXPECT_TRUE(s.described);
  EXPECT_EQ(s.designation, "ROUND 70");
  EXPECT_DOUBLE_EQ(s.K_t_normal, 1.6);
  EXPECT_DOUBLE_EQ(s.K_t_shear, 1.3);
  EXPECT_EQ(inst.grip.p_AS_1, Eigen::Vector3d(0.05, 0.0, -0.06));
  const FatigueParameters& f = inst.fatigue;
  ASSERT_TRUE(f.present);
  EXPECT_DOUBLE_EQ(f.delta_sigma_C_Pa, 160e6);
  EXPECT_DOUBLE_EQ(f.m1, 3.0);
  EXPECT_DOUBLE_EQ(f.knee_cycles, 5e6);
  EXPECT_DOUBLE_EQ(f.cutoff_cycles, 1e8);
  EXPECT_DOUBLE_EQ(f.partial_factor, 1.35);
  ASSERT_EQ(f.spectrum.size(), 5u);
  double sum = 0.0;
  for (const FatigueSpectrumEntry& e : f.spectrum) sum += e.share;
  EXPECT_NEAR(sum, 1.0, 1e-12);
  EXPECT_NE(inst.CanonicalSection("fatigue"), "");
}

TEST(InstallationFatigue, TheOriginalArrayFormStillReads) {
  std::string text = WithoutFatigue();
  text = Edited(text, "[grip.section_aa]", "");
  text = Edited(text, "centre = [0.05, 0.0, -0.06]", "section_aa = [0.05, 0.0, -0.06]");
  text = Edited(text, "designation = \"ROUND 70\"", "");
  text = Edited(text, "K_t_normal = 1.6", "");
  text = Edited(text, "K_t_shear = 1.3", "");
  const Installation inst = ParseInstallation(text, kReference);
  EXPECT_FALSE(inst.grip.section_aa.described);
  EXPECT_FALSE(inst.fatigue.present);
  EXPECT_EQ(inst.grip.p_AS_1, Eigen::Vector3d(0.05, 0.0, -0.06));
}

TEST(InstallationFatigue, ExplicitSectionPropertiesRead) {
  const Installation inst = ParseInstallation(
      Edited("designation = \"ROUND 70\"", "area = 3.8e-3\nW_x = 3.4e-5\nW_y = 3.3e-5\nW_t = 6.7e-5\n"
                                           "shear_area_x = 2.9e-3\nshear_area_y = 2.9e-3\nI_x = 1.2e-6"),
      kReference);
  const GripSectionParameters& s = inst.grip.section_aa;
  EXPECT_TRUE(s.designation.empty());
  EXPECT_DOUBLE_EQ(s.W_y_m3, 3.3e-5);
  EXPECT_DOUBLE_EQ(s.I_x_m4, 1.2e-6);
  EXPECT_DOUBLE_EQ(s.I_y_m4, 0.0);
}

TEST(InstallationFatigue, BadSectionsAreErrors) {
  EXPECT_THAT(ErrorOf(Edited("K_t_normal = 1.6", "K_t_normal = 0.8")),
              HasSubstr("grip.section_aa.K_t_normal: got 0.8, expected a stress concentration factor >= 1"));
  EXPECT_THAT(ErrorOf(Edited("designation = \"ROUND 70\"", "designation = \"ROUND 70\"\nW_x = 3e-5")),
              HasSubstr("grip.section_aa.W_x: expected either a designation or explicit properties, not both"));
  EXPECT_THAT(ErrorOf(Edited("designation = \"ROUND 70\"", "area = 3e-3")),
              HasSubstr("grip.section_aa.W_x: missing key"));
  EXPECT_THAT(ErrorOf(Edited("designation = \"ROUND 70\"", "")), HasSubstr("grip.section_aa.designation: missing"));
  EXPECT_THAT(ErrorOf(Edited("designation = \"ROUND 70\"", "designation = \"ROUND 70\"\ndiameter = 0.07")),
              HasSubstr("grip.section_aa.diameter: unknown key"));
  EXPECT_THAT(ErrorOf(Edited("centre = [0.05, 0.0, -0.06]", "centre = [0.05, 0.0]")),
              HasSubstr("grip.section_aa.centre: got 2 values, expected 3"));
}

TEST(InstallationFatigue, NonPositiveSnCurveIsAnError) {
  EXPECT_THAT(ErrorOf(Edited("delta_sigma_c = 160.0e6", "delta_sigma_c = 0.0")),
              HasSubstr("saloberkopf-like.toml: fatigue.delta_sigma_c: got 0, expected a positive number"));
  EXPECT_THAT(ErrorOf(Edited("delta_sigma_c = 160.0e6", "delta_sigma_c = -71e6")),
              HasSubstr("fatigue.delta_sigma_c: got -71000000, expected a positive number"));
  EXPECT_THAT(ErrorOf(Edited("delta_sigma_c = 160.0e6", "delta_sigma_c = 160.0e6\nm2 = -5")),
              HasSubstr("fatigue.m2: got -5, expected a positive number"));
  EXPECT_THAT(ErrorOf(Edited("delta_sigma_c = 160.0e6", "delta_sigma_c = 160.0e6\ncutoff_cycles = 1e6")),
              HasSubstr("fatigue.cutoff_cycles: got 1000000, expected more than knee_cycles = 5000000"));
  EXPECT_THAT(ErrorOf(Edited("delta_sigma_c = 160.0e6", "sn_points = [[1e4, 500e6], [2e6, 0.0]]")),
              HasSubstr("fatigue.sn_points[1][1]: got 0, expected a positive number"));
  EXPECT_THAT(ErrorOf(Edited("delta_sigma_c = 160.0e6", "sn_points = [[1e4, 500e6], [2e6, 600e6]]")),
              HasSubstr("fatigue.sn_points[1]: got [2000000, 600000000], expected more cycles and a smaller range"));
  EXPECT_THAT(ErrorOf(Edited("delta_sigma_c = 160.0e6", "")), HasSubstr("fatigue.delta_sigma_c: expected exactly one of"));
  EXPECT_THAT(ErrorOf(Edited("partial_factor = 1.35", "partial_factor = 0")),
              HasSubstr("fatigue.partial_factor: got 0, expected a positive number"));
  const Installation points = ParseInstallation(
      Edited("delta_sigma_c = 160.0e6", "sn_points = [[1e4, 500e6], [2e6, 160e6], [1e8, 50e6]]"), kReference);
  EXPECT_EQ(points.fatigue.sn_points.size(), 3u);
}

TEST(InstallationFatigue, SpectrumSharesThatDoNotSumToOneAreAnError) {
  EXPECT_THAT(ErrorOf(Edited("{ load_case = 6, speed = 2.6, share = 0.30 }", "{ load_case = 6, speed = 2.6, share = 0.20 }")),
              HasSubstr("saloberkopf-like.toml: fatigue.spectrum: the shares sum to 0.9, expected 1 (within 1e-6)"));
  EXPECT_THAT(ErrorOf(Edited("{ load_case = 6, speed = 2.6, share = 0.30 }", "{ load_case = 6, speed = 2.6, share = -0.1 }")),
              HasSubstr("fatigue.spectrum[4].share: got -0.1, expected a number >= 0"));
  EXPECT_THAT(ErrorOf(Edited("{ load_case = 6, speed = 2.6, share = 0.30 }", "{ load_case = 6, speed = 0, share = 0.30 }")),
              HasSubstr("fatigue.spectrum[4].speed: got 0, expected a positive number"));
  // A speed the file does not simulate reads (a sweep may change rope.speeds); the run skips the stage.
  EXPECT_NO_THROW(ParseInstallation(Edited("{ load_case = 6, speed = 2.6, share = 0.30 }",
                                           "{ load_case = 6, speed = 2.5, share = 0.30 }"), kReference));
  EXPECT_THAT(ErrorOf(Edited("{ load_case = 6, speed = 2.6, share = 0.30 }", "{ load_case = 7, speed = 2.6, share = 0.30 }")),
              HasSubstr("fatigue.spectrum[4].load_case: got 7, expected a load case id (1, 2, 3, 4, 5, 6)"));
  EXPECT_THAT(ErrorOf(Edited("{ load_case = 6, speed = 2.6, share = 0.30 }", "{ load_case = 1, speed = 2.6, share = 0.30 }")),
              HasSubstr("is in the spectrum twice"));
  EXPECT_THAT(ErrorOf(Edited("spectrum = [", "passages = 3\nspectrum = [")), HasSubstr("fatigue.passages: unknown key"));
}

TEST(InstallationFatigue, FatigueWithoutASectionIsAnError) {
  std::string text = ReferenceText();
  text = Edited(text, "[grip.section_aa]", "");
  text = Edited(text, "centre = [0.05, 0.0, -0.06]", "section_aa = [0.05, 0.0, -0.06]");
  text = Edited(text, "designation = \"ROUND 70\"", "");
  text = Edited(text, "K_t_normal = 1.6", "");
  text = Edited(text, "K_t_shear = 1.3", "");
  EXPECT_THAT(ErrorOf(text), HasSubstr("fatigue.spectrum: a fatigue assessment needs the section"));
}

}  // namespace
}  // namespace simchair::installation_fatigue_test
