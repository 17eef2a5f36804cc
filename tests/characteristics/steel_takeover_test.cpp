// Where the steel takes over behind the rubber (issue 26): a rubber layer
// between two rigid bodies, springs in series. Past the rubber's deepest
// computed depth the incremental stiffness is the series combination of the
// locked layer and the steel (the steel's alone for a rigid layer); for the
// guide ring, the series spring becomes the steel ring k1 alone. The tangent
// the combine stage and the tests rely on (SeriesSpring::ArmStiffness)
// against central differences, on the rubber and on the steel.
#include "characteristics/steel_takeover.h"

#include <gtest/gtest.h>

#include <cmath>
#include <limits>
#include <numbers>

#include "characteristics/series_spring.h"
#include "core/error.h"
#include "tests/support/finite_difference.h"

namespace simchair::steel_takeover_test {
namespace {

constexpr double kDeg = std::numbers::pi / 180.0;
constexpr double kInf = std::numeric_limits<double>::infinity();

// A stiffening rubber curve F = a d + b d^3 on 0 .. 16.25 mm (the reference insert's depth).
void RubberCurve(Eigen::VectorXd* d, Eigen::VectorXd* F) {
  const int rows = 41;
  d->resize(rows);
  F->resize(rows);
  for (int i = 0; i < rows; ++i) {
    (*d)(i) = 0.01625 * i / (rows - 1);
    (*F)(i) = 4.0e5 * (*d)(i) + 3.0e9 * std::pow((*d)(i), 3);
  }
}

TEST(SteelTakeover, SeriesStiffnessIsTheClosedForm) {
  EXPECT_DOUBLE_EQ(SeriesStiffness(3.0e7, 6.0e7), 2.0e7);  // 1/k = 1/3e7 + 1/6e7
  EXPECT_DOUBLE_EQ(SeriesStiffness(4.0e7, kInf), 4.0e7);   // a rigid layer: the steel alone
  EXPECT_DOUBLE_EQ(SeriesStiffness(kInf, 5.0e6), 5.0e6);
}

TEST(SteelTakeover, InsertPastTheRubberRisesWithTheSteelInSeriesWithTheLockedLayer) {
  Eigen::VectorXd d, F;
  RubberCurve(&d, &F);
  const double k_steel = 4.0e7, k_layer = 1.2e8;
  for (const double layer : {kInf, k_layer}) {
    const RubberCurveOnSteel c = ContinueOnSteel(d, F, k_steel, 0.01625, 8, "test insert", layer);
    const double k_expected = layer == kInf ? k_steel : 1.0 / (1.0 / k_steel + 1.0 / k_layer);  // 3e7
    EXPECT_DOUBLE_EQ(c.steel_from_depth_m, 0.01625);
    EXPECT_NEAR(c.stiffness_past_N_per_m, k_expected, 1e-9 * k_expected);
    // The rubber's rows are kept; every row past them is on the steel's line.
    ASSERT_EQ(c.depth_m.size(), d.size() + 8);
    EXPECT_EQ(c.depth_m.head(d.size()), d);
    EXPECT_EQ(c.force_N.head(d.size()), F);
    for (Eigen::Index i = d.size(); i < c.depth_m.size(); ++i) {
      EXPECT_GT(c.depth_m(i), c.depth_m(i - 1));
      const double incremental = (c.force_N(i) - c.force_N(i - 1)) / (c.depth_m(i) - c.depth_m(i - 1));
      EXPECT_NEAR(incremental, k_expected, 1e-7 * k_expected) << "row " << i;
      EXPECT_NEAR(c.force_N(i), F(F.size() - 1) + k_expected * (c.depth_m(i) - 0.01625), 1e-6 * c.force_N(i));
    }
    EXPECT_NEAR(c.depth_m(c.depth_m.size() - 1), 2.0 * 0.01625, 1e-15);
  }
}

TEST(SteelTakeover, ErrorsNameTheCurveAndTheStiffness) {
  Eigen::VectorXd d, F;
  RubberCurve(&d, &F);
  EXPECT_THROW(ContinueOnSteel(d, F, 0.0, 0.01, 8, "insert"), InputError);
  EXPECT_THROW(ContinueOnSteel(d, F, std::nan(""), 0.01, 8, "insert"), InputError);
  EXPECT_THROW(ContinueOnSteel(d, F, 4e7, 0.0, 8, "insert"), InputError);
  // A "steel" softer than the rubber's last segment (~2.8e6 N/m) is not what takes over.
  try {
    ContinueOnSteel(d, F, 1.0e6, 0.01, 8, "insert.csv");
    ADD_FAILURE() << "expected an InputError";
  } catch (const InputError& e) {
    EXPECT_NE(std::string(e.what()).find("insert.csv"), std::string::npos) << e.what();
    EXPECT_NE(std::string(e.what()).find("softer than the rubber"), std::string::npos) << e.what();
    EXPECT_NE(std::string(e.what()).find("hold_down_ring.steel_stiffness"), std::string::npos) << e.what();
  }
}

// A cushion at a constant angle alpha with F_res = k2 d on 0 .. 12 mm.
CushionCharacteristic LinearCushion(double k2, double alpha) {
  const int rows = 25;
  Eigen::VectorXd d(rows), F(rows), a(rows);
  for (int i = 0; i < rows; ++i) {
    d(i) = 0.012 * i / (rows - 1);
    F(i) = k2 * d(i);
    a(i) = alpha;
  }
  return CushionCharacteristic(d, F, a, "test cushion");
}

TEST(SteelTakeover, GuideRingOnTheSteelIsTheRingK1Alone) {
  const double k_rr = 1.2e7, k2 = 8.0e5;
  Eigen::Matrix2d K;
  K << k_rr, 0.0, 0.0, 3.0e7;
  const SeriesSpring spring = SeriesSpring(K, LinearCushion(k2, 90.0 * kDeg)).WithSteelPastRubber();
  const double D_end = spring.max_arm_depth_m();
  // On the rubber: the springs in series; at the rubber's end the arm depth is d_e + F/k_rr.
  EXPECT_NEAR(D_end, 0.012 + k2 * 0.012 / k_rr, 1e-15);
  const SeriesSpring::Solution on_rubber = spring.Solve(0.5 * D_end);
  EXPECT_FALSE(on_rubber.on_steel);
  EXPECT_NEAR(spring.ArmStiffness(on_rubber)(0), 1.0 / (1.0 / k_rr + 1.0 / k2), 1e-9 * k2);
  // Past it: the rubber locked at its deepest depth, the force rising with k_rr alone.
  for (const double extra : {1e-4, 3e-3, 0.02}) {
    const SeriesSpring::Solution s = spring.Solve(D_end + extra);
    EXPECT_TRUE(s.on_steel);
    EXPECT_DOUBLE_EQ(s.rubber_depth_m, 0.012);
    EXPECT_NEAR(s.F_arm_N(0), k2 * 0.012 + k_rr * extra, 1e-9 * s.F_arm_N(0));
    EXPECT_NEAR(s.F_arm_N(1), 0.0, 1e-9);
    EXPECT_NEAR(s.arm_depth_m, D_end + extra, 1e-15);
    EXPECT_NEAR(spring.ArmStiffness(s)(0), k_rr, 1e-9 * k_rr);
  }
  // A spring not continued on the steel still refuses such depths.
  EXPECT_THROW(SeriesSpring(K, LinearCushion(k2, 90.0 * kDeg)).Solve(D_end + 1e-3), InputError);
  EXPECT_THROW(SeriesSpring::WithRigidRing(LinearCushion(k2, 90.0 * kDeg)).WithSteelPastRubber(), InputError);
}

TEST(SteelTakeover, CoupledRingOnTheSteelHasTheRadialComplianceAlongTheForce) {
  // F at alpha = 70 deg on a coupled k1: dF/dD = e / (k1^-1 e)_r.
  Eigen::Matrix2d K;
  K << 1.2e7, -2.0e6, -2.0e6, 9.0e6;
  const double alpha = 70.0 * kDeg;
  const SeriesSpring spring = SeriesSpring(K, LinearCushion(8.0e5, alpha)).WithSteelPastRubber();
  const Eigen::Vector2d e(std::sin(alpha), std::cos(alpha));
  const double c_along = (K.inverse() * e)(0);
  const SeriesSpring::Solution s = spring.Solve(spring.max_arm_depth_m() + 4e-3);
  EXPECT_NEAR(spring.ArmStiffness(s).norm(), 1.0 / c_along, 1e-9 / c_along);
  EXPECT_NEAR(std::atan2(s.F_arm_N(0), s.F_arm_N(1)), alpha, 1e-12);
  // The ring equilibrium holds: k1 u = -F.
  EXPECT_LT((K * s.u_ring_m + s.F_arm_N).norm(), 1e-9 * s.F_arm_N.norm());
}

TEST(SteelTakeover, ArmStiffnessMatchesCentralDifferences) {
  // A stiffening cushion whose direction turns with depth, on a coupled ring:
  // dF/dD on the rubber (implicit differentiation of R(u; D) = 0) and on the
  // steel, against (F(D + h) - F(D - h)) / 2h with h = 1e-7 m (truncation
  // ~h^2 F''' / 6, far below the 1e-5 relative tolerance).
  const int rows = 61;
  Eigen::VectorXd d(rows), F(rows), a(rows);
  for (int i = 0; i < rows; ++i) {
    d(i) = 0.012 * i / (rows - 1);
    F(i) = 2.0e5 * d(i) + 4.0e9 * std::pow(d(i), 3);
    a(i) = (90.0 - 25.0 * d(i) / 0.012) * kDeg;
  }
  Eigen::Matrix2d K;
  K << 1.2e7, -2.0e6, -2.0e6, 9.0e6;
  const SeriesSpring spring = SeriesSpring(K, CushionCharacteristic(d, F, a, "turning cushion")).WithSteelPastRubber();
  const double D_end = spring.max_arm_depth_m();
  for (const double D : {0.3 * D_end, 0.8 * D_end, D_end + 2e-3, D_end + 0.015}) {
    const Eigen::Vector2d tangent = spring.ArmStiffness(spring.Solve(D));
    const Eigen::MatrixXd fd = testing::CentralDifferenceJacobian(
        [&](const Eigen::VectorXd& x) -> Eigen::VectorXd { return spring.Solve(x(0)).F_arm_N; },
        Eigen::VectorXd::Constant(1, D), 1e-7);
    EXPECT_NEAR((tangent - fd.col(0)).norm(), 0.0, 1e-5 * tangent.norm()) << "D = " << D;
  }
}

}  // namespace
}  // namespace simchair::steel_takeover_test
