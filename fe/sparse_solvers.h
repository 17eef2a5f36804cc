// Sparse direct solves of the Newton systems of the rubber contact solver with
// SuiteSparse: CHOLMOD (supernodal Cholesky) when the tangent is symmetric
// (frictionless contact: the system is the Hessian of a potential), UMFPACK
// (unsymmetric multifrontal LU) when Coulomb slip makes it unsymmetric. A
// Cholesky failure (tangent not positive definite, e.g. far from equilibrium)
// falls back to UMFPACK.
//
// Internal to fe: the linear and nonlinear solvers use it.
#pragma once

#include <Eigen/Core>
#include <Eigen/SparseCore>
#include <memory>

namespace simchair {

class SparseDirectSolver {
 public:
  enum class Method { kCholmod, kUmfpack };
  SparseDirectSolver();
  ~SparseDirectSolver();
  // Factorises A (lower+upper stored, square) and solves A x = b. Returns false
  // when A is singular. `symmetric` chooses CHOLMOD first.
  bool Solve(const Eigen::SparseMatrix<double>& A, bool symmetric, const Eigen::VectorXd& b, Eigen::VectorXd* x);
  Method last_method() const { return last_method_; }

 private:
  struct Impl;
  std::unique_ptr<Impl> impl_;
  Method last_method_ = Method::kCholmod;
};

}  // namespace simchair
