// Newton-Raphson with a backtracking line search for the equilibrium of one
// load increment of the rubber contact models (planar_rubber_contact_model.h), with
// the residual norms kept (and printed in verbose mode) so that the quadratic
// rate near the solution can be seen and tested.
#pragma once

#include <Eigen/Core>
#include <Eigen/SparseCore>
#include <string>
#include <vector>

#include "core/log.h"

namespace simchair {

// R(x) = 0 with its Jacobian. Evaluate returns false where x is inadmissible
// (an inverted element): the line search then shortens the step.
class NonlinearSystem {
 public:
  virtual ~NonlinearSystem() = default;
  virtual bool Evaluate(const Eigen::VectorXd& x, Eigen::VectorXd* residual,
                        Eigen::SparseMatrix<double>* jacobian) = 0;
  virtual bool JacobianIsSymmetric() const = 0;
  // A system may eliminate unknowns element by element (static condensation):
  // Evaluate's Jacobian is then the reduced one, over the leading unknowns;
  // the Newton step solves J du = -ReducedResidual(r) and RecoverStep(r, du)
  // gives the step in all unknowns. Both use the last Evaluate with a Jacobian.
  virtual Eigen::VectorXd ReducedResidual(const Eigen::VectorXd& r) const { return r; }
  virtual Eigen::VectorXd RecoverStep(const Eigen::VectorXd& /*r*/, const Eigen::VectorXd& du) const { return du; }
};

struct NewtonOptions {
  double relative_tolerance = 1e-9;   // ||R|| <= rel * ||R_0|| ...
  double absolute_tolerance = 0.0;    // ... or ||R|| <= abs (force units of the model)
  double increment_tolerance = 0.0;   // ... or the Newton correction max|dx| <= this (round-off floor)
  int max_iterations = 30;
  int max_line_search_steps = 10;
  double armijo = 1e-4;
  // Chord steps near the solution: once an accepted full step has brought
  // ||R|| below chord_below * ||R_0|| and cut it by chord_contraction or
  // more (Newton's quadratic phase), the next correction reuses the last
  // factorisation (the tangent of the previous iterate) instead of a new
  // tangent and factorisation; it is kept if it cuts ||R|| by
  // chord_contraction again, else undone for a Newton step. The solution
  // is the same to the tolerances above; 0 turns chord steps off.
  double chord_below = 1e-3;
  double chord_contraction = 0.1;
  bool verbose = false;               // print every residual norm (Log::Verbose)
};

struct NewtonReport {
  bool converged = false;
  int iterations = 0;                   // corrections taken, chord steps included
  int chord_steps = 0;                  // of them with an earlier iterate's factorisation
  std::vector<double> residual_norms;   // ||R|| at every iterate, starting with x_0
  std::string failure;                  // why not, when not converged
};

class SparseDirectSolver;

// Solves from *x (updated in place, also on failure: the caller restores).
// `solver`, if given, is the linear solver to use and keep (its symbolic
// analysis is reused across calls while the Jacobian's pattern stays the
// same, e.g. over the increments of one model); else one for this call.
// The tangent is evaluated only where a further correction is needed: the
// line search's residual decides convergence.
NewtonReport SolveNewton(NonlinearSystem& system, Eigen::VectorXd* x, const NewtonOptions& options, const Log& log,
                         SparseDirectSolver* solver = nullptr);

}  // namespace simchair
