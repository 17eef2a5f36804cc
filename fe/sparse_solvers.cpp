#include "fe/sparse_solvers.h"

#include <Eigen/CholmodSupport>
#include <Eigen/UmfPackSupport>
#include <algorithm>

namespace simchair {

struct SparseDirectSolver::Impl {
  Eigen::CholmodSupernodalLLT<Eigen::SparseMatrix<double>, Eigen::Lower> cholmod;
  Eigen::CholmodSimplicialLDLT<Eigen::SparseMatrix<double>, Eigen::Lower> ldlt;  // symmetric indefinite
  bool ldlt_analysed = false;
  Eigen::UmfPackLU<Eigen::SparseMatrix<double>> umfpack;
  bool cholmod_analysed = false, umfpack_analysed = false;
  std::vector<int> outer, inner;   // the pattern analysed
  Impl() {
    cholmod.cholmod().print = 0;  // a failed Cholesky is expected and handled: no warnings on stdout
    ldlt.cholmod().print = 0;
    // No iterative refinement: the solve is a Newton correction, and Newton
    // itself refines (the next residual is exact); the refinement's two extra
    // solves and products with A were a tenth of the rubber stage's time.
    umfpack.umfpackControl()(UMFPACK_IRSTEP) = 0;
  }
};

SparseDirectSolver::SparseDirectSolver() : impl_(std::make_unique<Impl>()) {}
SparseDirectSolver::~SparseDirectSolver() = default;
SparseDirectSolver::SparseDirectSolver(const SparseDirectSolver&) : impl_(std::make_unique<Impl>()) {}
SparseDirectSolver& SparseDirectSolver::operator=(const SparseDirectSolver& other) {
  if (this != &other) impl_ = std::make_unique<Impl>(), analyses_ = 0;
  return *this;
}
SparseDirectSolver::SparseDirectSolver(SparseDirectSolver&&) noexcept = default;
SparseDirectSolver& SparseDirectSolver::operator=(SparseDirectSolver&&) noexcept = default;

bool SparseDirectSolver::SamePattern(const Eigen::SparseMatrix<double>& A) const {
  const auto n = static_cast<std::size_t>(A.outerSize()) + 1;
  const auto nnz = static_cast<std::size_t>(A.nonZeros());
  return impl_->outer.size() == n && impl_->inner.size() == nnz &&
         std::equal(impl_->outer.begin(), impl_->outer.end(), A.outerIndexPtr()) &&
         std::equal(impl_->inner.begin(), impl_->inner.end(), A.innerIndexPtr());
}

bool SparseDirectSolver::Solve(const Eigen::SparseMatrix<double>& A, bool symmetric, const Eigen::VectorXd& b,
                               Eigen::VectorXd* x) {
  if (!A.isCompressed()) {
    Eigen::SparseMatrix<double> compressed = A;
    compressed.makeCompressed();
    return Solve(compressed, symmetric, b, x);
  }
  if (!SamePattern(A)) {  // new sparsity pattern: analyse again
    impl_->cholmod_analysed = impl_->umfpack_analysed = impl_->ldlt_analysed = false;
    impl_->outer.assign(A.outerIndexPtr(), A.outerIndexPtr() + A.outerSize() + 1);
    impl_->inner.assign(A.innerIndexPtr(), A.innerIndexPtr() + A.nonZeros());
  }
  if (symmetric) {
    if (!impl_->cholmod_analysed) {
      impl_->cholmod.analyzePattern(A);
      impl_->cholmod_analysed = true;
      ++analyses_;
    }
    impl_->cholmod.factorize(A);
    if (impl_->cholmod.info() == Eigen::Success) {
      *x = impl_->cholmod.solve(b);
      if (impl_->cholmod.info() == Eigen::Success && x->allFinite()) {
        last_method_ = Method::kCholmod;
        return true;
      }
    }
    // Not positive definite (away from a stable equilibrium): CHOLMOD's LDL^T.
    if (!impl_->ldlt_analysed) {
      impl_->ldlt.analyzePattern(A);
      impl_->ldlt_analysed = true;
      ++analyses_;
    }
    impl_->ldlt.factorize(A);
    if (impl_->ldlt.info() == Eigen::Success) {
      *x = impl_->ldlt.solve(b);
      if (impl_->ldlt.info() == Eigen::Success && x->allFinite()) {
        last_method_ = Method::kCholmod;
        return true;
      }
    }
  }
  if (!impl_->umfpack_analysed) {
    impl_->umfpack.analyzePattern(A);
    impl_->umfpack_analysed = true;
    ++analyses_;
  }
  impl_->umfpack.factorize(A);
  if (impl_->umfpack.info() != Eigen::Success) return false;
  *x = impl_->umfpack.solve(b);
  last_method_ = Method::kUmfpack;
  return impl_->umfpack.info() == Eigen::Success && x->allFinite();
}

}  // namespace simchair
