#include "fe/increment_control.h"

#include <algorithm>
#include <sstream>
#include <string>

#include "core/error.h"

namespace simchair {

FreeDofLinearisation LinearisedOnFreeDofs(const Eigen::SparseMatrix<double>& K, const Eigen::VectorXd& r,
                                          const Eigen::VectorXd& du_D, const std::vector<int>& free_dofs,
                                          const std::vector<int>& global_to_free) {
  FreeDofLinearisation l;
  l.rhs.resize(static_cast<Eigen::Index>(free_dofs.size()));
  for (size_t i = 0; i < free_dofs.size(); ++i) l.rhs(static_cast<Eigen::Index>(i)) = -r(free_dofs[i]);
  std::vector<Eigen::Triplet<double>> t;
  t.reserve(static_cast<size_t>(K.nonZeros()));
  for (int col = 0; col < K.outerSize(); ++col) {
    for (Eigen::SparseMatrix<double>::InnerIterator it(K, col); it; ++it) {
      const int fr = global_to_free[static_cast<size_t>(it.row())];
      if (fr < 0) continue;
      const int fc = global_to_free[static_cast<size_t>(col)];
      if (fc >= 0) t.emplace_back(fr, fc, it.value());
      else l.rhs(fr) -= it.value() * du_D(col);
    }
  }
  l.K_ff.resize(static_cast<Eigen::Index>(free_dofs.size()), static_cast<Eigen::Index>(free_dofs.size()));
  l.K_ff.setFromTriplets(t.begin(), t.end());
  return l;
}

Eigen::VectorXd HalvedUntilAdmissible(NonlinearSystem& system, const Eigen::VectorXd& x0, Eigen::VectorXd x) {
  Eigen::VectorXd r;
  Eigen::VectorXd dx = x - x0;
  for (int k = 0; k < 8 && !system.Evaluate(x, &r, nullptr); ++k) {
    dx *= 0.5;
    x = x0 + dx;
  }
  return x;
}

IncrementReport AdvanceWithCutbacks(double target, double min_step, bool verbose, const Log& log,
                                    const std::function<double()>& load_factor,
                                    const std::function<bool(double s, IncrementReport*)>& solve_at) {
  IncrementReport report;
  double step = target - load_factor();
  while (load_factor() < target - 1e-14) {
    step = std::min(step, target - load_factor());
    const double s = load_factor() + step;
    if (solve_at(s, &report)) {
      step *= 1.5;  // let the step grow back after a cutback
      continue;
    }
    ++report.cutbacks;
    step *= 0.5;
    if (step < min_step) {
      std::ostringstream m;
      m << "rubber contact: Newton-Raphson did not converge from load factor " << load_factor() << " towards "
        << target << " even with the step cut back " << report.cutbacks << " times to " << step;
      throw SolverError(m.str());
    }
    if (verbose) log.Verbose("    cutback: step " + std::to_string(step));
  }
  report.load_factor = load_factor();
  return report;
}

}  // namespace simchair
