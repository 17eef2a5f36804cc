#include "core/interpolation.h"

#include <algorithm>
#include <cmath>
#include <sstream>

#include "core/error.h"

namespace simchair {
namespace {

std::string FormatArgument(double v) {
  std::ostringstream os;
  os.precision(8);
  os << v;
  return os.str();
}

// Fritsch & Carlson (1980): start from three-point slopes, set them to zero
// at local extrema, and scale them into the monotonicity region
// alpha^2 + beta^2 <= 9 of each interval.
Eigen::VectorXd MonotoneSlopes(const Eigen::VectorXd& x, const Eigen::VectorXd& y) {
  const Eigen::Index n = x.size();
  Eigen::VectorXd secant(n - 1);
  for (Eigen::Index i = 0; i + 1 < n; ++i) secant(i) = (y(i + 1) - y(i)) / (x(i + 1) - x(i));
  Eigen::VectorXd m(n);
  // End slopes: the one-sided three-point formula, kept shape-preserving
  // (Moler's pchip end condition), so the ends are as accurate as the interior.
  auto end_slope = [](double h0, double h1, double s0, double s1) {
    double d = ((2 * h0 + h1) * s0 - h0 * s1) / (h0 + h1);
    if (d * s0 <= 0) d = 0;
    else if (s0 * s1 <= 0 && std::abs(d) > std::abs(3 * s0)) d = 3 * s0;
    return d;
  };
  if (n == 2) {
    m(0) = m(1) = secant(0);
  } else {
    m(0) = end_slope(x(1) - x(0), x(2) - x(1), secant(0), secant(1));
    m(n - 1) = end_slope(x(n - 1) - x(n - 2), x(n - 2) - x(n - 3), secant(n - 2), secant(n - 3));
  }
  for (Eigen::Index i = 1; i + 1 < n; ++i)
    m(i) = (secant(i - 1) * secant(i) <= 0.0) ? 0.0 : 0.5 * (secant(i - 1) + secant(i));
  for (Eigen::Index i = 0; i + 1 < n; ++i) {
    if (secant(i) == 0.0) {
      m(i) = 0.0;
      m(i + 1) = 0.0;
      continue;
    }
    const double alpha = m(i) / secant(i);
    const double beta = m(i + 1) / secant(i);
    const double r2 = alpha * alpha + beta * beta;
    if (r2 > 9.0) {
      const double tau = 3.0 / std::sqrt(r2);
      m(i) = tau * alpha * secant(i);
      m(i + 1) = tau * beta * secant(i);
    }
  }
  return m;
}

void CheckAbscissa(const Eigen::VectorXd& x, const std::string& name) {
  if (x.size() < 2) throw InputError(name + ": needs at least two points, got " + std::to_string(x.size()));
  for (Eigen::Index i = 0; i < x.size(); ++i) {
    if (!std::isfinite(x(i))) throw InputError(name + ": non-finite argument at point " + std::to_string(i + 1));
    if (i > 0 && !(x(i) > x(i - 1)))
      throw InputError(name + ": arguments not strictly increasing at point " + std::to_string(i + 1) + " (" +
                       FormatArgument(x(i - 1)) + " then " + FormatArgument(x(i)) + ")");
  }
}

}  // namespace

TabulatedCurve::TabulatedCurve(Eigen::VectorXd x, Eigen::VectorXd y, Interpolation interpolation,
                               OutOfRange out_of_range, std::string name)
    : x_(std::move(x)), y_(std::move(y)), interpolation_(interpolation), out_of_range_(out_of_range),
      name_(std::move(name)) {
  CheckAbscissa(x_, name_);
  if (y_.size() != x_.size())
    throw InputError(name_ + ": " + std::to_string(y_.size()) + " values for " + std::to_string(x_.size()) + " arguments");
  if (!y_.allFinite()) throw InputError(name_ + ": non-finite value in the table");
  if (interpolation_ == Interpolation::kMonotoneCubic) slopes_ = MonotoneSlopes(x_, y_);
}

TabulatedCurve::TabulatedCurve(Eigen::VectorXd x, Eigen::VectorXd y, Eigen::VectorXd dydx, OutOfRange out_of_range,
                               std::string name)
    : TabulatedCurve(std::move(x), std::move(y), Interpolation::kLinear, out_of_range, std::move(name)) {
  if (dydx.size() != x_.size() || !dydx.allFinite())
    throw InputError(name_ + ": expected one finite slope per point, got " + std::to_string(dydx.size()));
  interpolation_ = Interpolation::kMonotoneCubic;  // same Hermite evaluation, given slopes
  slopes_ = std::move(dydx);
}

void TabulatedCurve::CheckRange(double x) const {
  if (!std::isfinite(x)) throw InputError(name_ + ": evaluated at a non-finite argument");
  if (out_of_range_ == OutOfRange::kError && (x < x_min() || x > x_max()))
    throw InputError(name_ + ": argument " + FormatArgument(x) + " outside the table's range [" + FormatArgument(x_min()) + ", " +
                     FormatArgument(x_max()) + "] and the table's out-of-range policy is 'error'");
}

Eigen::Index TabulatedCurve::Segment(double x) const {
  const auto it = std::upper_bound(x_.data(), x_.data() + x_.size(), x);
  const Eigen::Index i = static_cast<Eigen::Index>(it - x_.data()) - 1;
  return std::clamp<Eigen::Index>(i, 0, x_.size() - 2);
}

double TabulatedCurve::Value(double x) const {
  CheckRange(x);
  if (x < x_min() || x > x_max()) {
    const bool below = x < x_min();
    const double x_end = below ? x_min() : x_max();
    const double y_end = below ? y_(0) : y_(y_.size() - 1);
    if (out_of_range_ == OutOfRange::kClamp) return y_end;
    return y_end + Slope(x_end) * (x - x_end);
  }
  const Eigen::Index i = Segment(x);
  const double h = x_(i + 1) - x_(i);
  const double t = (x - x_(i)) / h;
  if (interpolation_ == Interpolation::kLinear) return y_(i) + t * (y_(i + 1) - y_(i));
  const double t2 = t * t, t3 = t2 * t;
  return (2 * t3 - 3 * t2 + 1) * y_(i) + (t3 - 2 * t2 + t) * h * slopes_(i) + (-2 * t3 + 3 * t2) * y_(i + 1) +
         (t3 - t2) * h * slopes_(i + 1);
}

double TabulatedCurve::Slope(double x) const {
  CheckRange(x);
  if (x < x_min() || x > x_max()) {
    if (out_of_range_ == OutOfRange::kClamp) return 0.0;
    x = x < x_min() ? x_min() : x_max();
  }
  const Eigen::Index i = Segment(x);
  const double h = x_(i + 1) - x_(i);
  if (interpolation_ == Interpolation::kLinear) return (y_(i + 1) - y_(i)) / h;
  const double t = (x - x_(i)) / h;
  const double t2 = t * t;
  return ((6 * t2 - 6 * t) * y_(i) + (-6 * t2 + 6 * t) * y_(i + 1)) / h + (3 * t2 - 4 * t + 1) * slopes_(i) +
         (3 * t2 - 2 * t) * slopes_(i + 1);
}

TabulatedSurface::TabulatedSurface(Eigen::VectorXd x, Eigen::VectorXd y, Eigen::MatrixXd z, OutOfRange out_of_range,
                                   std::string name)
    : x_(std::move(x)), y_(std::move(y)), z_(std::move(z)), out_of_range_(out_of_range), name_(std::move(name)) {
  CheckAbscissa(x_, name_ + " (first argument)");
  CheckAbscissa(y_, name_ + " (second argument)");
  if (z_.rows() != x_.size() || z_.cols() != y_.size())
    throw InputError(name_ + ": value grid is " + std::to_string(z_.rows()) + " x " + std::to_string(z_.cols()) +
                     ", expected " + std::to_string(x_.size()) + " x " + std::to_string(y_.size()));
  if (!z_.allFinite()) throw InputError(name_ + ": non-finite value in the table");
}

double TabulatedSurface::Value(double x, double y) const {
  if (!std::isfinite(x) || !std::isfinite(y)) throw InputError(name_ + ": evaluated at a non-finite argument");
  auto locate = [&](const Eigen::VectorXd& grid, double& v, const char* which) {
    const double lo = grid(0), hi = grid(grid.size() - 1);
    if (v < lo || v > hi) {
      if (out_of_range_ == OutOfRange::kError)
        throw InputError(name_ + ": " + which + " argument " + FormatArgument(v) + " outside the table's range [" +
                         FormatArgument(lo) + ", " + FormatArgument(hi) + "] and the table's out-of-range policy is 'error'");
      if (out_of_range_ == OutOfRange::kClamp) v = std::clamp(v, lo, hi);
    }
    const auto it = std::upper_bound(grid.data(), grid.data() + grid.size(), v);
    return std::clamp<Eigen::Index>(static_cast<Eigen::Index>(it - grid.data()) - 1, 0, grid.size() - 2);
  };
  const Eigen::Index i = locate(x_, x, "first");
  const Eigen::Index j = locate(y_, y, "second");
  const double s = (x - x_(i)) / (x_(i + 1) - x_(i));
  const double t = (y - y_(j)) / (y_(j + 1) - y_(j));
  return (1 - s) * (1 - t) * z_(i, j) + s * (1 - t) * z_(i + 1, j) + (1 - s) * t * z_(i, j + 1) +
         s * t * z_(i + 1, j + 1);
}

}  // namespace simchair
