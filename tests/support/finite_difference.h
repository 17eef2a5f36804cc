// Central finite differences for the derivative tests: every tangent,
// gradient and Jacobian a solver relies on is checked against them (as
// Ceres's GradientChecker and Drake's CompareMatrices do), with this one
// loop instead of one written by hand in each test.
//
//   J_fd(:, j) = (f(x + h e_j) - f(x - h e_j)) / (2 h),
//
// truncation error O(h^2 f'''), round-off O(eps |f| / h): h ~ 1e-6 .. 1e-9 of
// the argument's scale, as each test states.
#pragma once

#include <gtest/gtest.h>

#include <Eigen/Core>
#include <sstream>
#include <utility>

namespace simchair::testing {

// f: Eigen::VectorXd -> anything convertible to Eigen::VectorXd (a scalar
// function gives a 1 x n row).
template <typename Function>
Eigen::MatrixXd CentralDifferenceJacobian(const Function& f, const Eigen::VectorXd& x, double h) {
  Eigen::MatrixXd J;
  for (Eigen::Index j = 0; j < x.size(); ++j) {
    Eigen::VectorXd plus = x, minus = x;
    plus(j) += h;
    minus(j) -= h;
    const Eigen::VectorXd column = (Eigen::VectorXd(f(plus)) - Eigen::VectorXd(f(minus))) / (2.0 * h);
    if (j == 0) J.resize(column.size(), x.size());
    J.col(j) = column;
  }
  return J;
}

// The gradient of a scalar function, as a column.
template <typename Function>
Eigen::VectorXd CentralDifferenceGradient(const Function& f, const Eigen::VectorXd& x, double h) {
  return CentralDifferenceJacobian([&](const Eigen::VectorXd& y) { return Eigen::VectorXd::Constant(1, f(y)); }, x, h)
      .transpose();
}

// ||analytic - numeric||_F <= relative ||analytic||_F + absolute; on failure
// the message names the worst entry and both matrices.
inline ::testing::AssertionResult MatchesCentralDifferences(const Eigen::MatrixXd& analytic,
                                                            const Eigen::MatrixXd& numeric, double relative,
                                                            double absolute = 0.0) {
  if (analytic.rows() != numeric.rows() || analytic.cols() != numeric.cols()) {
    return ::testing::AssertionFailure() << "sizes differ: " << analytic.rows() << "x" << analytic.cols() << " vs "
                                         << numeric.rows() << "x" << numeric.cols();
  }
  const double error = (analytic - numeric).norm(), bound = relative * analytic.norm() + absolute;
  if (error <= bound) return ::testing::AssertionSuccess();
  Eigen::Index i = 0, j = 0;
  (analytic - numeric).cwiseAbs().maxCoeff(&i, &j);
  std::ostringstream m;
  m << "||analytic - central differences|| = " << error << " > " << bound << "; worst entry (" << i << ", " << j
    << "): " << analytic(i, j) << " vs " << numeric(i, j) << "\nanalytic:\n"
    << analytic << "\ncentral differences:\n"
    << numeric;
  return ::testing::AssertionFailure() << m.str();
}

}  // namespace simchair::testing
