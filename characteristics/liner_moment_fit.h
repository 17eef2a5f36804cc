// LinerMomentFit: the liner's righting moment M(phi, T) fitted with Ceres to
// the moments of the pull test (paper Eq. 2, Fig. 6).
//
// For each candidate form (liner_moment_model.h):
//   1. a least-squares start (the form's linear least squares), then an L2 fit;
//      the noise scale sigma starts as 1.4826 * MAD of its residuals;
//   2. the robust fit: residuals r_i / sigma under a Cauchy loss of scale
//      c = 2.385 (95 % efficiency for Gaussian noise), sigma re-estimated as the
//      dof-corrected RMS of the points not down-weighted, until it settles;
//   3. a point is reported as down-weighted when its Cauchy weight
//      1 / (1 + (r / c sigma)^2) is below 1/4, i.e. |r| > sqrt(3) c sigma = 4.1 sigma;
//   4. ceres::Covariance of the parameters at the solution (residuals already
//      scaled by sigma, so it is in parameter units).
// The form is chosen by K-fold cross-validation (default 5 interleaved folds):
// the RMS of held-out prediction errors over the points no candidate
// down-weighted; AICc and BIC on the same points are reported beside it.
// The 95 % band is the confidence band of the curve:
//   M +- t_{0.975, n - p} sqrt(g^T C g), g = dM/dparameters.
// A fit that does not converge is a SolverError (a candidate that does not is
// reported as such and not chosen).
#pragma once

#include <Eigen/Core>
#include <memory>
#include <string>
#include <vector>

#include "characteristics/liner_moment_model.h"

namespace simchair {

namespace liner_fit {
struct FitData;
}  // namespace liner_fit

struct LinerMomentFitOptions {
  double cauchy_scale = 2.385;          // in units of sigma
  double down_weight_threshold = 0.25;  // report points whose weight is below this
  int cross_validation_folds = 5;
  int max_iterations = 200;             // per Ceres solve
  double band_probability = 0.95;
};

struct DownWeightedPoint {
  int sample = 0;  // index into the samples
  int series = 0;
  int line = 0;
  double phi_rad = 0.0;
  double rope_tension_N = 0.0;
  double M_Nm = 0.0;
  double residual_Nm = 0.0;  // measured - fitted
  double weight = 0.0;       // Cauchy weight of the robust loss
};

struct LinerModelCandidate {
  std::string name;
  std::string formula;
  bool converged = false;
  std::string message;            // Ceres' report when it did not converge
  int num_parameters = 0;
  Eigen::VectorXd parameters;
  double noise_scale_Nm = 0.0;    // sigma
  double residual_rms_Nm = 0.0;   // over the points not down-weighted
  double cross_validation_rms_Nm = 0.0;
  double aicc = 0.0;
  double bic = 0.0;
  std::vector<int> down_weighted;  // sample indices
};

class LinerMomentFit {
 public:
  // Fits every candidate and keeps the one with the smallest cross-validation
  // RMS. Throws InputError for too few samples or phi all equal, SolverError
  // when no candidate converges or the covariance cannot be computed.
  static LinerMomentFit Fit(std::vector<LinerMomentSample> samples,
                            std::vector<std::unique_ptr<LinerMomentModel>> candidates,
                            const LinerMomentFitOptions& options = {});

  struct Value {
    double M_Nm = 0.0;
    double standard_error_Nm = 0.0;
    double lo_Nm = 0.0;  // band
    double hi_Nm = 0.0;
  };
  double Moment(double phi_rad, double rope_tension_N) const;
  Value MomentWithBand(double phi_rad, double rope_tension_N) const;

  const LinerMomentModel& model() const { return *candidate_models_[chosen_]; }
  const LinerModelCandidate& chosen() const { return candidates_[chosen_]; }
  const std::vector<LinerModelCandidate>& candidates() const { return candidates_; }
  const Eigen::VectorXd& parameters() const { return chosen().parameters; }
  const Eigen::MatrixXd& covariance() const { return covariance_; }
  const std::vector<LinerMomentSample>& samples() const { return samples_; }
  const std::vector<DownWeightedPoint>& down_weighted() const { return down_weighted_; }
  double tension_reference_N() const { return tension_reference_N_; }
  double noise_scale_Nm() const { return chosen().noise_scale_Nm; }
  double residual_rms_Nm() const { return chosen().residual_rms_Nm; }
  double band_quantile() const { return band_quantile_; }
  double phi_min_rad() const { return phi_min_; }
  double phi_max_rad() const { return phi_max_; }
  double tension_min_N() const { return tension_min_; }
  double tension_max_N() const { return tension_max_; }
  const LinerMomentFitOptions& options() const { return options_; }

 private:
  LinerMomentFit() = default;
  // Scores the candidates (AICc, BIC, cross-validation RMS) and chooses the
  // one of the smallest RMS; SolverError when none converged or validated.
  void ChooseByCrossValidation(const liner_fit::FitData& data);
  // The chosen form's covariance, down-weighted points and band quantile.
  void SetChosenUncertainty(const liner_fit::FitData& data);
  std::vector<LinerMomentSample> samples_;
  std::vector<std::shared_ptr<LinerMomentModel>> candidate_models_;
  std::vector<LinerModelCandidate> candidates_;
  std::size_t chosen_ = 0;
  Eigen::MatrixXd covariance_;
  std::vector<DownWeightedPoint> down_weighted_;
  double tension_reference_N_ = 0.0;
  double band_quantile_ = 1.96;
  double phi_min_ = 0.0, phi_max_ = 0.0, tension_min_ = 0.0, tension_max_ = 0.0;
  LinerMomentFitOptions options_;
};

}  // namespace simchair
