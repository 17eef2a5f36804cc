#include "fe/sparse_solvers.h"

#include <Eigen/CholmodSupport>
#include <Eigen/UmfPackSupport>
#include <algorithm>
#include <klu.h>

// OpenBLAS's (libopenblas-serial-dev); not in a header of its own that the
// machine's cblas.h alternative would not shadow.
extern "C" char* openblas_get_config(void);

namespace simchair {

std::string DenseKernelLibrary() {
  const char* config = openblas_get_config();
  return config ? std::string(config) : std::string("OpenBLAS");
}

namespace {

// KLU (SuiteSparse's sparse LU for repeated factorisations of one pattern):
// after the first factorisation with partial pivoting, klu_refactor keeps its
// pivot order and only recomputes the values, a third of UMFPACK's time on
// the rubber models' tangents (9474 unknowns: 15 ms against 43 ms). A
// refactorisation whose solve leaves a residual above kRefactorResidual
// (pivots no longer good for the changed values) is redone with pivoting.
constexpr double kRefactorResidual = 1e-9;

class KluLU {
 public:
  KluLU() {
    klu_defaults(&common_);
    // No row scaling: the tangent's rows are all forces per length (N/m), so
    // scaling does not improve the pivot choice; klu_scale was 4 % of the
    // rubber stage and the scaled pivoting slower (-10 % wall, curves equal
    // to round-off). -1 also skips the input check: the matrices are Eigen's
    // compressed columns, valid by construction.
    common_.scale = -1;
  }
  ~KluLU() { Reset(); }
  KluLU(const KluLU&) = delete;
  KluLU& operator=(const KluLU&) = delete;
  void Reset() {
    if (numeric_) klu_free_numeric(&numeric_, &common_);
    if (symbolic_) klu_free_symbolic(&symbolic_, &common_);
  }
  bool analysed() const { return symbolic_ != nullptr; }
  // Solves A x = b with the factorisation made last (no new one).
  bool SolveAgain(const Eigen::VectorXd& b, Eigen::VectorXd* x) {
    *x = b;
    return numeric_ && klu_solve(symbolic_, numeric_, static_cast<int>(b.size()), 1, x->data(), &common_) &&
           x->allFinite();
  }
  // Solves A x = b; false: A singular (or KLU out of memory).
  bool Solve(Eigen::SparseMatrix<double>& A, const Eigen::VectorXd& b, Eigen::VectorXd* x) {
    const int n = static_cast<int>(A.rows());
    if (!symbolic_) symbolic_ = klu_analyze(n, A.outerIndexPtr(), A.innerIndexPtr(), &common_);
    if (!symbolic_) return false;
    const bool refactored =
        numeric_ && klu_refactor(A.outerIndexPtr(), A.innerIndexPtr(), A.valuePtr(), symbolic_, numeric_, &common_);
    if (refactored && SolveWith(A, b, x, true)) return true;
    if (numeric_) klu_free_numeric(&numeric_, &common_);
    numeric_ = klu_factor(A.outerIndexPtr(), A.innerIndexPtr(), A.valuePtr(), symbolic_, &common_);
    return numeric_ && SolveWith(A, b, x, false);
  }

 private:
  bool SolveWith(const Eigen::SparseMatrix<double>& A, const Eigen::VectorXd& b, Eigen::VectorXd* x,
                 bool check) {
    return SolveAgain(b, x) && (!check || (A * *x - b).norm() <= kRefactorResidual * b.norm());
  }
  klu_common common_;
  klu_symbolic* symbolic_ = nullptr;
  klu_numeric* numeric_ = nullptr;
};

}  // namespace

struct SparseDirectSolver::Impl {
  enum class Factor { kNone, kLlt, kLdlt, kKlu, kUmfpack };
  Factor last = Factor::kNone;   // whose factorisation the last successful Solve left
  KluLU klu;
  Eigen::CholmodDecomposition<Eigen::SparseMatrix<double>, Eigen::Lower> cholmod;  // LL^T, mode per mesh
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

void SparseDirectSolver::set_solid_mesh(bool on) {
  if (on == solid_mesh_) return;
  solid_mesh_ = on;
  impl_->cholmod_analysed = impl_->umfpack_analysed = false;   // the mode and the ordering are the analysis's
}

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
  impl_->last = Impl::Factor::kNone;
  if (!SamePattern(A)) {  // new sparsity pattern: analyse again
    impl_->cholmod_analysed = impl_->umfpack_analysed = impl_->ldlt_analysed = false;
    impl_->klu.Reset();
    impl_->outer.assign(A.outerIndexPtr(), A.outerIndexPtr() + A.outerSize() + 1);
    impl_->inner.assign(A.innerIndexPtr(), A.innerIndexPtr() + A.nonZeros());
  }
  if (symmetric) {
    if (!impl_->cholmod_analysed) {
      impl_->cholmod.setMode(solid_mesh_ ? Eigen::CholmodSupernodalLLt : Eigen::CholmodSimplicialLLt);
      impl_->cholmod.analyzePattern(A);
      impl_->cholmod_analysed = true;
      ++analyses_;
    }
    impl_->cholmod.factorize(A);
    if (impl_->cholmod.info() == Eigen::Success) {
      *x = impl_->cholmod.solve(b);
      if (impl_->cholmod.info() == Eigen::Success && x->allFinite()) {
        last_method_ = Method::kCholmod;
        impl_->last = Impl::Factor::kLlt;
        return true;
      }
    }
    // Not positive definite (away from a stable equilibrium): CHOLMOD's LDL^T,
    // for a 2-D section. Not for a 3-D mesh: CHOLMOD's LDL^T is simplicial (no
    // dense kernels), which on a 3-D mesh is slower than UMFPACK's LU by far
    // (the frictionless segment's halved peer mesh: minutes per factorisation).
  }
  if (symmetric && !solid_mesh_) {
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
        impl_->last = Impl::Factor::kLdlt;
        return true;
      }
    }
  }
  // KLU reads the values through non-const pointers (it does not write them).
  if (!solid_mesh_) {
    const bool klu_analysed = impl_->klu.analysed();
    const bool klu_solved = impl_->klu.Solve(const_cast<Eigen::SparseMatrix<double>&>(A), b, x);
    if (!klu_analysed && impl_->klu.analysed()) ++analyses_;
    if (klu_solved) {
      last_method_ = Method::kKlu;
      impl_->last = Impl::Factor::kKlu;
      return true;
    }
  }
  if (!impl_->umfpack_analysed) {
    impl_->umfpack.umfpackControl()(UMFPACK_ORDERING) = solid_mesh_ ? UMFPACK_ORDERING_METIS : UMFPACK_ORDERING_AMD;
    impl_->umfpack.analyzePattern(A);
    impl_->umfpack_analysed = true;
    ++analyses_;
  }
  impl_->umfpack.factorize(A);
  if (impl_->umfpack.info() != Eigen::Success) return false;
  *x = impl_->umfpack.solve(b);
  last_method_ = Method::kUmfpack;
  const bool solved = impl_->umfpack.info() == Eigen::Success && x->allFinite();
  if (solved) impl_->last = Impl::Factor::kUmfpack;
  return solved;
}

bool SparseDirectSolver::SolveWithLastFactorisation(const Eigen::VectorXd& b, Eigen::VectorXd* x) {
  switch (impl_->last) {
    case Impl::Factor::kNone:
      return false;
    case Impl::Factor::kLlt:
      *x = impl_->cholmod.solve(b);
      return impl_->cholmod.info() == Eigen::Success && x->allFinite();
    case Impl::Factor::kLdlt:
      *x = impl_->ldlt.solve(b);
      return impl_->ldlt.info() == Eigen::Success && x->allFinite();
    case Impl::Factor::kKlu:
      return impl_->klu.SolveAgain(b, x);
    case Impl::Factor::kUmfpack:
      *x = impl_->umfpack.solve(b);
      return impl_->umfpack.info() == Eigen::Success && x->allFinite();
  }
  return false;
}

}  // namespace simchair
