// Section properties from designations, checked against published EN 10210-2
// table values (CHS), against a numerical integration over the wall (RHS) and
// against the thin-walled limits of the shear coefficient and Bredt's formula.
#include "meshes/beam_section.h"

#include <gtest/gtest.h>

#include <cmath>
#include <functional>
#include <numbers>
#include <utility>
#include <vector>

#include "core/error.h"

namespace simchair::beam_section_test {
namespace {

constexpr double kSteelNu = 0.3;

TEST(BeamSection, ChsMatchesEn10210Tables) {
  // EN 10210-2 CHS 114.3 x 5.0: A = 17.2 cm^2, I = 257 cm^4, It = 514 cm^4 (3 figures).
  const BeamSection s = BeamSectionFromDesignation("CHS 114.3x5", kSteelNu, "test");
  EXPECT_EQ(s.designation, "CHS 114.3x5");
  EXPECT_NEAR(s.area_m2, 17.2e-4, 0.05e-4);
  EXPECT_NEAR(s.Iy_m4, 257e-8, 0.5e-8);
  EXPECT_NEAR(s.Iz_m4, 257e-8, 0.5e-8);
  EXPECT_NEAR(s.J_m4, 514e-8, 1e-8);
  // CHS 76.1 x 4.0: A = 9.06 cm^2, I = 59.1 cm^4, It = 118 cm^4.
  const BeamSection f = BeamSectionFromDesignation("chs 76.1 X 4.0", kSteelNu, "test");
  EXPECT_NEAR(f.area_m2, 9.06e-4, 0.005e-4);
  EXPECT_NEAR(f.Iy_m4, 59.1e-8, 0.05e-8);
  EXPECT_NEAR(f.J_m4, 118e-8, 0.5e-8);
}

TEST(BeamSection, ChsShearCoefficientLimits) {
  // Thin-walled tube: Cowper's coefficient tends to 2(1+nu)/(4+3nu).
  const BeamSection thin = BeamSectionFromDesignation("CHS 1000x0.5", kSteelNu, "test");
  EXPECT_NEAR(thin.shear_area_y_m2 / thin.area_m2, 2.0 * 1.3 / (4.0 + 0.9), 1e-3);
  // Nearly solid bar: 6(1+nu)/(7+6nu).
  const BeamSection solid = BeamSectionFromDesignation("CHS 100x49.99", kSteelNu, "test");
  EXPECT_NEAR(solid.shear_area_z_m2 / solid.area_m2, 6.0 * 1.3 / (7.0 + 1.8), 1e-3);
}

// Midpoint-rule integration over a fine grid of the wall of an RHS with sharp
// corners: an independent check of the closed forms.
TEST(BeamSection, RhsMatchesNumericalIntegration) {
  const double H = 0.120, B = 0.080, t = 0.006;
  const BeamSection s = BeamSectionFromDesignation("RHS 120x80x6", kSteelNu, "test");
  const int n = 2400;
  double A = 0, Iy = 0, Iz = 0;
  const double dy = B / n, dz = H / n;
  for (int i = 0; i < n; ++i) {
    const double y = -B / 2 + (i + 0.5) * dy;
    for (int j = 0; j < n; ++j) {
      const double z = -H / 2 + (j + 0.5) * dz;
      const bool inside_hole = std::abs(y) < B / 2 - t && std::abs(z) < H / 2 - t;
      if (inside_hole) continue;
      A += dy * dz;
      Iy += z * z * dy * dz;
      Iz += y * y * dy * dz;
    }
  }
  EXPECT_NEAR(s.area_m2 / A, 1.0, 1e-3);
  EXPECT_NEAR(s.Iy_m4 / Iy, 1.0, 1e-3);
  EXPECT_NEAR(s.Iz_m4 / Iz, 1.0, 1e-3);
  EXPECT_GT(s.Iy_m4, s.Iz_m4);  // height along z
  // Webs (the H sides) carry shear along z.
  EXPECT_NEAR(s.shear_area_z_m2, s.area_m2 * 120.0 / 200.0, 1e-12);
  EXPECT_NEAR(s.shear_area_y_m2, s.area_m2 * 80.0 / 200.0, 1e-12);
}

TEST(BeamSection, RhsTorsionIsBredtOnCentreLine) {
  // Square tube of centre-line side a: J = a^3 t.
  const BeamSection s = BeamSectionFromDesignation("SHS 101x1", kSteelNu, "test");
  const double a = 0.100, t = 0.001;
  EXPECT_NEAR(s.J_m4 / (a * a * a * t), 1.0, 1e-12);
  // A thin square tube: Ip = 4/3 a^3 t, so J / Ip = 3/4 (warping-free closed section).
  EXPECT_NEAR(s.J_m4 / (s.Iy_m4 + s.Iz_m4), 0.75, 0.01);
}

// `parse` throws an InputError naming the key, the designation in quotes and
// the accepted forms.
void ExpectRejected(const std::function<void()>& parse, const std::string& designation) {
  try {
    parse();
    ADD_FAILURE() << "accepted \"" << designation << "\"";
  } catch (const InputError& e) {
    const std::string what = e.what();
    EXPECT_NE(what.find("[guide_ring.steel].ring_section"), std::string::npos) << what;
    EXPECT_NE(what.find("\"" + designation + "\""), std::string::npos) << what;
    EXPECT_NE(what.find("CHS DxT"), std::string::npos) << what;
  }
}

TEST(BeamSection, UnknownDesignationsAreInputErrors) {
  for (const char* bad : {"IPE 200", "CHS 114.3", "RHS 120x80", "CHS 10x6", "CHS 0x1", "", "CHS axb",
                          "RHS 100x50x30", "CHS 114.3x5x2", "CHS 1e2x5", "CHS -5x1", "CHS 114.3x5x",
                          "CHS 114.3xx5", "CHS 114.3x5 mm", "RHS 1x2x3x4", "CHS nanx2", "114.3x5"}) {
    ExpectRejected([bad] { BeamSectionFromDesignation(bad, kSteelNu, "ring.toml: [guide_ring.steel].ring_section"); },
                   bad);
  }
}

TEST(BeamSection, DesignationsParseInEveryAcceptedSpelling) {
  const std::vector<std::pair<const char*, SectionDesignation>> cases = {
      {"CHS 114.3x5", {"CHS", {114.3, 5.0}}},
      {"chs114.3X5", {"CHS", {114.3, 5.0}}},
      {"  RHS 120 x 80 * 6 ", {"RHS", {120.0, 80.0, 6.0}}},
      {"SHS 100x5", {"SHS", {100.0, 5.0}}},
      {"CHS .5x5.", {"CHS", {0.5, 5.0}}},
  };
  for (const auto& [text, expected] : cases) {
    const SectionDesignation parsed = ParseSectionDesignation(text, "test");
    EXPECT_EQ(parsed.kind, expected.kind) << text;
    EXPECT_EQ(parsed.dimensions_mm, expected.dimensions_mm) << text;
  }
  // SHS BxT is an RHS BxBxT.
  const BeamSection shs = BeamSectionFromDesignation("SHS 100x5", kSteelNu, "test");
  const BeamSection rhs = BeamSectionFromDesignation("RHS 100x100x5", kSteelNu, "test");
  EXPECT_EQ(shs.area_m2, rhs.area_m2);
  EXPECT_EQ(shs.J_m4, rhs.J_m4);
}

TEST(BeamSection, CircularTubeDimensionsOnlyForAChs) {
  const CircularTubeDimensions tube = CircularTubeDimensionsOf("CHS 114.3x5", "test");
  EXPECT_DOUBLE_EQ(tube.outer_radius_m, 0.05715);
  EXPECT_DOUBLE_EQ(tube.wall_m, 0.005);
  for (const char* bad : {"RHS 120x80x6", "SHS 100x5", "CHS 10x5", "CHS 114.3x5x2", "CHS 114.3"}) {
    ExpectRejected([bad] { CircularTubeDimensionsOf(bad, "[guide_ring.steel].ring_section"); }, bad);
  }
}

}  // namespace
}  // namespace simchair::beam_section_test
