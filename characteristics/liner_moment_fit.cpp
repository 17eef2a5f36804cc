// LinerMomentFit::Fit (liner_moment_fit.h, paper Eq. 2) in its steps: the
// samples' ranges and tension reference, each candidate form's L2 start and
// robust fit, the points every candidate keeps, the information criteria and
// cross-validation that choose the form, and the chosen form's covariance
// and band.
#include "characteristics/liner_moment_fit.h"

#include <algorithm>
#include <boost/math/distributions/students_t.hpp>
#include <cmath>
#include <limits>
#include <set>
#include <sstream>

#include "characteristics/liner_problem.h"
#include "core/error.h"

namespace simchair {
namespace {

using liner_fit::FitData;
using liner_fit::LinerProblem;
using liner_fit::Loss;
using liner_fit::SolveResult;
using liner_fit::TensionTerms;

double Median(std::vector<double> v) {
  const std::size_t m = v.size() / 2;
  std::nth_element(v.begin(), v.begin() + m, v.end());
  double median = v[m];
  if (v.size() % 2 == 0) median = 0.5 * (median + *std::max_element(v.begin(), v.begin() + m));
  return median;
}

std::vector<double> Residuals(const LinerMomentModel& model, const Eigen::VectorXd& p,
                              const std::vector<LinerMomentSample>& samples, double tension_reference_N) {
  std::vector<double> r(samples.size());
  for (std::size_t i = 0; i < samples.size(); ++i) {
    r[i] = samples[i].M_Nm -
           model.Moment(p.data(), samples[i].phi_rad, ReducedTension(samples[i].rope_tension_N, tension_reference_N));
  }
  return r;
}

double CauchyWeight(double residual, double sigma, double scale) {
  const double s = residual / (scale * sigma);
  return 1.0 / (1.0 + s * s);
}

// The points whose Cauchy weight is below the threshold, and the sum of
// squares over the others.
struct WeightSplit {
  std::vector<int> down_weighted;
  double inlier_sum_of_squares = 0.0;
  int inliers = 0;
};

WeightSplit SplitByWeight(const std::vector<double>& r, double sigma, const LinerMomentFitOptions& options) {
  WeightSplit split;
  for (std::size_t i = 0; i < r.size(); ++i) {
    if (CauchyWeight(r[i], sigma, options.cauchy_scale) < options.down_weight_threshold) {
      split.down_weighted.push_back(static_cast<int>(i));
    } else {
      split.inlier_sum_of_squares += r[i] * r[i];
      ++split.inliers;
    }
  }
  return split;
}

// The samples' ranges of phi and tension; the tension reference is the mean
// of the distinct tensions.
struct SampleRanges {
  double phi_min, phi_max, tension_min, tension_max;
  double tension_reference_N;
  bool single_tension;
};

// Throws InputError for fewer samples than the largest form needs, a
// non-finite sample or phi all equal.
SampleRanges CheckedSampleRanges(const std::vector<LinerMomentSample>& data, int largest_form) {
  const std::size_t n = data.size();
  const std::size_t needed = static_cast<std::size_t>(largest_form + 4);
  if (n < needed) {
    throw InputError("liner fit: too few points: " + std::to_string(n) + " pull-test points, at least " +
                     std::to_string(needed) + " are needed for the model forms (up to " +
                     std::to_string(largest_form) + " parameters)");
  }
  SampleRanges g;
  g.phi_min = g.phi_max = data[0].phi_rad;
  g.tension_min = g.tension_max = data[0].rope_tension_N;
  std::set<double> tensions;
  for (const LinerMomentSample& s : data) {
    if (!std::isfinite(s.phi_rad) || !std::isfinite(s.M_Nm) || !(s.rope_tension_N > 0.0)) {
      throw InputError("liner fit: pull-test line " + std::to_string(s.line) + " has a non-finite moment or angle");
    }
    g.phi_min = std::min(g.phi_min, s.phi_rad);
    g.phi_max = std::max(g.phi_max, s.phi_rad);
    g.tension_min = std::min(g.tension_min, s.rope_tension_N);
    g.tension_max = std::max(g.tension_max, s.rope_tension_N);
    tensions.insert(s.rope_tension_N);
  }
  if (g.phi_max - g.phi_min <= 1e-9) {
    throw InputError("liner fit: every pull-test point has phi = " + std::to_string(g.phi_min) +
                     " rad; the moment curve needs different side swings");
  }
  double tension_sum = 0.0;
  for (double t : tensions) tension_sum += t;
  g.tension_reference_N = tension_sum / static_cast<double>(tensions.size());
  g.single_tension = tensions.size() < 2;
  return g;
}

// The robust fit from the L2 solution: Cauchy-loss solves with sigma
// re-estimated as the dof-corrected RMS of the points not down-weighted,
// until it changes by at most 1e-3 (20 re-estimates at most), then a final
// solve at the settled sigma so that residuals, weights and covariance belong
// to the same problem.
struct RobustFit {
  SolveResult solve;
  double sigma = 0.0;
  bool settled = false;
};

RobustFit SettleRobustFit(const LinerMomentModel& model, const FitData& data, const SolveResult& l2,
                          double sigma_floor) {
  const std::vector<double> r_l2 = Residuals(model, l2.parameters, data.samples, data.tension_reference_N);
  const double med = Median(r_l2);
  std::vector<double> deviation(r_l2.size());
  for (std::size_t i = 0; i < r_l2.size(); ++i) deviation[i] = std::abs(r_l2[i] - med);
  RobustFit fit{l2, std::max(1.4826 * Median(deviation), sigma_floor), false};  // 1.4826 MAD: a normal's sigma
  for (int iteration = 0; iteration < 20; ++iteration) {
    fit.solve = LinerProblem(model, data, data.all, fit.sigma, Loss::kCauchy, fit.solve.parameters).Solve();
    if (!fit.solve.converged) break;
    const WeightSplit split = SplitByWeight(Residuals(model, fit.solve.parameters, data.samples,
                                                      data.tension_reference_N),
                                            fit.sigma, data.options);
    const double sigma_new = std::max(
        std::sqrt(split.inlier_sum_of_squares / std::max(split.inliers - model.num_parameters(), 1)), sigma_floor);
    const bool small_change = std::abs(sigma_new - fit.sigma) <= 1e-3 * fit.sigma;
    fit.sigma = sigma_new;
    if (small_change) {
      fit.settled = true;
      break;
    }
  }
  if (fit.solve.converged && fit.settled) {
    fit.solve = LinerProblem(model, data, data.all, fit.sigma, Loss::kCauchy, fit.solve.parameters).Solve();
  }
  return fit;
}

// One candidate form: L2 start, robust fit, its down-weighted points and
// residual RMS; converged = false with the reason when a solve fails.
LinerModelCandidate FitCandidate(const LinerMomentModel& model, const FitData& data, double sigma_floor) {
  LinerModelCandidate c;
  c.name = model.name();
  c.formula = model.formula();
  c.num_parameters = model.num_parameters();
  Eigen::VectorXd start = model.InitialParameters(data.samples, data.tension_reference_N);
  if (data.tension_terms == TensionTerms::kHeld) {
    for (int i : model.tension_parameter_indices()) start(i) = 0.0;
  }
  const SolveResult l2 = LinerProblem(model, data, data.all, 1.0, Loss::kLeastSquares, start).Solve();
  if (!l2.converged) {
    c.message = "least-squares start did not converge: " + l2.message;
    return c;
  }
  const RobustFit robust = SettleRobustFit(model, data, l2, sigma_floor);
  if (!robust.solve.converged || !robust.settled) {
    c.message = robust.solve.converged ? "the noise scale of the robust fit did not settle in 20 re-estimates"
                                       : "robust fit did not converge: " + robust.solve.message;
    return c;
  }
  c.converged = true;
  c.parameters = robust.solve.parameters;
  c.noise_scale_Nm = robust.sigma;
  WeightSplit split = SplitByWeight(Residuals(model, c.parameters, data.samples, data.tension_reference_N),
                                    robust.sigma, data.options);
  c.down_weighted = std::move(split.down_weighted);
  c.residual_rms_Nm = std::sqrt(split.inlier_sum_of_squares / std::max(split.inliers, 1));
  return c;
}

// The points no converged candidate down-weighted, on which the forms are
// compared. Throws SolverError when no candidate converged.
std::vector<bool> ComparedPoints(const std::vector<LinerModelCandidate>& candidates, std::size_t n) {
  bool any = false;
  std::vector<bool> compared(n, true);
  for (const LinerModelCandidate& c : candidates) {
    if (!c.converged) continue;
    any = true;
    for (int i : c.down_weighted) compared[i] = false;
  }
  if (!any) {
    std::ostringstream message;
    message << "liner fit did not converge for any model form:";
    for (const LinerModelCandidate& c : candidates) message << " [" << c.name << ": " << c.message << "]";
    throw SolverError(message.str());
  }
  return compared;
}

// AICc and BIC of a candidate's residuals over the compared points.
void SetInformationCriteria(const std::vector<double>& r, const std::vector<bool>& compared, int n_compared,
                            LinerModelCandidate* c) {
  double rss = 0.0;
  for (std::size_t i = 0; i < r.size(); ++i) rss += compared[i] ? r[i] * r[i] : 0.0;
  const double m = n_compared, q = c->num_parameters;
  const double log_likelihood_term = m * std::log(std::max(rss, 1e-300) / m);
  c->aicc = log_likelihood_term + 2.0 * q + (m - q - 1.0 > 0.0 ? 2.0 * q * (q + 1.0) / (m - q - 1.0) : 0.0);
  c->bic = log_likelihood_term + q * std::log(m);
}

// K-fold (interleaved) cross-validation: the RMS of the held-out prediction
// errors over the compared points, each fold's robust fit started from the
// candidate's solution at its sigma. Infinity, with the reason in
// c->message, when a fold does not converge.
double CrossValidationRms(const LinerMomentModel& model, const FitData& data, const std::vector<bool>& compared,
                          int folds, LinerModelCandidate* c) {
  const std::vector<LinerMomentSample>& samples = data.samples;
  const std::size_t n = samples.size();
  double cv_sum = 0.0;
  int cv_count = 0;
  for (int f = 0; f < folds; ++f) {
    std::vector<bool> train(n);
    for (std::size_t i = 0; i < n; ++i) train[i] = static_cast<int>(i % folds) != f;
    const SolveResult trained =
        LinerProblem(model, data, train, c->noise_scale_Nm, Loss::kCauchy, c->parameters).Solve();
    if (!trained.converged) {
      c->message = "cross-validation fold " + std::to_string(f) + " did not converge: " + trained.message;
      return std::numeric_limits<double>::infinity();
    }
    for (std::size_t i = 0; i < n; ++i) {
      if (train[i] || !compared[i]) continue;
      const double e = samples[i].M_Nm - model.Moment(trained.parameters.data(), samples[i].phi_rad,
                                                      ReducedTension(samples[i].rope_tension_N,
                                                                     data.tension_reference_N));
      cv_sum += e * e;
      ++cv_count;
    }
  }
  return cv_count > 0 ? std::sqrt(cv_sum / cv_count) : std::numeric_limits<double>::infinity();
}

DownWeightedPoint DownWeighted(const std::vector<LinerMomentSample>& data, int i, double residual_Nm, double sigma,
                               double cauchy_scale) {
  DownWeightedPoint d;
  d.sample = i;
  d.series = data[i].series;
  d.line = data[i].line;
  d.phi_rad = data[i].phi_rad;
  d.rope_tension_N = data[i].rope_tension_N;
  d.M_Nm = data[i].M_Nm;
  d.residual_Nm = residual_Nm;
  d.weight = CauchyWeight(residual_Nm, sigma, cauchy_scale);
  return d;
}

}  // namespace

LinerMomentFit LinerMomentFit::Fit(std::vector<LinerMomentSample> samples,
                                   std::vector<std::unique_ptr<LinerMomentModel>> candidates,
                                   const LinerMomentFitOptions& options) {
  if (candidates.empty()) throw InputError("liner fit: no model form to fit");
  LinerMomentFit fit;
  fit.options_ = options;
  fit.samples_ = std::move(samples);
  const std::vector<LinerMomentSample>& data = fit.samples_;
  const std::size_t n = data.size();
  int largest_form = 0;
  for (const auto& c : candidates) largest_form = std::max(largest_form, c->num_parameters());
  const SampleRanges ranges = CheckedSampleRanges(data, largest_form);
  fit.phi_min_ = ranges.phi_min;
  fit.phi_max_ = ranges.phi_max;
  fit.tension_min_ = ranges.tension_min;
  fit.tension_max_ = ranges.tension_max;
  fit.tension_reference_N_ = ranges.tension_reference_N;
  const FitData fit_data{data, fit.tension_reference_N_,
                         ranges.single_tension ? TensionTerms::kHeld : TensionTerms::kFitted, options,
                         std::vector<bool>(n, true)};
  double moment_scale = 1.0;
  for (const LinerMomentSample& s : data) moment_scale = std::max(moment_scale, std::abs(s.M_Nm));
  const double sigma_floor = 1e-9 * moment_scale;

  for (auto& owned : candidates) {
    std::shared_ptr<LinerMomentModel> model = std::move(owned);
    fit.candidates_.push_back(FitCandidate(*model, fit_data, sigma_floor));
    fit.candidate_models_.push_back(model);
  }
  fit.ChooseByCrossValidation(fit_data);
  fit.SetChosenUncertainty(fit_data);
  return fit;
}

void LinerMomentFit::ChooseByCrossValidation(const liner_fit::FitData& data) {
  const std::vector<bool> compared = ComparedPoints(candidates_, samples_.size());
  int n_compared = 0;
  for (bool b : compared) n_compared += b ? 1 : 0;
  const int folds = std::max(2, options_.cross_validation_folds);
  double best_score = std::numeric_limits<double>::infinity();
  for (std::size_t k = 0; k < candidates_.size(); ++k) {
    LinerModelCandidate& c = candidates_[k];
    if (!c.converged) continue;
    const LinerMomentModel& model = *candidate_models_[k];
    SetInformationCriteria(Residuals(model, c.parameters, samples_, tension_reference_N_), compared, n_compared, &c);
    c.cross_validation_rms_Nm = CrossValidationRms(model, data, compared, folds, &c);
    if (c.cross_validation_rms_Nm < best_score) {
      best_score = c.cross_validation_rms_Nm;
      chosen_ = k;
    }
  }
  if (!std::isfinite(best_score)) {
    throw SolverError("liner fit: cross-validation failed for every model form (" + candidates_[0].message + ")");
  }
}

void LinerMomentFit::SetChosenUncertainty(const liner_fit::FitData& data) {
  const LinerModelCandidate& chosen = candidates_[chosen_];
  const LinerMomentModel& model = *candidate_models_[chosen_];
  LinerProblem final_problem(model, data, data.all, chosen.noise_scale_Nm, Loss::kCauchy, chosen.parameters);
  if (!final_problem.Covariance(&covariance_)) {
    throw SolverError("liner fit: the parameter covariance of form '" + chosen.name +
                      "' cannot be computed (Jacobian rank deficient: the data does not determine every parameter)");
  }
  const std::vector<double> r = Residuals(model, chosen.parameters, samples_, tension_reference_N_);
  for (int i : chosen.down_weighted) {
    down_weighted_.push_back(DownWeighted(samples_, i, r[i], chosen.noise_scale_Nm, options_.cauchy_scale));
  }
  const int dof = static_cast<int>(samples_.size() - chosen.down_weighted.size()) - chosen.num_parameters;
  const boost::math::students_t t(std::max(dof, 1));
  band_quantile_ = boost::math::quantile(boost::math::complement(t, 0.5 * (1.0 - options_.band_probability)));
}

double LinerMomentFit::Moment(double phi_rad, double rope_tension_N) const {
  return model().Moment(parameters().data(), phi_rad, ReducedTension(rope_tension_N, tension_reference_N_));
}

LinerMomentFit::Value LinerMomentFit::MomentWithBand(double phi_rad, double rope_tension_N) const {
  Eigen::VectorXd g(parameters().size());
  Value v;
  v.M_Nm = model().Moment(parameters().data(), phi_rad, ReducedTension(rope_tension_N, tension_reference_N_), g.data());
  v.standard_error_Nm = std::sqrt(std::max(0.0, g.dot(covariance_ * g)));
  v.lo_Nm = v.M_Nm - band_quantile_ * v.standard_error_Nm;
  v.hi_Nm = v.M_Nm + band_quantile_ * v.standard_error_Nm;
  return v;
}

}  // namespace simchair
