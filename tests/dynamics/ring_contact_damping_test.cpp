// The rings' dissipative contact law (dynamics/ring_contact_damping.h):
// Hunt-Crossley F = F_el(d) max(0, 1 + c d').
//
// - A point mass dropped on a linear (F_el = k d) and on a Hertzian (F_el =
//   k d^1.5) contact rebounds with the closed form's restitution: m v dv/dd
//   = -F_el(d) (1 + c v) separates, m (v/c - ln(1 + c v)/c^2) + int F_el dd
//   is constant, so in and out at d = 0 give c v_in - ln(1 + c v_in) =
//   -c e v_in - ln(1 - c e v_in) for any F_el (K. H. Hunt, F. R. E. Crossley
//   1975): the same e on both curves, whatever m and k.
// - At the reference depth rate and small loss factors an impact loses
//   pi eta of its energy, the loss factor's loss per impact.
// - The force never pulls, is zero at zero depth, and is exactly F_el for c = 0.
#include <gtest/gtest.h>

#include <cmath>
#include <numbers>

#include "dynamics/ring_contact_damping.h"
#include "tests/support/hunt_crossley_restitution.h"

namespace simchair {
namespace {

double ClosedFormRestitution(double x) { return testing::HuntCrossleyRestitution(x); }

struct Drop {
  double mass_kg, stiffness, exponent, damping_s_per_m, v_in_m_per_s;
};

// RK4 on (d, d') from first touch until the mass leaves (d back to 0); the
// exit rate interpolated linearly in the last step. Returns e = -v_out / v_in.
double NumericalRestitution(const Drop& drop, double dt_s) {
  const auto accel = [&](double d, double v) {
    const double elastic = d > 0.0 ? drop.stiffness * std::pow(d, drop.exponent) : 0.0;
    return -HuntCrossleyForce_N(elastic, drop.damping_s_per_m, v) / drop.mass_kg;
  };
  double d = 0.0, v = drop.v_in_m_per_s;
  for (long step = 0; step < 100000000; ++step) {
    const double k1d = v, k1v = accel(d, v);
    const double k2d = v + 0.5 * dt_s * k1v, k2v = accel(d + 0.5 * dt_s * k1d, v + 0.5 * dt_s * k1v);
    const double k3d = v + 0.5 * dt_s * k2v, k3v = accel(d + 0.5 * dt_s * k2d, v + 0.5 * dt_s * k2v);
    const double k4d = v + dt_s * k3v, k4v = accel(d + dt_s * k3d, v + dt_s * k3v);
    const double d_next = d + dt_s / 6.0 * (k1d + 2.0 * k2d + 2.0 * k3d + k4d);
    const double v_next = v + dt_s / 6.0 * (k1v + 2.0 * k2v + 2.0 * k3v + k4v);
    if (step > 0 && d_next <= 0.0) {
      const double f = d / (d - d_next);
      return -(v + f * (v_next - v)) / drop.v_in_m_per_s;
    }
    d = d_next;
    v = v_next;
  }
  return std::nan("");
}

TEST(HuntCrossleyContact, RestitutionOfADroppedMassOnALinearAndAHertzianContactIsTheClosedForms) {
  // 100 kg at 0.1 .. 0.5 m/s; c from loss factors 0.05 .. 0.4 and beyond
  // (x = c v_in from 0.12 to 2.4): from nearly elastic to strongly damped.
  for (const double eta : {0.05, 0.1, 0.2, 0.4}) {
    for (const double v_in : {0.1, 0.5}) {
      const double c = HuntCrossleyDamping_s_per_m(eta);
      const double e = ClosedFormRestitution(c * v_in);
      const double linear = NumericalRestitution({100.0, 1e6, 1.0, c, v_in}, 2e-6);
      const double hertz = NumericalRestitution({100.0, 1e8, 1.5, c, v_in}, 2e-6);
      EXPECT_NEAR(linear, e, 2e-5) << "eta " << eta << ", v_in " << v_in;
      EXPECT_NEAR(hertz, e, 2e-5) << "eta " << eta << ", v_in " << v_in;
      EXPECT_LT(e, 1.0);
      EXPECT_GT(e, 0.0);
    }
  }
  // Without damping the contact is elastic.
  EXPECT_NEAR(NumericalRestitution({100.0, 1e6, 1.0, 0.0, 0.3}, 2e-6), 1.0, 1e-6);
  EXPECT_NEAR(NumericalRestitution({100.0, 1e8, 1.5, 0.0, 0.3}, 2e-6), 1.0, 1e-6);
}

TEST(HuntCrossleyContact, AtTheReferenceDepthRateAnImpactLosesPiTimesTheLossFactor) {
  // For small c v: 1 - e^2 = (4/3) c v = pi eta at v = v_ref (to first order).
  for (const double eta : {0.001, 0.01}) {
    const double e = ClosedFormRestitution(HuntCrossleyDamping_s_per_m(eta) * kLossFactorReferenceDepthRate_m_per_s);
    EXPECT_NEAR((1.0 - e * e) / (std::numbers::pi * eta), 1.0, 3.0 * eta) << eta;
  }
  EXPECT_DOUBLE_EQ(HuntCrossleyDamping_s_per_m(0.1), 3.0 * std::numbers::pi * 0.1 / (4.0 * 0.1));
}

TEST(HuntCrossleyContact, NeverPullsVanishesAtZeroDepthAndIsElasticWithoutDamping) {
  for (const double elastic : {0.0, 1e-3, 1.0, 5e4}) {
    for (const double c : {0.0, 0.5, 2.0, 20.0}) {
      for (const double rate : {-10.0, -1.0, -0.05, 0.0, 0.05, 1.0}) {
        const double F = HuntCrossleyForce_N(elastic, c, rate);
        EXPECT_GE(F, 0.0) << elastic << " " << c << " " << rate;
        if (elastic == 0.0) {
          EXPECT_EQ(F, 0.0);
        }
        if (c == 0.0) {
          EXPECT_EQ(F, elastic);  // bit for bit: loss factor 0 is today's contact
        }
        if (c * rate <= -1.0) {
          EXPECT_EQ(F, 0.0);  // leaving faster than 1/c: released, not pulled
        }
      }
    }
  }
  EXPECT_EQ(HuntCrossleyDamping_s_per_m(0.0), 0.0);
}

}  // namespace
}  // namespace simchair
