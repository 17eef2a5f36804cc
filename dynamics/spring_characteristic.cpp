#include "dynamics/spring_characteristic.h"

#include <algorithm>
#include <sstream>

#include "core/error.h"

namespace simchair {

OutOfRange DeclaredOutOfRangePolicy(const SpringTable& table, const std::string& file_name) {
  const std::string* declared = table.metadata.Find("out_of_range");
  if (declared == nullptr) return OutOfRange::kError;
  const std::string& p = *declared;
  if (p == "error") return OutOfRange::kError;
  if (p == "clamp") return OutOfRange::kClamp;
  if (p == "linear" || p == "linear_extension" || p == "linear-extension") return OutOfRange::kLinearExtension;
  throw InputError(file_name + ": metadata out_of_range = \"" + p +
                   "\": expected one of error, clamp, linear (linear_extension)");
}

namespace {

TabulatedCurve MakeCurve(const Eigen::VectorXd& x, const Eigen::VectorXd& y, const std::string& name) {
  return TabulatedCurve(x, y, Interpolation::kMonotoneCubic, OutOfRange::kLinearExtension, name);
}

}  // namespace

SpringCharacteristic::SpringCharacteristic(const SpringTable& table, const std::string& x_column,
                                           const std::string& y_column, const std::string& name)
    : curve_(MakeCurve(table.Column(x_column), table.Column(y_column), name + ": " + y_column + "(" + x_column + ")")),
      policy_(DeclaredOutOfRangePolicy(table, name)) {}

SpringCharacteristic::SpringCharacteristic(Eigen::VectorXd x, Eigen::VectorXd y, OutOfRange policy,
                                           const std::string& name)
    : curve_(MakeCurve(x, y, name)), policy_(policy) {}

double SpringCharacteristic::Value(double x) const {
  if (policy_ == OutOfRange::kClamp) x = std::clamp(x, x_min(), x_max());
  return curve_.Value(x);
}

double SpringCharacteristic::Slope(double x) const {
  if (policy_ == OutOfRange::kClamp && (x < x_min() || x > x_max())) return 0.0;
  return curve_.Slope(x);
}

void SpringCharacteristic::CheckCovers(double x, const char* what, double t_s) const {
  if (policy_ != OutOfRange::kError) return;
  // A relative slack of 1e-9 of the range: the event location lands on a table
  // end only to round-off.
  const double slack = 1e-9 * (x_max() - x_min());
  if (x < x_min() - slack || x > x_max() + slack) {
    std::ostringstream message;
    message.precision(6);
    message << name() << " does not cover the motion: " << what << " reached " << x << " at t = " << t_s
            << " s, the table covers ["
            << x_min() << ", " << x_max()
            << "] (its out_of_range policy is error; extend the table or declare \"# out_of_range: linear\")";
    throw InputError(message.str());
  }
}

}  // namespace simchair
