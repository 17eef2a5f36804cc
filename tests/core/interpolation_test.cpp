// Interpolation: exact on linear data (both forms) and on cubic data (Hermite
// with given slopes), monotone cubic preserves monotonicity without overshoot,
// converges at third order or better, and each out-of-range policy behaves.
#include "core/interpolation.h"

#include <gmock/gmock.h>
#include <gtest/gtest.h>

#include <cmath>

#include "core/error.h"

namespace simchair::interpolation_test {
namespace {

Eigen::VectorXd Grid(double a, double b, int n) { return Eigen::VectorXd::LinSpaced(n, a, b); }

TEST(TabulatedCurve, ExactOnLinearData) {
  const Eigen::VectorXd x = (Eigen::VectorXd(5) << -1.0, -0.3, 0.0, 0.7, 2.0).finished();
  const Eigen::VectorXd y = 3.0 * x.array() - 2.0;
  for (Interpolation kind : {Interpolation::kLinear, Interpolation::kMonotoneCubic}) {
    const TabulatedCurve curve(x, y, kind, OutOfRange::kError, "lin");
    for (double t = -1.0; t <= 2.0; t += 0.0137) {
      EXPECT_NEAR(curve.Value(t), 3 * t - 2, 1e-13);
      EXPECT_NEAR(curve.Slope(t), 3.0, 1e-12);
    }
  }
}

TEST(TabulatedCurve, HermiteWithSlopesExactOnCubicData) {
  const Eigen::VectorXd x = (Eigen::VectorXd(4) << 0.0, 0.4, 1.1, 2.0).finished();
  auto f = [](double t) { return 2 * t * t * t - t * t + 0.5 * t - 1; };
  auto df = [](double t) { return 6 * t * t - 2 * t + 0.5; };
  const Eigen::VectorXd y = x.unaryExpr(f), dy = x.unaryExpr(df);
  const TabulatedCurve curve(x, y, dy, OutOfRange::kError, "cubic");
  for (double t = 0.0; t <= 2.0; t += 0.01) {
    EXPECT_NEAR(curve.Value(t), f(t), 1e-12);
    EXPECT_NEAR(curve.Slope(t), df(t), 1e-11);
  }
}

TEST(TabulatedCurve, MonotoneCubicConvergesOnSmoothData) {
  // Error on a smooth monotone function falls at >= 3rd order with refinement
  // (Fritsch-Carlson slopes are second-order accurate).
  auto f = [](double t) { return std::tanh(2 * t); };
  double previous = 0.0;
  for (int n : {9, 17, 33, 65}) {
    const Eigen::VectorXd x = Grid(-1, 1, n);
    const TabulatedCurve curve(x, x.unaryExpr(f), Interpolation::kMonotoneCubic, OutOfRange::kError, "tanh");
    double error = 0.0;
    for (double t = -1; t <= 1; t += 1e-3) error = std::max(error, std::abs(curve.Value(t) - f(t)));
    if (previous > 0) {
      EXPECT_GT(previous / error, 6.0) << n;  // 2^3 = 8 asymptotically
    }
    previous = error;
  }
}

TEST(TabulatedCurve, MonotoneCubicPreservesMonotonicity) {
  // A step-like table where an ordinary cubic spline overshoots.
  const Eigen::VectorXd x = (Eigen::VectorXd(7) << 0, 1, 2, 3, 4, 5, 6).finished();
  const Eigen::VectorXd y = (Eigen::VectorXd(7) << 0, 0, 0.1, 5, 5.1, 5.1, 5.1).finished();
  const TabulatedCurve curve(x, y, Interpolation::kMonotoneCubic, OutOfRange::kError, "step");
  double last = curve.Value(0);
  for (double t = 0; t <= 6; t += 1e-3) {
    const double v = curve.Value(t);
    EXPECT_GE(v, last - 1e-14) << t;
    EXPECT_GE(v, 0.0 - 1e-14);
    EXPECT_LE(v, 5.1 + 1e-14);
    EXPECT_GE(curve.Slope(t), -1e-12);
    last = v;
  }
  for (int i = 0; i < 7; ++i) EXPECT_DOUBLE_EQ(curve.Value(x(i)), y(i));
}

TEST(TabulatedCurve, OutOfRangePolicies) {
  const Eigen::VectorXd x = (Eigen::VectorXd(3) << 0.0, 1.0, 2.0).finished();
  const Eigen::VectorXd y = (Eigen::VectorXd(3) << 0.0, 2.0, 3.0).finished();
  const TabulatedCurve error(x, y, Interpolation::kLinear, OutOfRange::kError, "hold_down_ring.csv: M_Nm(phi_rad)");
  try {
    error.Value(2.5);
    FAIL();
  } catch (const InputError& e) {
    EXPECT_THAT(std::string(e.what()), ::testing::AllOf(::testing::HasSubstr("hold_down_ring.csv"),
                                                         ::testing::HasSubstr("2.5"), ::testing::HasSubstr("[0, 2]")));
  }
  const TabulatedCurve clamp(x, y, Interpolation::kLinear, OutOfRange::kClamp, "c");
  EXPECT_DOUBLE_EQ(clamp.Value(-1.0), 0.0);
  EXPECT_DOUBLE_EQ(clamp.Value(5.0), 3.0);
  EXPECT_DOUBLE_EQ(clamp.Slope(5.0), 0.0);
  const TabulatedCurve extend(x, y, Interpolation::kLinear, OutOfRange::kLinearExtension, "e");
  EXPECT_DOUBLE_EQ(extend.Value(-1.0), -2.0);
  EXPECT_DOUBLE_EQ(extend.Value(3.0), 4.0);
  EXPECT_THROW(TabulatedCurve(y.reverse(), y, Interpolation::kLinear, OutOfRange::kError, "r"), InputError);
}

TEST(TabulatedSurface, BilinearExactOnBilinearData) {
  const Eigen::VectorXd x = Grid(0, 1, 3), y = Grid(-1, 1, 4);
  Eigen::MatrixXd z(3, 4);
  auto f = [](double a, double b) { return 1 + 2 * a - 3 * b + 0.5 * a * b; };
  for (int i = 0; i < 3; ++i)
    for (int j = 0; j < 4; ++j) z(i, j) = f(x(i), y(j));
  const TabulatedSurface s(x, y, z, OutOfRange::kError, "grid");
  for (double a = 0; a <= 1; a += 0.1)
    for (double b = -1; b <= 1; b += 0.1) EXPECT_NEAR(s.Value(a, b), f(a, b), 1e-13);
  EXPECT_THROW(s.Value(1.5, 0), InputError);
  const TabulatedSurface clamp(x, y, z, OutOfRange::kClamp, "grid");
  EXPECT_NEAR(clamp.Value(1.5, 0), f(1, 0), 1e-13);
}

}  // namespace
}  // namespace simchair::interpolation_test
