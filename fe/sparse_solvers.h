// Sparse direct solves of the Newton systems of the rubber contact solver with
// SuiteSparse: CHOLMOD (supernodal Cholesky, else LDL^T) when the tangent is
// symmetric (frictionless contact: the system is the Hessian of a potential),
// KLU (sparse LU that refactorises a known pattern keeping its pivot order)
// when Coulomb slip makes it unsymmetric, UMFPACK (multifrontal LU) where
// KLU fails. A Cholesky failure (tangent not positive definite, e.g. far
// from equilibrium) falls back to CHOLMOD's LDL^T (2-D sections) or to the LU.
//
// The symbolic analysis (fill-reducing ordering, elimination tree) depends on
// the sparsity pattern alone; it is kept while the pattern stays the same, so
// one solver kept over a model's increments analyses once (the rubber contact
// model's pattern is fixed: every contact point adds its block, zeros
// included). A changed pattern is detected (compared entry by entry) and
// analysed again.
//
// SparseDirectSolver is internal to fe: the nonlinear solver and the rubber
// contact model (which keeps one per model) use it.
#pragma once

#include <Eigen/Core>
#include <Eigen/SparseCore>
#include <memory>
#include <string>
#include <vector>

namespace simchair {

// The BLAS that supplies the factorisations' dense kernels (UMFPACK's frontal
// updates, CHOLMOD's supernodes: most of a 3-D segment's time): OpenBLAS's own
// configuration string ("OpenBLAS 0.3.21 DYNAMIC_ARCH ... Haswell ..."), which
// `simchair --version` prints. Calling it is also what makes the linker keep
// OpenBLAS ahead of the libblas.so.3 the SuiteSparse libraries name.
std::string DenseKernelLibrary();

class SparseDirectSolver {
 public:
  enum class Method { kCholmod, kKlu, kUmfpack };
  SparseDirectSolver();
  ~SparseDirectSolver();
  // A copy starts with nothing analysed (the cache is not part of the value).
  SparseDirectSolver(const SparseDirectSolver&);
  SparseDirectSolver& operator=(const SparseDirectSolver&);
  SparseDirectSolver(SparseDirectSolver&&) noexcept;
  SparseDirectSolver& operator=(SparseDirectSolver&&) noexcept;
  // Factorises A (lower+upper stored, square, compressed) and solves A x = b.
  // Returns false when A is singular. `symmetric` chooses CHOLMOD first.
  bool Solve(const Eigen::SparseMatrix<double>& A, bool symmetric, const Eigen::VectorXd& b, Eigen::VectorXd* x);
  // Solves A x = b with the factorisation of the last successful Solve (a
  // chord step of Newton's method: the tangent of an earlier iterate). False
  // when there is none.
  bool SolveWithLastFactorisation(const Eigen::VectorXd& b, Eigen::VectorXd* x);
  Method last_method() const { return last_method_; }
  // Systems of 3-D meshes (the insert's segment): unsymmetric ones by UMFPACK
  // directly, not KLU first (KLU's left-looking LU without supernodes suits
  // the 2-D sections' fill, not a 3-D mesh's: the segment spent 97 % of its
  // time in klu_refactor), ordered by METIS's nested dissection (half the
  // 3-D curve's time of UMFPACK's default AMD: less fill); symmetric ones by
  // CHOLMOD's supernodal Cholesky. Both factorise in dense blocks (BLAS).
  // Off (2-D sections): KLU and CHOLMOD's simplicial Cholesky, which call no
  // BLAS -- OpenBLAS's kernels round differently with the alignment of the
  // heap blocks they get, which threads change, and a 2-D table must not
  // depend on `--jobs` (RubberStage.ThreadsDoNotChangeTheTables).
  void set_solid_mesh(bool on);   // a change analyses again
  int analyses() const { return analyses_; }   // symbolic analyses done so far (for the tests)

 private:
  struct Impl;
  bool SamePattern(const Eigen::SparseMatrix<double>& A) const;
  std::unique_ptr<Impl> impl_;
  Method last_method_ = Method::kCholmod;
  bool solid_mesh_ = false;
  int analyses_ = 0;
};

}  // namespace simchair
