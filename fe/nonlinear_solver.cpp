#include "fe/nonlinear_solver.h"

#include <cmath>
#include <sstream>
#include <utility>

#include "fe/sparse_solvers.h"

namespace simchair {

namespace {

// The step from x along the Newton correction dx: backtracking on the merit
// function m = |R|^2 / 2 (Armijo; the Newton direction gives m'(0) = -|R|^2
// for the exact Jacobian), else the full step if it is admissible even though
// it does not reduce |R| (penalty contact can need it once when the active set
// changes; the iteration limit bounds the damage). Sets *x_trial, *r_trial
// (R there) and *alpha; false when not even the full step is admissible.
bool BacktrackingStep(NonlinearSystem& system, const Eigen::VectorXd& x, const Eigen::VectorXd& dx, double norm,
                      const NewtonOptions& options, Eigen::VectorXd* x_trial, Eigen::VectorXd* r_trial,
                      double* alpha) {
  *alpha = 1.0;
  for (int ls = 0; ls <= options.max_line_search_steps; ++ls) {
    *x_trial = x + *alpha * dx;
    if (system.Evaluate(*x_trial, r_trial, nullptr)) {
      const double n_trial = r_trial->norm();
      if (std::isfinite(n_trial) && n_trial * n_trial <= (1.0 - 2.0 * options.armijo * *alpha) * norm * norm) {
        return true;
      }
    }
    *alpha *= 0.5;
  }
  *x_trial = x + dx;
  if (!system.Evaluate(*x_trial, r_trial, nullptr) || !r_trial->allFinite()) return false;
  *alpha = 1.0;
  return true;
}

void LogNewtonIteration(const Log& log, int it, double norm, const Eigen::VectorXd& dx, double alpha) {
  std::ostringstream s;
  s << "    newton " << it << ": |R| = " << norm << "  |dx| = " << dx.lpNorm<Eigen::Infinity>() << "  (step "
    << alpha << ")";
  log.Verbose(s.str());
}

}  // namespace

NewtonReport SolveNewton(NonlinearSystem& system, Eigen::VectorXd* x, const NewtonOptions& options, const Log& log,
                         SparseDirectSolver* solver) {
  NewtonReport report;
  Eigen::VectorXd r, du, dx, r_trial, x_trial;
  Eigen::SparseMatrix<double> K;
  SparseDirectSolver own_solver;
  SparseDirectSolver& linear = solver ? *solver : own_solver;
  if (!system.Evaluate(*x, &r, &K)) {
    report.failure = "the starting state is inadmissible (inverted element)";
    return report;
  }
  double norm = r.norm();
  const double r0 = norm;
  report.residual_norms.push_back(norm);
  auto converged = [&](double n) {
    return n <= options.absolute_tolerance || n <= options.relative_tolerance * r0;
  };
  if (options.verbose) log.Verbose("    newton 0: |R| = " + std::to_string(norm));
  for (int it = 1; it <= options.max_iterations; ++it) {
    if (converged(norm)) {
      report.converged = true;
      return report;
    }
    if (!std::isfinite(norm)) {
      report.failure = "the residual is not finite";
      return report;
    }
    if (!linear.Solve(K, system.JacobianIsSymmetric(), -system.ReducedResidual(r), &du)) {
      report.failure = "the tangent matrix is singular";
      return report;
    }
    dx = system.RecoverStep(r, du);
    const bool negligible_correction = dx.lpNorm<Eigen::Infinity>() <= options.increment_tolerance;
    double alpha = 1.0;
    if (!BacktrackingStep(system, *x, dx, norm, options, &x_trial, &r_trial, &alpha)) {
      report.failure = "the line search found no admissible step";
      return report;
    }
    std::swap(*x, x_trial);
    std::swap(r, r_trial);   // R at the new iterate, from the line search
    norm = r.norm();
    report.iterations = it;
    report.residual_norms.push_back(norm);
    if (options.verbose) LogNewtonIteration(log, it, norm, dx, alpha);
    if ((negligible_correction && alpha == 1.0) || converged(norm)) {
      report.converged = true;
      return report;
    }
    // Only now the tangent at the new iterate (the last one is never needed).
    if (it < options.max_iterations && !system.Evaluate(*x, &r, &K)) {
      report.failure = "inadmissible state";
      return report;
    }
    norm = r.norm();
  }
  report.failure = "no convergence in " + std::to_string(options.max_iterations) + " iterations (|R| = " +
                   std::to_string(norm) + ")";
  return report;
}

}  // namespace simchair
