// The list the checks of core/parameter_checks.h fill, shared by the files
// that hold them (parameter_checks.cpp: rubber and rings;
// parameter_checks_carrier.cpp: rope, wheel, liner, bodies, seats): one key's
// problem in the TOML reader's words, so a value checked here gives the message
// the reader gave before (installation_toml_reader.h, CheckedNumber).
#pragma once

#include <cmath>
#include <string>
#include <vector>

#include <Eigen/Core>

#include "core/error.h"
#include "core/installation_toml_reader.h"
#include "core/parameter_checks.h"

namespace simchair::parameter_checks {

inline std::string ValueText(double v) { return installation_toml::Format(v); }

// The problems of one table, its keys' messages in the reader's words.
class ProblemList {
 public:
  explicit ProblemList(std::vector<ParameterProblem>* out) : out_(out) {}
  void Fail(const std::string& key, const std::string& message) { out_->push_back({key, message}); }
  bool Finite(const std::string& key, double v) {
    if (std::isfinite(v)) return true;
    Fail(key, "got " + ValueText(v) + ", expected a finite number");
    return false;
  }
  bool Positive(const std::string& key, double v) {
    if (!Finite(key, v)) return false;
    if (!(v > 0)) Fail(key, "got " + ValueText(v) + ", expected a positive number");
    return v > 0;
  }
  bool NonNegative(const std::string& key, double v) {
    if (!Finite(key, v)) return false;
    if (v < 0) Fail(key, "got " + ValueText(v) + ", expected a number >= 0");
    return v >= 0;
  }
  void Negative(const std::string& key, double v) {
    if (Finite(key, v) && !(v < 0)) Fail(key, "got " + ValueText(v) + ", expected a negative number");
  }
  void IntegerIn(const std::string& key, int v, int lo, int hi) {
    if (v < lo || v > hi)
      Fail(key, "got " + std::to_string(v) + ", expected an integer in " + std::to_string(lo) + ".." + std::to_string(hi));
  }
  // Principal moments [I_xx, I_yy, I_zz] (kg m^2) on the diagonal: each
  // positive and none larger than the sum of the other two, else no rigid body
  // has them.
  void PrincipalInertia(const std::string& key, const Eigen::Matrix3d& inertia) {
    const Eigen::Vector3d I = inertia.diagonal();
    for (int i = 0; i < 3; ++i) {
      if (!Finite(key + "[" + std::to_string(i) + "]", I(i))) return;
    }
    for (int i = 0; i < 3; ++i) {
      const double others = I((i + 1) % 3) + I((i + 2) % 3);
      if (!(I(i) > 0) || I(i) > others * (1.0 + 1e-12)) {
        Fail(key, "got [" + ValueText(I(0)) + ", " + ValueText(I(1)) + ", " + ValueText(I(2)) +
                      "], expected the principal moments of a physical body (kg m^2): each positive and "
                      "none larger than the sum of the other two");
        return;
      }
    }
  }
  // The problems of a nested table, their keys under `prefix`.
  void Nested(const std::string& prefix, const std::vector<ParameterProblem>& problems) {
    for (const ParameterProblem& p : problems) Fail(prefix + "." + p.key, p.message);
  }

 private:
  std::vector<ParameterProblem>* out_;
};

}  // namespace simchair::parameter_checks

namespace simchair {

// The first problem, with the table's path (core/parameter_checks.h); each
// checks file instantiates it for its types.
template <typename T>
void Validate(const T& value, const std::string& table) {
  const std::vector<ParameterProblem> problems = Problems(value);
  if (problems.empty()) return;
  throw InputError((table.empty() ? "" : table + ".") + problems.front().key + ": " + problems.front().message);
}

}  // namespace simchair
