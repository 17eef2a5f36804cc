// SeriesSpring: steel ring k1 in series with the rubber cushion (paper Fig. 10)
// against closed forms, its Newton Jacobian against central differences, and
// independence of the Newton start.
#include "characteristics/series_spring.h"

#include <gtest/gtest.h>

#include <cmath>
#include <numbers>

#include "core/error.h"
#include "tests/support/finite_difference.h"

namespace simchair::series_spring_test {
namespace {

constexpr double kDeg = std::numbers::pi / 180.0;

// A cushion table F_res(d) at a constant angle alpha from the vertical.
CushionCharacteristic Cushion(const std::function<double(double)>& F_res, double alpha, double max_depth = 0.02,
                              int rows = 41) {
  Eigen::VectorXd d(rows), F(rows), a(rows);
  for (int i = 0; i < rows; ++i) {
    d(i) = max_depth * i / (rows - 1);
    F(i) = F_res(d(i));
    a(i) = alpha;
  }
  return CushionCharacteristic(d, F, a, "test cushion");
}

// A stiffening cushion whose direction turns with depth (friction).
CushionCharacteristic NonlinearCushion() {
  const int rows = 61;
  Eigen::VectorXd d(rows), F(rows), a(rows);
  for (int i = 0; i < rows; ++i) {
    d(i) = 0.02 * i / (rows - 1);
    F(i) = 2.0e5 * d(i) + 4.0e9 * std::pow(d(i), 3);
    a(i) = (90.0 - 25.0 * d(i) / 0.02) * kDeg;
  }
  return CushionCharacteristic(d, F, a, "nonlinear cushion");
}

TEST(SeriesSpring, LinearSpringsAddCompliances) {
  const double k1 = 3.0e6, k2 = 7.5e5;
  Eigen::Matrix2d K;
  K << k1, 0.0, 0.0, 9.0e6;
  const SeriesSpring spring(K, Cushion([&](double d) { return k2 * d; }, 90.0 * kDeg));
  for (double D : {0.001, 0.004, 0.011}) {
    const SeriesSpring::Solution s = spring.Solve(D);
    const double k = s.F_arm_N(0) / D;
    EXPECT_NEAR(1.0 / k, 1.0 / k1 + 1.0 / k2, 1e-12 / k2) << D;
    EXPECT_NEAR(s.F_arm_N(1), 0.0, 1e-9);
    EXPECT_NEAR(s.u_ring_m(1), 0.0, 1e-18);
    EXPECT_NEAR(s.alpha_rad(), 90.0 * kDeg, 1e-12);
  }
}

TEST(SeriesSpring, RigidSteelReturnsTheRubberCurve) {
  const CushionCharacteristic cushion = NonlinearCushion();
  const SeriesSpring rigid = SeriesSpring::WithRigidRing(cushion);
  Eigen::Matrix2d K;
  K << 1.0e16, 2.0e14, 2.0e14, 3.0e16;  // steel a billion times stiffer than the rubber
  const SeriesSpring stiff(K, cushion);
  for (double D : {0.0005, 0.007, 0.0153, 0.0199}) {
    const Eigen::Vector2d rubber = cushion.Force(D);
    EXPECT_EQ(rigid.Solve(D).F_arm_N, rubber);
    const Eigen::Vector2d F = stiff.Solve(D).F_arm_N;
    EXPECT_NEAR(F(0), rubber(0), 1e-7 * rubber.norm()) << D;
    EXPECT_NEAR(F(1), rubber(1), 1e-7 * rubber.norm()) << D;
  }
}

TEST(SeriesSpring, CoupledRingGivesTheExtraCompliance) {
  // Off-diagonal terms: a horizontal load makes the load point drop (paper,
  // Fig. 11), so the radial compliance is (k1^-1)_rr = k_zz / det k1, more
  // than 1 / k_rr.
  const double k_rr = 4.0e6, k_zz = 2.5e6, k_rz = -1.8e6, k2 = 1.2e6;
  Eigen::Matrix2d K;
  K << k_rr, k_rz, k_rz, k_zz;
  const double C_rr = k_zz / (k_rr * k_zz - k_rz * k_rz), C_zr = -k_rz / (k_rr * k_zz - k_rz * k_rz);
  ASSERT_GT(C_rr, 1.0 / k_rr);
  const SeriesSpring spring(K, Cushion([&](double d) { return k2 * d; }, 90.0 * kDeg));
  const double D = 0.008;
  const SeriesSpring::Solution s = spring.Solve(D);
  EXPECT_NEAR(D / s.F_arm_N(0), C_rr + 1.0 / k2, 1e-12 * (C_rr + 1.0 / k2));
  EXPECT_GT(D / s.F_arm_N(0), 1.0 / k_rr + 1.0 / k2);
  EXPECT_NEAR(s.u_ring_m(1), -C_zr * s.F_arm_N(0), 1e-15);
  EXPECT_LT(s.u_ring_m(1), 0.0);  // the ring drops under the inward push

  // The same with an inclined cushion force (alpha = 70 deg): closed form
  // d = D / (1 + k2 (C_rr sin a + C_rz cos a)).
  const double a = 70.0 * kDeg;
  const SeriesSpring inclined(K, Cushion([&](double d) { return k2 * d; }, a));
  const double d = D / (1.0 + k2 * (C_rr * std::sin(a) + C_zr * std::cos(a)));
  const SeriesSpring::Solution t = inclined.Solve(D);
  EXPECT_NEAR(t.rubber_depth_m, d, 1e-15);
  EXPECT_NEAR(t.F_res_N(), k2 * d, 1e-9);
  EXPECT_NEAR(t.alpha_rad(), a, 1e-12);
}

TEST(SeriesSpring, ResultIsIndependentOfTheNewtonStart) {
  Eigen::Matrix2d K;
  K << 2.0e6, -6.0e5, -6.0e5, 1.5e6;
  const SeriesSpring spring(K, NonlinearCushion());
  for (double D : {0.003, 0.012, 0.02}) {
    const SeriesSpring::Solution reference = spring.Solve(D);
    for (const Eigen::Vector2d& start :
         {Eigen::Vector2d(-D, 0.0), Eigen::Vector2d(0.01, 0.01), Eigen::Vector2d(-0.05, -0.03),
          Eigen::Vector2d(0.2, -0.1)}) {
      const SeriesSpring::Solution s = spring.Solve(D, start);
      EXPECT_NEAR(s.u_ring_m(0), reference.u_ring_m(0), 1e-14) << D;
      EXPECT_NEAR(s.u_ring_m(1), reference.u_ring_m(1), 1e-14) << D;
      EXPECT_NEAR((s.F_arm_N - reference.F_arm_N).norm(), 0.0, 1e-8 * reference.F_res_N()) << D;
    }
  }
}

TEST(SeriesSpring, NewtonMatchesTheExplicitRubberDepthSolution) {
  Eigen::Matrix2d K;
  K << 2.0e6, -6.0e5, -6.0e5, 1.5e6;
  const SeriesSpring spring(K, NonlinearCushion());
  for (double d : {0.0011, 0.0083, 0.0177}) {
    const SeriesSpring::Solution explicit_solution = spring.AtRubberDepth(d);
    EXPECT_GT(explicit_solution.arm_depth_m, d);  // the ring takes up part of the arm's movement
    const SeriesSpring::Solution s = spring.Solve(explicit_solution.arm_depth_m);
    EXPECT_NEAR(s.rubber_depth_m, d, 1e-14);
    EXPECT_LT(s.iterations, 15);
  }
}

TEST(SeriesSpring, JacobianMatchesCentralDifferences) {
  Eigen::Matrix2d K;
  K << 2.0e6, -6.0e5, -4.0e5, 1.5e6;  // deliberately unsymmetric
  const SeriesSpring spring(K, NonlinearCushion());
  for (double D : {0.004, 0.0135}) {
    for (const Eigen::Vector2d& u : {Eigen::Vector2d(-0.0011, 0.0003), Eigen::Vector2d(0.0023, -0.0007)}) {
      const Eigen::Matrix2d J = spring.Jacobian(D, u);
      const Eigen::MatrixXd fd = testing::CentralDifferenceJacobian(
          [&](const Eigen::VectorXd& x) { return spring.Residual(D, Eigen::Vector2d(x)); }, u, 1e-8);
      for (int j = 0; j < 2; ++j)
        EXPECT_NEAR((J.col(j) - fd.col(j)).norm(), 0.0, 1e-6 * J.col(j).norm()) << "column " << j;
    }
  }
}

TEST(SeriesSpring, Errors) {
  Eigen::Matrix2d K;
  K << 2.0e6, 0.0, 0.0, 1.5e6;
  const SeriesSpring spring(K, NonlinearCushion());
  EXPECT_THROW(spring.Solve(spring.max_arm_depth_m() * 1.01), InputError);
  EXPECT_NO_THROW(spring.Solve(spring.max_arm_depth_m()));
  SeriesSpringOptions one;
  one.max_iterations = 1;
  try {
    spring.Solve(0.019, Eigen::Vector2d::Zero(), one);
    FAIL() << "no error";
  } catch (const SolverError& e) {
    EXPECT_NE(std::string(e.what()).find("did not converge"), std::string::npos);
  }
  Eigen::Matrix2d not_stiffness;
  not_stiffness << 1.0e6, 2.0e6, 2.0e6, 1.0e6;
  EXPECT_THROW(SeriesSpring(not_stiffness, NonlinearCushion()), InputError);
  Eigen::VectorXd d(2), F(2), a(2);
  d << 0.0, 0.01;
  F << 0.0, -5.0;
  a << 1.0, 1.0;
  EXPECT_THROW(CushionCharacteristic(d, F, a, "bad"), InputError);
}

}  // namespace
}  // namespace simchair::series_spring_test
