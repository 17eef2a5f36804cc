// Eq. (2) of the paper: values, the sign convention (a righting moment), and
// the inverse used to synthesise pull tests.
#include "characteristics/liner_moment_equation.h"

#include <gtest/gtest.h>

#include <cmath>
#include <filesystem>
#include <numbers>

namespace simchair::liner_moment_equation_test {
namespace {

constexpr double kDeg = std::numbers::pi / 180.0;

PullTestGeometry Bundled() {
  static const std::filesystem::path file{SIMCHAIR_SOURCE_DIR "/data/reference/pulltest/pulltest-geometry.toml"};
  return ReadPullTestGeometry(file);
}

TEST(LinerMomentEquation, MatchesAnIndependentEvaluation) {
  // Values from a separate Python evaluation of Eq. (2) as printed in the
  // paper, for lines 14 and 26 of the bundled CSV.
  const PullTestGeometry g = Bundled();
  EXPECT_NEAR(LinerMomentFromPullTest(g, 1.49, 2.949 * kDeg, 0.4016 * kDeg, 0.2032 * kDeg), -80.60128930072086, 1e-9);
  EXPECT_NEAR(LinerMomentFromPullTest(g, 701.63, -1.584 * kDeg, 15.5497 * kDeg, 13.2278 * kDeg), -1027.792501115207,
              1e-9);
}

TEST(LinerMomentEquation, IsARightingMomentInTheProjectConvention) {
  // A pull F > 0 drives phi positive; for a held carrier at phi > 0 the liner
  // must answer with a moment about +y0 that is negative.
  const PullTestGeometry g = Bundled();
  EXPECT_LT(PullLeverOfEquation2(g, 0.0, 5 * kDeg, 4 * kDeg), 0.0);
  // Carrier held at phi = 0 by the liner alone: the curve's M(0) = 0 needs only
  // the pull that balances the weights' small offset moment.
  const double F0 = PullForceForLinerMoment(g, 0.0, 0.0, 0.0, 0.0);
  EXPECT_NEAR(LinerMomentFromPullTest(g, F0, 0.0, 0.0, 0.0), 0.0, 1e-9);
  // More pull at the same phi needs more righting moment (more negative).
  EXPECT_LT(LinerMomentFromPullTest(g, F0 + 100.0, 0.0, 0.0, 0.0), 0.0);
  // The bundled data: positive pulls sit at phi > 0 with negative moments.
  const PullTest test =
      ReadPullTest(std::string(SIMCHAIR_SOURCE_DIR) + "/data/reference/pulltest/liner-pulltest.csv");
  for (const PullTestPoint& p : test.points) {
    if (p.F_pull_N > 50.0) {
      EXPECT_GT(p.phi_rad, 0.0) << "line " << p.line;
      EXPECT_LT(LinerMomentFromPullTest(g, p), 0.0) << "line " << p.line;
    }
  }
}

TEST(LinerMomentEquation, InverseRoundTrips) {
  const PullTestGeometry g = Bundled();
  for (double M : {-900.0, -30.0, 0.0, 400.0}) {
    const double F = PullForceForLinerMoment(g, M, 3 * kDeg, 7 * kDeg, 6 * kDeg);
    EXPECT_NEAR(LinerMomentFromPullTest(g, F, 3 * kDeg, 7 * kDeg, 6 * kDeg), M, 1e-9);
  }
}

TEST(LinerMomentEquation, IsAffineInThePull) {
  const PullTestGeometry g = Bundled();
  const double a = 2 * kDeg, phi = -6 * kDeg, beta = -5 * kDeg;
  const double m0 = LinerMomentFromPullTest(g, 0.0, a, phi, beta);
  EXPECT_NEAR(m0, WeightMomentOfEquation2(g, phi, beta), 1e-12);
  EXPECT_NEAR(LinerMomentFromPullTest(g, 250.0, a, phi, beta) - m0, 250.0 * PullLeverOfEquation2(g, a, phi, beta),
              1e-9);
}

}  // namespace
}  // namespace simchair::liner_moment_equation_test
