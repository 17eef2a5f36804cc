// The sparse direct solver of the Newton systems (fe/sparse_solvers.h): each
// path (CHOLMOD, KLU refactorisation, UMFPACK) solves to round-off against a
// dense LU; the symbolic analysis is reused while the pattern stays and redone
// when it changes; a refactorisation with pivots gone bad is redone.
#include <gtest/gtest.h>

#include <Eigen/Dense>
#include <vector>

#include "fe/sparse_solvers.h"

namespace simchair::sparse_solvers_test {
namespace {

// A 1-D Laplacian-like band matrix, made unsymmetric by `skew` in the upper
// off-diagonal (like the slip rows of the frictional contact tangent).
Eigen::SparseMatrix<double> Band(int n, double diagonal, double skew) {
  std::vector<Eigen::Triplet<double>> t;
  for (int i = 0; i < n; ++i) {
    t.emplace_back(i, i, diagonal);
    if (i + 1 < n) t.emplace_back(i, i + 1, -1.0 + skew), t.emplace_back(i + 1, i, -1.0);
    if (i + 3 < n) t.emplace_back(i, i + 3, 0.25), t.emplace_back(i + 3, i, 0.25);
  }
  Eigen::SparseMatrix<double> A(n, n);
  A.setFromTriplets(t.begin(), t.end());
  return A;
}

double RelativeError(const Eigen::SparseMatrix<double>& A, const Eigen::VectorXd& b, const Eigen::VectorXd& x) {
  const Eigen::VectorXd exact = Eigen::MatrixXd(A).partialPivLu().solve(b);
  return (x - exact).norm() / exact.norm();
}

TEST(SparseDirectSolver, EachPathSolvesToRoundOff) {
  const int n = 60;
  const Eigen::VectorXd b = Eigen::VectorXd::LinSpaced(n, -1.0, 2.0);
  Eigen::VectorXd x;
  SparseDirectSolver solver;
  const Eigen::SparseMatrix<double> spd = Band(n, 3.0, 0.0);
  ASSERT_TRUE(solver.Solve(spd, true, b, &x));
  EXPECT_EQ(solver.last_method(), SparseDirectSolver::Method::kCholmod);
  EXPECT_LT(RelativeError(spd, b, x), 1e-12);
  const Eigen::SparseMatrix<double> unsym = Band(n, 3.0, 0.4);
  ASSERT_TRUE(solver.Solve(unsym, false, b, &x));
  EXPECT_EQ(solver.last_method(), SparseDirectSolver::Method::kKlu);
  EXPECT_LT(RelativeError(unsym, b, x), 1e-12);
}

TEST(SparseDirectSolver, SolidMeshSystemsGoToUmfpackOrCholmod) {
  const int n = 60;
  const Eigen::VectorXd b = Eigen::VectorXd::LinSpaced(n, -1.0, 2.0);
  Eigen::VectorXd x;
  SparseDirectSolver solver;
  solver.set_solid_mesh(true);   // the 3-D segment model's
  const Eigen::SparseMatrix<double> unsym = Band(n, 3.0, 0.4);
  for (int k = 0; k < 2; ++k) {
    ASSERT_TRUE(solver.Solve(unsym, false, b, &x));
    EXPECT_EQ(solver.last_method(), SparseDirectSolver::Method::kUmfpack);
    EXPECT_LT(RelativeError(unsym, b, x), 1e-12);
  }
  EXPECT_EQ(solver.analyses(), 1);
  const Eigen::SparseMatrix<double> spd = Band(n, 3.0, 0.0);   // supernodal: the same solution as simplicial
  ASSERT_TRUE(solver.Solve(spd, true, b, &x));
  EXPECT_EQ(solver.last_method(), SparseDirectSolver::Method::kCholmod);
  EXPECT_LT(RelativeError(spd, b, x), 1e-12);
  solver.set_solid_mesh(false);   // a 2-D section's: analysed again, simplicial
  ASSERT_TRUE(solver.Solve(spd, true, b, &x));
  EXPECT_LT(RelativeError(spd, b, x), 1e-12);
  EXPECT_EQ(solver.analyses(), 3);
}

// Symmetric but indefinite (the Cholesky fails): a 2-D section's solver takes
// CHOLMOD's LDL^T, a 3-D mesh's the LU (CHOLMOD's LDL^T is simplicial only,
// far too slow on a 3-D mesh's fill).
TEST(SparseDirectSolver, AnIndefiniteSymmetricSystemGoesToLdltOnASectionAndToTheLuOnASolid) {
  const int n = 60;
  const Eigen::VectorXd b = Eigen::VectorXd::LinSpaced(n, -1.0, 2.0);
  const Eigen::SparseMatrix<double> indefinite = Band(n, 0.5, 0.0);
  ASSERT_LT(Eigen::MatrixXd(indefinite).selfadjointView<Eigen::Lower>().eigenvalues().minCoeff(), -0.5);
  for (const bool solid : {false, true}) {
    SparseDirectSolver solver;
    solver.set_solid_mesh(solid);
    Eigen::VectorXd x;
    ASSERT_TRUE(solver.Solve(indefinite, true, b, &x)) << "solid mesh " << solid;
    EXPECT_EQ(solver.last_method(), solid ? SparseDirectSolver::Method::kUmfpack : SparseDirectSolver::Method::kCholmod);
    EXPECT_LT(RelativeError(indefinite, b, x), 1e-10) << "solid mesh " << solid;
  }
}

TEST(SparseDirectSolver, AnalysesOncePerPatternAndRefactorisesNewValues) {
  const int n = 80;
  const Eigen::VectorXd b = Eigen::VectorXd::Ones(n);
  Eigen::VectorXd x;
  SparseDirectSolver solver;
  for (int k = 0; k < 5; ++k) {   // the same pattern, new values: the Newton steps of a model
    const Eigen::SparseMatrix<double> A = Band(n, 3.0 + 0.5 * k, 0.1 * k + 0.05);
    ASSERT_TRUE(solver.Solve(A, false, b, &x));
    EXPECT_LT(RelativeError(A, b, x), 1e-12) << "values " << k;
  }
  EXPECT_EQ(solver.analyses(), 1);
  const Eigen::SparseMatrix<double> other = Band(n + 1, 3.0, 0.2);   // another pattern
  const Eigen::VectorXd b1 = Eigen::VectorXd::Ones(n + 1);
  ASSERT_TRUE(solver.Solve(other, false, b1, &x));
  EXPECT_LT(RelativeError(other, b1, x), 1e-12);
  EXPECT_EQ(solver.analyses(), 2);
}

TEST(SparseDirectSolver, PivotsThatNoLongerSuitTheValuesAreChosenAgain) {
  // First factorised with a dominant diagonal (pivots on it), then the same
  // pattern with a zero diagonal entry: the kept pivot order would divide by
  // zero, so the refactorisation must be detected and pivoted afresh.
  const int n = 40;
  Eigen::SparseMatrix<double> A = Band(n, 4.0, 0.3);
  const Eigen::VectorXd b = Eigen::VectorXd::LinSpaced(n, 1.0, 3.0);
  Eigen::VectorXd x;
  SparseDirectSolver solver;
  ASSERT_TRUE(solver.Solve(A, false, b, &x));
  A.coeffRef(0, 0) = 0.0;
  ASSERT_TRUE(solver.Solve(A, false, b, &x));
  EXPECT_LT(RelativeError(A, b, x), 1e-10);
}

TEST(SparseDirectSolver, SingularMatrixIsReported) {
  Eigen::SparseMatrix<double> A = Band(10, 2.0, 0.0);
  for (int j = 0; j < 10; ++j) A.coeffRef(4, j) = 0.0;   // a zero row (kept in the pattern)
  Eigen::VectorXd x;
  SparseDirectSolver solver;
  EXPECT_FALSE(solver.Solve(A, false, Eigen::VectorXd::Ones(10), &x));
}

// A chord step's solve: the factorisation the last successful Solve left,
// whichever path made it, for a new right-hand side; none before a Solve or
// after a failed one.
TEST(SparseDirectSolver, SolvesAgainWithTheLastFactorisation) {
  const int n = 60;
  const Eigen::VectorXd b = Eigen::VectorXd::LinSpaced(n, -1.0, 2.0), b2 = Eigen::VectorXd::Ones(n);
  Eigen::VectorXd x;
  SparseDirectSolver solver;
  EXPECT_FALSE(solver.SolveWithLastFactorisation(b, &x));
  for (const bool solid : {false, true}) {
    for (const bool symmetric : {true, false}) {
      solver.set_solid_mesh(solid);
      const Eigen::SparseMatrix<double> A = Band(n, 3.0, symmetric ? 0.0 : 0.4);
      ASSERT_TRUE(solver.Solve(A, symmetric, b, &x));
      ASSERT_TRUE(solver.SolveWithLastFactorisation(b2, &x));
      EXPECT_LT(RelativeError(A, b2, x), 1e-12) << "symmetric " << symmetric << ", solid mesh " << solid;
    }
  }
  Eigen::SparseMatrix<double> singular = Band(10, 2.0, 0.0);
  for (int j = 0; j < 10; ++j) singular.coeffRef(4, j) = 0.0;
  EXPECT_FALSE(solver.Solve(singular, false, Eigen::VectorXd::Ones(10), &x));
  EXPECT_FALSE(solver.SolveWithLastFactorisation(Eigen::VectorXd::Ones(10), &x));
}

TEST(SparseDirectSolver, ACopyStartsWithNothingAnalysed) {
  SparseDirectSolver solver;
  Eigen::VectorXd x;
  ASSERT_TRUE(solver.Solve(Band(20, 3.0, 0.1), false, Eigen::VectorXd::Ones(20), &x));
  const SparseDirectSolver copy = solver;
  EXPECT_EQ(copy.analyses(), 0);
}

}  // namespace
}  // namespace simchair::sparse_solvers_test
