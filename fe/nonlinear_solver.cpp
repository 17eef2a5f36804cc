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

void LogNewtonIteration(const Log& log, int it, double norm, const Eigen::VectorXd& dx, double alpha,
                        const char* kind) {
  std::ostringstream s;
  s << "    newton " << it << ": |R| = " << norm << "  |dx| = " << dx.lpNorm<Eigen::Infinity>() << "  (step "
    << alpha << kind << ")";
  log.Verbose(s.str());
}

// A chord step (NewtonOptions::chord_below): the correction from the
// solver's last factorisation, the tangent of an earlier iterate. Kept (x, r,
// norm and dx updated) only if it cuts ||R|| by chord_contraction.
bool ChordStep(NonlinearSystem& system, SparseDirectSolver& linear, const NewtonOptions& options,
               Eigen::VectorXd* x, Eigen::VectorXd* r, double* norm, Eigen::VectorXd* dx) {
  Eigen::VectorXd du, r_trial;
  if (!linear.SolveWithLastFactorisation(-system.ReducedResidual(*r), &du)) return false;
  Eigen::VectorXd step = system.RecoverStep(*r, du);
  Eigen::VectorXd x_trial = *x + step;
  if (!system.Evaluate(x_trial, &r_trial, nullptr) || !r_trial.allFinite()) return false;
  const double n_trial = r_trial.norm();
  if (n_trial > options.chord_contraction * *norm) return false;
  *x = std::move(x_trial);
  *r = std::move(r_trial);
  *norm = n_trial;
  *dx = std::move(step);
  return true;
}

}  // namespace

NewtonReport SolveNewton(NonlinearSystem& system, Eigen::VectorXd* x, const NewtonOptions& options, const Log& log,
                         SparseDirectSolver* solver) {
  NewtonReport report;
  Eigen::VectorXd r, du, dx, r_trial, x_trial;
  Eigen::SparseMatrix<double> K;
  SparseDirectSolver own_solver;
  SparseDirectSolver& linear = solver ? *solver : own_solver;
  auto fail = [&report](const std::string& why) {
    report.failure = why;
    return report;
  };
  if (!system.Evaluate(*x, &r, &K)) return fail("the starting state is inadmissible (inverted element)");
  double norm = r.norm();
  const double r0 = norm;
  report.residual_norms.push_back(norm);
  auto converged = [&](double n) {
    return n <= options.absolute_tolerance || n <= options.relative_tolerance * r0;
  };
  auto accepted = [&](int it, double alpha, const char* kind) {
    report.iterations = it;
    report.residual_norms.push_back(norm);
    if (options.verbose) LogNewtonIteration(log, it, norm, dx, alpha, kind);
  };
  if (options.verbose) log.Verbose("    newton 0: |R| = " + std::to_string(norm));
  bool chord = false;   // the next correction from the last factorisation
  for (int it = 1; it <= options.max_iterations; ++it) {
    if (converged(norm)) {
      report.converged = true;
      return report;
    }
    if (!std::isfinite(norm)) return fail("the residual is not finite");
    if (chord) {
      chord = ChordStep(system, linear, options, x, &r, &norm, &dx);
      if (chord) {
        ++report.chord_steps;
        accepted(it, 1.0, " chord");
        continue;
      }
      // Not fast enough (x unchanged): Newton from here, with its tangent.
      if (!system.Evaluate(*x, &r, &K)) return fail("inadmissible state");
    }
    if (!linear.Solve(K, system.JacobianIsSymmetric(), -system.ReducedResidual(r), &du))
      return fail("the tangent matrix is singular");
    dx = system.RecoverStep(r, du);
    const bool negligible_correction = dx.lpNorm<Eigen::Infinity>() <= options.increment_tolerance;
    double alpha = 1.0;
    if (!BacktrackingStep(system, *x, dx, norm, options, &x_trial, &r_trial, &alpha))
      return fail("the line search found no admissible step");
    std::swap(*x, x_trial);
    std::swap(r, r_trial);   // R at the new iterate, from the line search
    const double previous = norm;
    norm = r.norm();
    accepted(it, alpha, "");
    if ((negligible_correction && alpha == 1.0) || converged(norm)) {
      report.converged = true;
      return report;
    }
    // In Newton's quadratic phase the next correction is a chord step.
    chord = alpha == 1.0 && norm <= options.chord_below * r0 && norm <= options.chord_contraction * previous;
    if (chord) continue;
    // Only now the tangent at the new iterate (the last one is never needed).
    if (it < options.max_iterations && !system.Evaluate(*x, &r, &K)) return fail("inadmissible state");
    norm = r.norm();
  }
  return fail("no convergence in " + std::to_string(options.max_iterations) + " iterations (|R| = " +
              std::to_string(norm) + ")");
}

}  // namespace simchair
