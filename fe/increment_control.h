// What the planar and the 3-D rubber contact models share in driving one load
// increment (fe/planar_rubber_contact_model.h, fe/segment_rubber_contact_model.h):
// the first increment's tangent predictor on the free unknowns, the
// admissibility halving of a predictor, and the cut-back loop towards a
// target load factor. The models differ in their kinematics and contact
// (2-D section, 3-D segment); these steps do not.
#pragma once

#include <Eigen/Core>
#include <Eigen/SparseCore>
#include <functional>
#include <vector>

#include "core/log.h"
#include "fe/indentation_model.h"
#include "fe/nonlinear_solver.h"

namespace simchair {

// The linearisation about the converged state u_n with the new loads, on the
// free unknowns: K_ff dx = -(R_f(u_n; s) + K_fD du_D), du_D the prescribed
// unknowns' change. Without it the first iterate moves only the boundary
// nodes and distorts (even inverts) the elements next to them.
struct FreeDofLinearisation {
  Eigen::SparseMatrix<double> K_ff;
  Eigen::VectorXd rhs;
};
FreeDofLinearisation LinearisedOnFreeDofs(const Eigen::SparseMatrix<double>& K, const Eigen::VectorXd& r,
                                          const Eigen::VectorXd& du_D, const std::vector<int>& free_dofs,
                                          const std::vector<int>& global_to_free);

// x, or x0 + (x - x0) / 2^k for the first k <= 8 at which `system` is
// admissible (no inverted element): a predictor is kept only where it can be
// evaluated.
Eigen::VectorXd HalvedUntilAdmissible(NonlinearSystem& system, const Eigen::VectorXd& x0, Eigen::VectorXd x);

// Advances from `load_factor()` to `target`: solve_at(s) tries one increment
// to s (true when converged and committed); a failed one halves the step, a
// converged one lets it grow x1.5 again. SolverError when the step falls
// below min_step.
IncrementReport AdvanceWithCutbacks(double target, double min_step, bool verbose, const Log& log,
                                    const std::function<double()>& load_factor,
                                    const std::function<bool(double s, IncrementReport*)>& solve_at);

}  // namespace simchair
