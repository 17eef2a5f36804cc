// The hold-down ring's moment table from the insert's force-depth curve.
#include "characteristics/hold_down_ring_moment.h"

#include <gtest/gtest.h>

#include <numbers>

#include "core/error.h"

namespace simchair::hold_down_ring_moment_test {
namespace {

constexpr double kDeg = std::numbers::pi / 180.0;

TEST(HoldDownRingMoment, LinearInsertGivesLeverSquaredStiffness) {
  // F = k d and d = lever (phi_c - phi) give M = k lever^2 (phi_c - phi).
  const double k = 4.0e6, lever = 0.18, phi_c = -11.0 * kDeg;
  Eigen::VectorXd d = Eigen::VectorXd::LinSpaced(11, 0.0, 0.01);
  const HoldDownRingMoment m = HoldDownRingMomentFromInsert(d, k * d, lever, phi_c, "insert");
  ASSERT_EQ(m.phi_rad.size(), 11);
  EXPECT_DOUBLE_EQ(m.phi_rad(10), phi_c);
  EXPECT_EQ(m.M_Nm(10), 0.0);
  EXPECT_NEAR(m.phi_rad(0), phi_c - 0.01 / lever, 1e-15);
  for (Eigen::Index i = 0; i < 11; ++i) {
    if (i > 0) {
      EXPECT_GT(m.phi_rad(i), m.phi_rad(i - 1));
    }
    EXPECT_NEAR(m.M_Nm(i), k * lever * lever * (phi_c - m.phi_rad(i)), 1e-9 * k * lever * 0.01);
    EXPECT_GE(m.M_Nm(i), 0.0);  // pushes phi back up
  }
}

TEST(HoldDownRingMoment, IsWorkConjugate) {
  // M dphi = -F dd along the table: the trapezoidal work agrees both ways.
  Eigen::VectorXd d = Eigen::VectorXd::LinSpaced(21, 0.0, 0.012);
  Eigen::VectorXd F = (5e5 * d.array() + 3e9 * d.array().cube()).matrix();
  const HoldDownRingMoment m = HoldDownRingMomentFromInsert(d, F, 0.2, -0.15, "insert");
  double work_F = 0.0, work_M = 0.0;
  for (Eigen::Index i = 1; i < 21; ++i) {
    work_F += 0.5 * (F(i) + F(i - 1)) * (d(i) - d(i - 1));
    work_M += 0.5 * (m.M_Nm(i) + m.M_Nm(i - 1)) * (m.phi_rad(i) - m.phi_rad(i - 1));
  }
  EXPECT_NEAR(work_M, work_F, 1e-12 * work_F);
}

TEST(HoldDownRingMoment, TableStartingDeeperGetsTheContactPoint) {
  Eigen::VectorXd d(3), F(3);
  d << 0.001, 0.002, 0.004;
  F << 10.0, 30.0, 90.0;
  const HoldDownRingMoment m = HoldDownRingMomentFromInsert(d, F, 0.2, -0.2, "insert");
  ASSERT_EQ(m.phi_rad.size(), 4);
  EXPECT_EQ(m.phi_rad(3), -0.2);
  EXPECT_EQ(m.M_Nm(3), 0.0);
  EXPECT_NEAR(m.M_Nm(0), 0.2 * 90.0, 1e-12);
}

TEST(HoldDownRingMoment, BadTables) {
  Eigen::VectorXd d(3), F(3);
  d << 0.0, 0.002, 0.002;
  F << 0.0, 30.0, 90.0;
  EXPECT_THROW(HoldDownRingMomentFromInsert(d, F, 0.2, -0.2, "insert"), InputError);
  d << 0.0, 0.002, 0.004;
  F << 5.0, 30.0, 90.0;
  EXPECT_THROW(HoldDownRingMomentFromInsert(d, F, 0.2, -0.2, "insert"), InputError);
  F << 0.0, -30.0, 90.0;
  EXPECT_THROW(HoldDownRingMomentFromInsert(d, F, 0.2, -0.2, "insert"), InputError);
  F << 0.0, 30.0, 90.0;
  EXPECT_THROW(HoldDownRingMomentFromInsert(d, F, 0.0, -0.2, "insert"), InputError);
}

}  // namespace
}  // namespace simchair::hold_down_ring_moment_test
