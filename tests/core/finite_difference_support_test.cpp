// The shared derivative checker (tests/support/finite_difference.h) itself:
// it reproduces a closed-form Jacobian and it fails on a wrong one.
#include <gtest/gtest.h>

#include <cmath>

#include "tests/support/finite_difference.h"

namespace simchair::finite_difference_support_test {

// f(x) = (sin x0 * x1, x0^2 + exp(x1), x0 x1^3): J in closed form.
Eigen::VectorXd F(const Eigen::VectorXd& x) {
  return Eigen::Vector3d(std::sin(x(0)) * x(1), x(0) * x(0) + std::exp(x(1)), x(0) * std::pow(x(1), 3));
}
Eigen::MatrixXd J(const Eigen::VectorXd& x) {
  Eigen::MatrixXd j(3, 2);
  j << std::cos(x(0)) * x(1), std::sin(x(0)), 2 * x(0), std::exp(x(1)), std::pow(x(1), 3), 3 * x(0) * x(1) * x(1);
  return j;
}

TEST(FiniteDifferenceSupport, ReproducesAClosedFormJacobianAndRejectsAWrongOne) {
  const Eigen::Vector2d x(0.7, -1.3);
  const Eigen::MatrixXd numeric = testing::CentralDifferenceJacobian(F, x, 1e-6);
  // Truncation h^2 |f'''| / 6 ~ 1e-12 here, round-off eps |f| / h ~ 1e-10.
  EXPECT_TRUE(testing::MatchesCentralDifferences(J(x), numeric, 1e-8));
  Eigen::MatrixXd wrong = J(x);
  wrong(2, 1) *= 1.0 + 1e-5;  // one entry off by 10 ppm
  const ::testing::AssertionResult r = testing::MatchesCentralDifferences(wrong, numeric, 1e-8);
  EXPECT_FALSE(r);
  EXPECT_NE(std::string(r.message()).find("worst entry (2, 1)"), std::string::npos) << r.message();
  // The gradient of a scalar function.
  const Eigen::VectorXd g =
      testing::CentralDifferenceGradient([](const Eigen::VectorXd& y) { return y.squaredNorm(); }, x, 1e-6);
  EXPECT_NEAR(g(0), 2 * x(0), 1e-9);
  EXPECT_NEAR(g(1), 2 * x(1), 1e-9);
}

}  // namespace simchair::finite_difference_support_test
