// Internal to characteristics: one Ceres problem of the liner fit
// (liner_moment_fit.h, paper Eq. 2): the residuals (M(p; phi_i, tau_i) - M_i) / sigma
// over the included pull-test points, least squares or under the Cauchy loss,
// with the tension terms optionally held at their start; its solve and the
// parameter covariance at the solution.
#pragma once

#include <ceres/ceres.h>

#include <Eigen/Core>
#include <string>
#include <vector>

#include "characteristics/liner_moment_fit.h"
#include "characteristics/liner_moment_model.h"

namespace simchair::liner_fit {

enum class Loss { kLeastSquares, kCauchy };

// Data with a single rope tension cannot determine the tension terms: they
// are held at their start (0).
enum class TensionTerms { kFitted, kHeld };

// What every solve of one fit shares.
struct FitData {
  const std::vector<LinerMomentSample>& samples;
  double tension_reference_N;
  TensionTerms tension_terms;
  const LinerMomentFitOptions& options;
  std::vector<bool> all;  // every sample included
};

struct SolveResult {
  bool converged = false;
  std::string message;
  Eigen::VectorXd parameters;
};

class LinerProblem {
 public:
  LinerProblem(const LinerMomentModel& model, const FitData& data, const std::vector<bool>& included, double sigma,
               Loss loss, Eigen::VectorXd start);

  SolveResult Solve();
  // The covariance of the parameters at the current ones; false when the
  // Jacobian is rank deficient.
  bool Covariance(Eigen::MatrixXd* covariance);

 private:
  Eigen::VectorXd parameters_;
  LinerMomentFitOptions options_;
  ceres::Problem problem_;
};

}  // namespace simchair::liner_fit
