// Small-depth indentation of a thick block by a rigid cylinder against Hertz
// (plane strain, Johnson, Contact Mechanics, sec. 5.6):
//   a = sqrt(4 P R / (pi E*)),  p(x) = p0 sqrt(1 - x^2/a^2),  p0 = 2 P / (pi a),
//   E* = E / (1 - nu^2) for a rigid indenter.
// The FE pressure is fitted by p^2 = p0^2 (1 - x^2/a^2); contact half-width and
// force must agree with Hertz within 3 %.
#include <gtest/gtest.h>

#include <cmath>
#include <numbers>

#include "fe/planar_rubber_contact_model.h"

namespace simchair {
namespace {

void RunHertz(double nu) {
  const double mu = 0.8e6;
  const double K = 2.0 * mu * (1.0 + nu) / (3.0 * (1.0 - 2.0 * nu));
  const double E = 2.0 * mu * (1.0 + nu), E_star = E / (1.0 - nu * nu);
  const double R = 0.1, W = 0.06, H = 0.06, depth = 2.0e-5;
  const double a_expected = std::sqrt(2.0 * R * depth);  // order of magnitude, for the mesh
  RubberContactProblem p;
  MeshSizing s;
  s.element_size_m = 0.006;
  s.contact_element_size_m = a_expected / 12.0;
  s.contact_centre_m = Eigen::Vector2d(0.0, H);
  s.contact_radius_m = 1.6 * a_expected;
  s.grading = 0.25;
  p.mesh = MeshRubberSection(RectangularInsertHalfProfile(W, H), s);
  p.material = HyperelasticMaterial{0.5 * mu, 0.0, K};
  IndenterLoading ind;
  ind.indenter.radius_m = R;
  ind.start_centre_m = Eigen::Vector2d(0.0, H + R);
  ind.end_centre_m = Eigen::Vector2d(0.0, H + R - depth);
  ind.contact = ContactParameters{30.0 * E / s.contact_element_size_m, 0.0, 0.0};
  ind.penetration_tolerance_m = 1e-4 * depth;
  ApplyProfileEdgeKinds(&p, &ind);
  p.indenter = ind;
  PlanarRubberContactModel model(p);
  model.AdvanceTo(0.5, Log(Log::Level::kQuiet));
  model.AdvanceTo(1.0, Log(Log::Level::kQuiet));
  const double P = 2.0 * model.IndenterForce_N().y();  // both halves, per metre
  ASSERT_GT(P, 0.0);
  // Least squares p^2 = A + B x^2 over the clearly loaded points.
  double p_max = 0.0;
  const auto states = model.ContactStates();
  for (const auto& st : states) p_max = std::max(p_max, st.pressure_Pa);
  double s0 = 0, s1 = 0, s2 = 0, t0 = 0, t1 = 0;
  for (const auto& st : states) {
    if (st.pressure_Pa < 0.3 * p_max) continue;
    const double x2 = st.position_m.x() * st.position_m.x(), y = st.pressure_Pa * st.pressure_Pa;
    s0 += 1, s1 += x2, s2 += x2 * x2, t0 += y, t1 += x2 * y;
  }
  const double B = (s0 * t1 - s1 * t0) / (s0 * s2 - s1 * s1), A = (t0 - B * s1) / s0;
  const double p0 = std::sqrt(A), a = std::sqrt(-A / B);
  const double a_hertz = std::sqrt(4.0 * P * R / (std::numbers::pi * E_star));
  const double p0_hertz = 2.0 * P / (std::numbers::pi * a_hertz);
  std::printf("    nu %.4f: P = %.4g N/m, a = %.4g m (Hertz %.4g), p0 = %.4g Pa (Hertz %.4g), %zu elements\n", nu, P, a,
              a_hertz, p0, p0_hertz, p.mesh.triangles.size());
  EXPECT_NEAR(a / a_hertz, 1.0, 0.03);
  EXPECT_NEAR(p0 / p0_hertz, 1.0, 0.03);
  // Force at the measured width: P = pi a^2 E* / (4 R).
  EXPECT_NEAR(P / (std::numbers::pi * a * a * E_star / (4.0 * R)), 1.0, 0.06);  // = (a/a_H)^-2: 2 x 3 %
}

TEST(ContactHertz, CompressibleBlock) { RunHertz(0.3); }
TEST(ContactHertz, NearlyIncompressibleBlock) { RunHertz(0.49); }

}  // namespace
}  // namespace simchair
