// 3-D Hertz: a rigid sphere pressed a small depth d into a thick bonded
// block of nearly incompressible rubber (the 3-D segment model,
// fe/segment_rubber_contact_model.h, on a straight quarter block) against
// the closed forms (Johnson, Contact Mechanics, sec. 4.2):
//   a = sqrt(R d),  F = 4/3 E* sqrt(R) d^(3/2),  E* = E / (1 - nu^2),
//   p(r) = p0 sqrt(1 - r^2 / a^2).
// The block is bonded at a depth h = 20 a: its finite thickness stiffens it
// by the bonded-layer factor of Dimitriadis et al. (Biophys. J. 82, 2002,
// eq. 12, nu = 0.5: 1 + 1.133 chi + 1.283 chi^2 + 0.769 chi^3, chi = a / h,
// here +5.99 %), which the force is compared with. Contact radius (from the
// pressure's moments; the fit p^2 = A + B r^2 of the 2-D test printed too, on
// this mesh of a / 4 it hangs on the few points at the edge) and force within 3 %.
#include <gtest/gtest.h>

#include <chrono>
#include <cmath>
#include <numbers>

#include "tests/fe/segment_block.h"

namespace simchair {
namespace {

TEST(SegmentHertz, SphereOnAThickBondedBlock) {
  testing::SegmentBlock b;
  const double R = 0.02, a_expected = 0.001, depth = a_expected * a_expected / R;   // 50 um
  b.head_radius_m = R;
  b.depth_m = depth;
  b.half_width_m = b.thickness_m = b.half_length_m = 20.0 * a_expected;
  b.contact_size_m = a_expected / 4.0;
  b.contact_radius_m = 1.2 * a_expected;
  b.element_size_m = 0.008;
  b.grading = 0.5;
  SegmentRubberProblem p = MakeSegmentBlock(b);
  p.head->penetration_tolerance_m = 2e-3 * depth;
  p.head->max_augmentations = 8;
  const auto t0 = std::chrono::steady_clock::now();
  SegmentRubberContactModel model(p);
  std::printf("    %d wedges, %d dofs\n", model.elements(), model.dofs());
  std::fflush(stdout);
  int iterations = 0;
  for (double s : {0.5, 1.0}) iterations += model.AdvanceTo(s, Log(Log::Level::kQuiet)).newton_iterations;
  const double seconds = std::chrono::duration<double>(std::chrono::steady_clock::now() - t0).count();
  const double F = 4.0 * model.IndenterForce_N().y();   // the four quarters
  const auto& m = p.material;
  const double mu = m.ShearModulus_Pa(), K = m.bulk_modulus_Pa;
  const double nu = (3.0 * K - 2.0 * mu) / (2.0 * (3.0 * K + mu)), E = 2.0 * mu * (1.0 + nu);
  const double E_star = E / (1.0 - nu * nu);
  const double F_hertz = 4.0 / 3.0 * E_star * std::sqrt(R) * std::pow(depth, 1.5);
  const double chi = a_expected / b.thickness_m;
  const double F_layer = F_hertz * (1.0 + 1.133 * chi + 1.283 * chi * chi + 0.769 * chi * chi * chi);
  // p^2 = A + B r^2 by least squares over the points above 30 % of the peak.
  const auto states = model.ContactStates();
  double p_max = 0.0;
  for (const auto& st : states) p_max = std::max(p_max, st.pressure_Pa);
  double s0 = 0, s1 = 0, s2 = 0, t0s = 0, t1 = 0;
  for (const auto& st : states) {
    if (st.pressure_Pa < 0.3 * p_max) continue;
    const double r2 = st.position_m.x() * st.position_m.x() + st.position_m.z() * st.position_m.z();
    const double y = st.pressure_Pa * st.pressure_Pa;
    s0 += 1, s1 += r2, s2 += r2 * r2, t0s += y, t1 += r2 * y;
  }
  const double B = (s0 * t1 - s1 * t0s) / (s0 * s2 - s1 * s1), A = (t0s - B * s1) / s0;
  const double a_fit = std::sqrt(-A / B), p0 = std::sqrt(A);
  // The radius from the pressure's moments, which does not hang on the few
  // points at the edge: for p = p0 sqrt(1 - r^2/a^2),
  // int p r^2 dA / int p dA = 2 a^2 / 5.
  double m0 = 0.0, m2 = 0.0;
  const auto& points = model.contact_points();
  for (size_t i = 0; i < states.size(); ++i) {
    const double r2 = states[i].position_m.x() * states[i].position_m.x() +
                      states[i].position_m.z() * states[i].position_m.z();
    m0 += points[i].weight * states[i].pressure_Pa;
    m2 += points[i].weight * states[i].pressure_Pa * r2;
  }
  const double a = std::sqrt(2.5 * m2 / m0);
  std::printf("    %d wedges, %d dofs, %d Newton iterations, %.1f s\n", model.elements(), model.dofs(), iterations,
              seconds);
  std::printf("    F = %.5g N: Hertz %.5g (%+.2f %%), bonded layer chi = %.3f %.5g (%+.2f %%)\n", F, F_hertz,
              100.0 * (F / F_hertz - 1.0), chi, F_layer, 100.0 * (F / F_layer - 1.0));
  std::printf("    a = %.4g m from the moments: sqrt(R d) %.4g (%+.2f %%); fitted p^2 = A + B r^2: %.4g m (%+.2f %%), "
              "p0 = %.4g Pa, Hertz 3F/(2 pi a^2) %.4g\n", a, a_expected, 100.0 * (a / a_expected - 1.0), a_fit,
              100.0 * (a_fit / a_expected - 1.0), p0, 3.0 * F / (2.0 * std::numbers::pi * a_expected * a_expected));
  EXPECT_NEAR(F, F_layer, 0.03 * F_layer);
  EXPECT_NEAR(a, a_expected, 0.03 * a_expected);
}

}  // namespace
}  // namespace simchair
