// Stresses at A-A: a solid round, a tube and a rectangle against the closed
// forms of elementary beam theory; Saint-Venant's torsion factors against
// Timoshenko & Goodier's table; notch factors; explicit properties; bad input.
#include "characteristics/section_stresses.h"

#include <gtest/gtest.h>

#include <cmath>
#include <numbers>

#include "core/error.h"

namespace simchair::section_stresses_test {
namespace {

constexpr double kPi = std::numbers::pi;
const SectionLoads kLoads{12e3, 1.5e3, -2.5e3, 350.0, 800.0, -450.0};  // N, Q_x, Q_y, T, Mb_x, Mb_y

const CriticalPoint& Point(const std::vector<CriticalPoint>& points, const std::string& name) {
  for (const CriticalPoint& p : points)
    if (p.name == name) return p;
  throw std::runtime_error("no point " + name);
}

TEST(SectionStresses, SolidRoundAgainstClosedForms) {
  const SectionProperties s = SectionPropertiesFromDesignation("round 60", "t");
  const double d = 0.060, A = kPi * d * d / 4, W = kPi * d * d * d / 32, Wt = kPi * d * d * d / 16;
  EXPECT_EQ(s.description, "ROUND 60");
  EXPECT_NEAR(s.area_m2, A, 1e-15);
  EXPECT_NEAR(s.W_x_m3 / W, 1.0, 1e-14);
  EXPECT_NEAR(s.W_t_m3 / Wt, 1.0, 1e-14);
  EXPECT_NEAR(s.shear_area_y_m2 / (0.75 * A), 1.0, 1e-14);  // tau_max = 4/3 Q/A
  const std::vector<CriticalPoint> points = CriticalPoints(s);
  ASSERT_EQ(points.size(), 8u);
  const auto& [N, Qx, Qy, T, Mx, My] = kLoads;
  // +x1 fibre: sigma = N/A - Mb_y/W; tau along +y1 = T/W_t + 4/3 Q_y/A.
  PointStress xp = StressAt(Point(points, "xp"), kLoads);
  EXPECT_NEAR(xp.sigma_Pa, N / A - My / W, 1e-9 * std::abs(N / A - My / W));
  EXPECT_NEAR(xp.tau_Pa, T / Wt + 4.0 / 3.0 * Qy / A, 1e-6);
  EXPECT_NEAR(xp.von_mises_Pa, std::hypot(xp.sigma_Pa, std::sqrt(3.0) * xp.tau_Pa), 1e-6);
  // +y1 fibre: N/A + Mb_x/W; tau along -x1.
  PointStress yp = StressAt(Point(points, "yp"), kLoads);
  EXPECT_NEAR(yp.sigma_Pa, N / A + Mx / W, 1e-6);
  EXPECT_NEAR(yp.tau_Pa, T / Wt - 4.0 / 3.0 * Qx / A, 1e-6);
  // 45 deg: the bending stress of both moments projected.
  PointStress xmym = StressAt(Point(points, "xmym"), kLoads);
  EXPECT_NEAR(xmym.sigma_Pa, N / A + (-Mx + My) * std::sqrt(0.5) / W, 1e-6);
  // The largest of 8 points is within cos(22.5 deg) of the Navier maximum N/A + |Mb|/W.
  double largest = 0.0;
  for (const CriticalPoint& p : points) largest = std::max(largest, StressAt(p, kLoads).sigma_Pa);
  const double navier = N / A + std::hypot(Mx, My) / W;
  EXPECT_LE(largest, navier * (1 + 1e-12));
  EXPECT_GE(largest - N / A, std::cos(kPi / 8) * (navier - N / A));
}

TEST(SectionStresses, TubeAgainstClosedForms) {
  const SectionProperties s = SectionPropertiesFromDesignation("CHS 60x8", "t");
  const double D = 0.060, d = 0.044, R = D / 2, r = d / 2;
  const double A = kPi / 4 * (D * D - d * d), I = kPi / 64 * (D * D * D * D - d * d * d * d);
  EXPECT_NEAR(s.area_m2 / A, 1.0, 1e-14);
  EXPECT_NEAR(s.I_x_m4 / I, 1.0, 1e-14);
  EXPECT_NEAR(s.W_y_m3 / (I / R), 1.0, 1e-14);
  EXPECT_NEAR(s.W_t_m3 / (2 * I / R), 1.0, 1e-14);
  // Roark (Table 9.2 / Jourawski on the neutral axis): tau_max = 4V/(3A) (R^2 + Rr + r^2)/(R^2 + r^2).
  const double k = 4.0 / 3.0 * (R * R + R * r + r * r) / (R * R + r * r);
  EXPECT_NEAR(s.shear_area_x_m2 / (A / k), 1.0, 1e-14);
  // Thin-wall limit: 2 Q/A.
  const SectionProperties thin = SectionPropertiesFromDesignation("CHS 1000x0.5", "t");
  EXPECT_NEAR(thin.area_m2 / thin.shear_area_x_m2, 2.0, 1e-3);
  const PointStress ym = StressAt(Point(CriticalPoints(s), "ym"), kLoads);
  const auto& [N, Qx, Qy, T, Mx, My] = kLoads;
  EXPECT_NEAR(ym.sigma_Pa, N / A - Mx * R / I, 1e-6);
  EXPECT_NEAR(ym.tau_Pa, T * R / (2 * I) + k * Qx / A, 1e-6);
}

TEST(SectionStresses, RectangleAgainstClosedForms) {
  const SectionProperties s = SectionPropertiesFromDesignation("RECT 40x60", "t");  // B = 40 along x1, H = 60 along y1
  const double B = 0.040, H = 0.060, A = B * H;
  const double Wx = B * H * H / 6, Wy = H * B * B / 6;
  EXPECT_NEAR(s.W_x_m3 / Wx, 1.0, 1e-14);
  EXPECT_NEAR(s.W_y_m3 / Wy, 1.0, 1e-14);
  EXPECT_NEAR(s.W_t_m3 / (0.231 * H * B * B), 1.0, 2e-3);  // Timoshenko's k2 at a/b = 1.5: 0.231
  const std::vector<CriticalPoint> points = CriticalPoints(s);
  ASSERT_EQ(points.size(), 8u);
  const auto& [N, Qx, Qy, T, Mx, My] = kLoads;
  const PointStress corner = StressAt(Point(points, "xpyp"), kLoads);  // +x1 +y1 corner
  EXPECT_NEAR(corner.sigma_Pa, N / A + Mx / Wx - My / Wy, 1e-6);
  EXPECT_EQ(corner.tau_Pa, 0.0);
  const PointStress xm = StressAt(Point(points, "xm"), kLoads);  // mid of the -x1 side (a long side)
  EXPECT_NEAR(xm.sigma_Pa, N / A + My / Wy, 1e-6);
  EXPECT_NEAR(xm.tau_Pa, T / s.W_t_m3 - 1.5 * Qy / A, 1e-6);
  EXPECT_EQ(Point(points, "xm").x_m, -B / 2);
}

TEST(SectionStresses, SaintVenantTorsionFactorsAgainstTimoshenkosTable) {
  // Timoshenko & Goodier, Theory of Elasticity (1970), section 109, table: a/b, k1, k2.
  const double table[][3] = {{1.0, 0.141, 0.208}, {1.5, 0.196, 0.231}, {2.0, 0.229, 0.246},
                             {3.0, 0.263, 0.267}, {10.0, 0.312, 0.312}};
  for (const auto& row : table) {
    const RectangleTorsion f = RectangleTorsionFactors(row[0]);
    EXPECT_NEAR(f.k1, row[1], 6e-4) << row[0];
    EXPECT_NEAR(f.k2, row[2], 6e-4) << row[0];
  }
  EXPECT_NEAR(RectangleTorsionFactors(1e4).k2, 1.0 / 3.0, 1e-4);
}

TEST(SectionStresses, NotchFactorsScaleNormalAndShearStress) {
  const SectionProperties s = SectionPropertiesFromDesignation("ROUND 50", "t");
  const PointStress plain = StressAt(CriticalPoints(s)[1], kLoads);
  const PointStress notched = StressAt(CriticalPoints(s, 2.2, 1.6)[1], kLoads);
  EXPECT_NEAR(notched.sigma_Pa, 2.2 * plain.sigma_Pa, 1e-6);
  EXPECT_NEAR(notched.tau_Pa, 1.6 * plain.tau_Pa, 1e-6);
}

TEST(SectionStresses, ExplicitPropertiesGiveTheFourFibres) {
  GripSectionParameters p;
  p.described = true;
  const SectionProperties round = SectionPropertiesFromDesignation("ROUND 60", "t");
  p.area_m2 = round.area_m2;
  p.W_x_m3 = round.W_x_m3;
  p.W_y_m3 = round.W_y_m3;
  p.W_t_m3 = round.W_t_m3;
  p.shear_area_x_m2 = round.shear_area_x_m2;
  p.shear_area_y_m2 = round.shear_area_y_m2;
  const std::vector<CriticalPoint> explicit_points = CriticalPoints(SectionPropertiesOf(p));
  ASSERT_EQ(explicit_points.size(), 4u);
  for (const CriticalPoint& e : explicit_points) {
    const PointStress a = StressAt(e, kLoads), b = StressAt(Point(CriticalPoints(round), e.name), kLoads);
    EXPECT_NEAR(a.sigma_Pa, b.sigma_Pa, 1e-6) << e.name;
    EXPECT_NEAR(a.tau_Pa, b.tau_Pa, 1e-6) << e.name;
    EXPECT_TRUE(std::isnan(e.x_m));
  }
}

TEST(SectionStresses, UnknownOrInconsistentDesignationsAreRejected) {
  for (const char* bad : {"HEB 200", "ROUND", "ROUND 60x5", "CHS 60x30", "CHS 60", "RECT 40", "RECT -4x5", "60"}) {
    try {
      SectionPropertiesFromDesignation(bad, "f.toml: grip.section_aa.designation");
      ADD_FAILURE() << bad;
    } catch (const InputError& e) {
      const std::string what = e.what();
      EXPECT_NE(what.find("f.toml: grip.section_aa.designation: designation \"" + std::string(bad) + "\""),
                std::string::npos) << what;
      EXPECT_NE(what.find("\"ROUND D\""), std::string::npos) << what;
    }
  }
}

}  // namespace
}  // namespace simchair::section_stresses_test
