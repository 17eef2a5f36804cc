// A spring characteristic y(x) from a table (liner, rings): monotone cubic
// between the rows, the producer's out_of_range policy outside them
// (docs/dynamics.md "Tables").
#pragma once

#include <Eigen/Core>
#include <string>

#include "core/interpolation.h"
#include "core/spring_table.h"

namespace simchair {

// A spring characteristic y(x) from a table, monotone cubic between the rows.
// Outside the table it follows the producer's policy (metadata "out_of_range":
// error | clamp | linear); under "error" Value() continues the end slope, so
// that trial stages of the integrator can evaluate it, and CheckCovers() is
// what rejects a motion that really left the table.
class SpringCharacteristic {
 public:
  SpringCharacteristic(const SpringTable& table, const std::string& x_column, const std::string& y_column,
                       const std::string& name);
  SpringCharacteristic(Eigen::VectorXd x, Eigen::VectorXd y, OutOfRange policy, const std::string& name);

  double Value(double x) const;
  double Slope(double x) const;
  // InputError naming the table, the value and the range when x is outside it
  // and the policy is "error".
  // `what` names the argument ("phi_rad"), t_s the instant, for the message.
  void CheckCovers(double x, const char* what, double t_s) const;
  double x_min() const { return curve_.x_min(); }
  double x_max() const { return curve_.x_max(); }
  OutOfRange policy() const { return policy_; }
  const std::string& name() const { return curve_.name(); }

 private:
  TabulatedCurve curve_;  // built with linear extension; policy_ applied here
  OutOfRange policy_;
};

// The producer's declared out-of-range policy, kError when the table says nothing.
OutOfRange DeclaredOutOfRangePolicy(const SpringTable& table, const std::string& file_name);

}  // namespace simchair
