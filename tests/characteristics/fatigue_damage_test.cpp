// S-N curve (EN 1993-1-9 Fig. 7.1) and Miner's sum: a two-level block by
// hand, the knee and the cut-off, explicit points, the equivalent range, bad
// curves.
#include "characteristics/fatigue_damage.h"

#include <gtest/gtest.h>

#include <cmath>
#include <limits>

#include "core/error.h"

namespace simchair::fatigue_damage_test {
namespace {

constexpr double kMPa = 1e6;

// Detail category 80, gamma_Mf = 1.15, gamma_Ff = 1. By hand (calculator):
//   Delta_sigma_D = 80 (2/5)^(1/3) = 58.9445 MPa, Delta_sigma_L = 58.9445 (5/100)^(1/5) = 32.3771 MPa
//   1e5 cycles of 150 MPa: 1.15 x 150 = 172.5 >= D: N = 2e6 (80/172.5)^3 = 199 495,  n/N = 0.50126
//   2e6 cycles of  50 MPa: 1.15 x  50 =  57.5 <  D: N = 5e6 (58.9445/57.5)^5 = 5.6604e6, n/N = 0.35333
//   1e7 cycles of  25 MPa: 1.15 x  25 = 28.75 < L: no damage
//   D = 0.85460; Delta_sigma_E,2 = 80 x 0.8546^(1/3) / 1.15 = 66.015 MPa
TEST(FatigueDamage, TwoLevelBlockAgainstMinerByHand) {
  const SnCurve curve = SnCurve::Eurocode(80 * kMPa);
  const PartialFactors factors{1.0, 1.15};
  EXPECT_NEAR(curve.points()[1].range_Pa / kMPa, 58.9445, 1e-4);
  EXPECT_NEAR(curve.cutoff_range_Pa() / kMPa, 32.3771, 1e-4);
  const std::vector<RainflowCycle> block = {{150.0, 0.0, 1e5, 0, 1}, {50.0, 10.0, 2e6, 0, 1}, {25.0, 0.0, 1e7, 0, 1}};
  const double damage = MinerDamage(block, curve, factors, kMPa);
  EXPECT_NEAR(damage, 0.50126 + 0.35333, 2e-5);  // hand figures to 5 digits
  EXPECT_NEAR(MinerDamage({block[0]}, curve, factors, kMPa), 0.50126, 1e-5);
  EXPECT_NEAR(MinerDamage({block[1]}, curve, factors, kMPa), 0.35333, 1e-5);
  EXPECT_EQ(MinerDamage({block[2]}, curve, factors, kMPa), 0.0);
  EXPECT_NEAR(EquivalentRangeAt2e6(damage, curve, factors) / kMPa, 66.015, 1e-3);
  // D = 1 exactly when the factored equivalent range is the detail category.
  EXPECT_NEAR(EquivalentRangeAt2e6(1.0, curve, factors), 80 * kMPa / 1.15, 1e-6);
  EXPECT_EQ(EquivalentRangeAt2e6(0.0, curve, factors), 0.0);
}

TEST(FatigueDamage, KneeAndCutOffAsSpecified) {
  const SnCurve curve = SnCurve::Eurocode(71 * kMPa);
  const double knee = 71 * kMPa * std::pow(0.4, 1.0 / 3.0);
  const double cutoff = knee * std::pow(0.05, 0.2);
  EXPECT_NEAR(curve.CyclesToFailure(71 * kMPa), 2e6, 1e-6);
  // Continuous at the knee, slope 3 above and 5 below it.
  EXPECT_NEAR(curve.CyclesToFailure(knee), 5e6, 1e-6);
  EXPECT_NEAR(curve.CyclesToFailure(knee * (1 + 1e-9)), 5e6, 1e-1);
  EXPECT_NEAR(curve.CyclesToFailure(knee * (1 - 1e-9)), 5e6, 1e-1);
  EXPECT_NEAR(curve.CyclesToFailure(2.0 * knee), 5e6 / 8.0, 1e-6);
  EXPECT_NEAR(curve.CyclesToFailure(0.8 * knee), 5e6 / std::pow(0.8, 5), 1e-4);
  // The cut-off: 1e8 at it, no damage just below it or at zero.
  EXPECT_NEAR(curve.CyclesToFailure(cutoff), 1e8, 1e-4);
  EXPECT_EQ(curve.CyclesToFailure(cutoff * (1 - 1e-12)), std::numeric_limits<double>::infinity());
  EXPECT_EQ(curve.CyclesToFailure(0.0), std::numeric_limits<double>::infinity());
  // The inverse.
  EXPECT_NEAR(curve.RangeAt(2e6), 71 * kMPa, 1e-6);
  EXPECT_NEAR(curve.RangeAt(5e6), knee, 1e-6);
  EXPECT_NEAR(curve.RangeAt(1e7), knee * std::pow(0.5, 0.2), 1e-6);
  EXPECT_NEAR(curve.RangeAt(1e12), cutoff, 1e-6);
  // Other slopes and knee.
  const SnCurve shear = SnCurve::Eurocode(100 * kMPa, 5.0, 5.0, 2e6, 1e8);
  EXPECT_NEAR(shear.CyclesToFailure(50 * kMPa), 2e6 * 32.0, 1e-3);
}

TEST(FatigueDamage, ExplicitPointsReproduceTheEurocodeCurve) {
  const SnCurve en = SnCurve::Eurocode(90 * kMPa);
  const SnCurve points = SnCurve::FromPoints({{2e6, en.points()[0].range_Pa}, {5e6, en.points()[1].range_Pa},
                                              {1e8, en.points()[2].range_Pa}});
  for (const double range : {400.0, 90.0, 70.0, 66.3, 60.0, 49.5, 40.0, 30.0}) {
    const double a = en.CyclesToFailure(range * kMPa), b = points.CyclesToFailure(range * kMPa);
    if (std::isinf(a)) EXPECT_TRUE(std::isinf(b)) << range;
    else EXPECT_NEAR(b / a, 1.0, 1e-12) << range;
  }
}

TEST(FatigueDamage, NonPositiveOrRisingCurvesAreRejected) {
  auto expect_error = [](auto make, const std::string& fragment) {
    try {
      make();
      ADD_FAILURE() << "expected InputError with " << fragment;
    } catch (const InputError& e) {
      EXPECT_NE(std::string(e.what()).find(fragment), std::string::npos) << e.what();
    }
  };
  expect_error([] { SnCurve::Eurocode(0.0, 3, 5, 5e6, 1e8, "f.toml: fatigue"); }, "f.toml: fatigue: delta_sigma_c = 0");
  expect_error([] { SnCurve::Eurocode(-71e6, 3, 5, 5e6, 1e8, "f"); }, "delta_sigma_c = -71000000");
  expect_error([] { SnCurve::Eurocode(71e6, 0.0, 5, 5e6, 1e8, "f"); }, "m1 = 0");
  expect_error([] { SnCurve::Eurocode(71e6, 3, 5, 5e6, 4e6, "f"); }, "cutoff_cycles = 4000000");
  expect_error([] { SnCurve::FromPoints({{1e6, 100e6}}, "p"); }, "expected at least 2");
  expect_error([] { SnCurve::FromPoints({{1e6, 100e6}, {2e6, 0.0}}, "p"); }, "p[1]: [2000000, 0]");
  expect_error([] { SnCurve::FromPoints({{1e6, 100e6}, {2e6, 120e6}}, "p"); }, "smaller range");
}

}  // namespace
}  // namespace simchair::fatigue_damage_test
