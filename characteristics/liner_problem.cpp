#include "characteristics/liner_problem.h"

#include <utility>

namespace simchair::liner_fit {

LinerProblem::LinerProblem(const LinerMomentModel& model, const FitData& data, const std::vector<bool>& included,
                           double sigma, Loss loss, Eigen::VectorXd start)
    : parameters_(std::move(start)), options_(data.options) {
  const std::vector<LinerMomentSample>& samples = data.samples;
  for (std::size_t i = 0; i < samples.size(); ++i) {
    if (!included[i]) continue;
    const double tau = ReducedTension(samples[i].rope_tension_N, data.tension_reference_N);
    ceres::LossFunction* loss_function = loss == Loss::kCauchy ? new ceres::CauchyLoss(options_.cauchy_scale) : nullptr;
    problem_.AddResidualBlock(model.NewResidual(samples[i].phi_rad, tau, samples[i].M_Nm, sigma), loss_function,
                              parameters_.data());
  }
  if (data.tension_terms == TensionTerms::kHeld) {
    problem_.SetManifold(parameters_.data(),
                         new ceres::SubsetManifold(model.num_parameters(), model.tension_parameter_indices()));
  }
}

SolveResult LinerProblem::Solve() {
  ceres::Solver::Options solver;
  solver.linear_solver_type = ceres::DENSE_QR;
  solver.max_num_iterations = options_.max_iterations;
  solver.function_tolerance = 1e-12;
  solver.gradient_tolerance = 1e-14;
  solver.parameter_tolerance = 1e-12;
  solver.logging_type = ceres::SILENT;
  solver.num_threads = 1;
  ceres::Solver::Summary summary;
  ceres::Solve(solver, &problem_, &summary);
  SolveResult result;
  result.converged = summary.termination_type == ceres::CONVERGENCE && parameters_.allFinite();
  result.message = summary.BriefReport();
  result.parameters = parameters_;
  return result;
}

bool LinerProblem::Covariance(Eigen::MatrixXd* covariance) {
  ceres::Covariance::Options options;
  options.algorithm_type = ceres::DENSE_SVD;
  options.null_space_rank = 0;
  options.min_reciprocal_condition_number = 1e-14;
  ceres::Covariance estimator(options);
  const std::vector<const double*> blocks = {parameters_.data()};
  if (!estimator.Compute(blocks, &problem_)) return false;
  const Eigen::Index n = parameters_.size();
  Eigen::Matrix<double, Eigen::Dynamic, Eigen::Dynamic, Eigen::RowMajor> c(n, n);
  if (!estimator.GetCovarianceMatrix(blocks, c.data())) return false;
  *covariance = c;
  return covariance->allFinite();
}

}  // namespace simchair::liner_fit
