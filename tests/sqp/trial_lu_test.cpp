#include "taut/sqp/trial_lu.hpp"

#include <gtest/gtest.h>

#include <cmath>
#include <random>

namespace taut::sqp {
namespace {

// A sparse matrix shaped like (66): a cyclic band (a closed curve) with zero diagonal entries on
// every fifth row (the multiplier rows).
Eigen::MatrixXd saddle_like(int n, int band, unsigned seed) {
  std::mt19937 rng(seed);
  std::normal_distribution<double> normal(0, 1);
  Eigen::MatrixXd a = Eigen::MatrixXd::Zero(n, n);
  for (int i = 0; i < n; ++i)
    for (int k = -band; k <= band; ++k) {
      const int j = (i + k + n) % n;
      if (i % 5 != 4 || j % 5 != 4) a(i, j) = normal(rng);
    }
  return a;
}

Eigen::MatrixXd dense_solution(const Eigen::MatrixXd& m, const Eigen::MatrixXd& rhs) { return m.fullPivLu().solve(rhs); }

TEST(TrialLU, MatchesDenseLuAcrossASequenceOfSteps) {
  const int n = 200;
  const Eigen::MatrixXd a = saddle_like(n, 7, 3), b = 0.1 * saddle_like(n, 7, 11);
  TrialLU lu;
  const Eigen::MatrixXd rhs = Eigen::MatrixXd::Random(n, 3);
  int compared = 0;
  for (double beta : {0.3, 0.15, 0.075, 0.3, 1e-6}) {
    ASSERT_TRUE(lu.factorize(a.sparseView(), b.sparseView(), beta));
    const Eigen::MatrixXd full = a + beta * b;
    const Eigen::MatrixXd x = lu.solve(rhs), reference = dense_solution(full, rhs);
    EXPECT_LT((x - reference).norm() / reference.norm(), 1e-10) << "beta " << beta;
    EXPECT_LT((full * x - rhs).norm() / rhs.norm(), 1e-11);
    ++compared;
  }
  EXPECT_EQ(compared, 5);
  EXPECT_EQ(lu.analyses(), 1);  // one pattern
  EXPECT_GE(lu.refactorizations(), 1);
  EXPECT_EQ(lu.pivoting_factorizations() + lu.refactorizations(), 5);
}

TEST(TrialLU, FactorizesAfreshWhenTheOldPivotsWouldGrow) {
  // The first matrix is diagonally dominant (no row exchanges); in the second the diagonal is
  // tiny, so the first's pivot sequence would divide by it: the refactorization's first solve is
  // not backward stable and is redone after a factorization with pivoting.
  const int n = 60;
  const Eigen::MatrixXd a = saddle_like(n, 3, 5);
  const Eigen::MatrixXd dominant = a + 50 * Eigen::MatrixXd::Identity(n, n);
  const Eigen::MatrixXd weak = 1e-3 * a + 1e-12 * Eigen::MatrixXd::Identity(n, n);
  const Eigen::SparseMatrix<double> none(n, n);
  TrialLU lu;
  ASSERT_TRUE(lu.factorize(dominant.sparseView(), none, 0.0));
  const Eigen::VectorXd rhs = Eigen::VectorXd::Random(n);
  EXPECT_LT((dominant * lu.solve(rhs) - rhs).norm() / rhs.norm(), 1e-12);
  ASSERT_TRUE(lu.factorize(dominant.sparseView(), none, 0.0));  // the same matrix: kept
  EXPECT_LT((dominant * lu.solve(rhs) - rhs).norm() / rhs.norm(), 1e-12);
  EXPECT_EQ(lu.refactorizations(), 1);
  EXPECT_EQ(lu.rejected_refactorizations(), 0);
  const long before = lu.pivoting_factorizations();
  ASSERT_TRUE(lu.factorize(weak.sparseView(), none, 0.0));
  EXPECT_EQ(lu.refactorizations(), 2);  // tried with the first pivot sequence
  const Eigen::VectorXd x = lu.solve(rhs);
  EXPECT_EQ(lu.analyses(), 1);  // the same pattern
  EXPECT_EQ(lu.rejected_refactorizations(), 1);
  EXPECT_EQ(lu.pivoting_factorizations(), before + 1);
  EXPECT_LT((weak * x - rhs).norm() / rhs.norm(), 1e-10);
  EXPECT_LT((weak * lu.solve(rhs) - rhs).norm() / rhs.norm(), 1e-10);  // later solves: no new check
  EXPECT_EQ(lu.pivoting_factorizations(), before + 1);
}

TEST(TrialLU, PivotsOnTheDiagonalOfADominantMatrixWhoseRowsDifferInSize) {
  // Rows of (66) differ in size by orders of magnitude (velocity, curvature, multiplier rows).
  // Threshold pivoting must compare entries of the scaled rows: a diagonally dominant band with
  // rows scaled by 1e-4 … 1e4 keeps every pivot on its diagonal, where unscaled comparison would
  // take a larger neighbouring row's entry (and fill in; on a 2000-element curve the factors grew
  // with every factorization).
  const int n = 400;
  std::mt19937 rng(7);
  std::uniform_real_distribution<double> exponent(-4, 4);
  Eigen::MatrixXd m = Eigen::MatrixXd::Zero(n, n);
  for (int i = 0; i < n; ++i) {
    const double row = std::pow(10.0, exponent(rng));
    m(i, i) = 4 * row;
    m(i, (i + 1) % n) = -row;
    m(i, (i + n - 1) % n) = -row;
  }
  const Eigen::SparseMatrix<double> none(n, n);
  TrialLU lu;
  ASSERT_TRUE(lu.factorize(m.sparseView(), none, 0.0));
  EXPECT_EQ(lu.pivoting_factorizations(), 1);
  EXPECT_EQ(lu.off_diagonal_pivots(), 0);
  const Eigen::VectorXd rhs = Eigen::VectorXd::Random(n);
  const Eigen::VectorXd reference = dense_solution(m, rhs);
  EXPECT_LT((lu.solve(rhs) - reference).norm() / reference.norm(), 1e-12);
  // A refactorization keeps those pivots (without rescaling the rows) and stays accurate.
  const Eigen::MatrixXd changed = m + 0.1 * Eigen::MatrixXd(m.diagonal().asDiagonal());
  ASSERT_TRUE(lu.factorize(changed.sparseView(), none, 0.0));
  const Eigen::VectorXd x = lu.solve(rhs), expected = dense_solution(changed, rhs);
  EXPECT_EQ(lu.refactorizations(), 1);
  EXPECT_EQ(lu.rejected_refactorizations(), 0);
  EXPECT_LT((x - expected).norm() / expected.norm(), 1e-12);
}

TEST(TrialLU, NewPatternIsAnalysedAgain) {
  TrialLU lu;
  const Eigen::SparseMatrix<double> none20(20, 20), none30(30, 30);
  ASSERT_TRUE(lu.factorize(saddle_like(20, 2, 1).sparseView(), none20, 0.0));
  ASSERT_TRUE(lu.factorize(saddle_like(30, 2, 2).sparseView(), none30, 0.0));
  EXPECT_EQ(lu.analyses(), 2);
  const Eigen::MatrixXd m = saddle_like(30, 2, 2);
  const Eigen::VectorXd rhs = Eigen::VectorXd::Random(30);
  EXPECT_LT((m * lu.solve(rhs) - rhs).norm() / rhs.norm(), 1e-10);
}

TEST(TrialLU, ReportsSingularAndNonFiniteMatrices) {
  const int n = 30;
  Eigen::MatrixXd a = saddle_like(n, 3, 9);
  const Eigen::SparseMatrix<double> none(n, n);
  TrialLU lu;
  ASSERT_TRUE(lu.factorize(a.sparseView(), none, 0.0));
  Eigen::SparseMatrix<double> singular = a.sparseView();
  for (int j = 0; j < n; ++j)
    if (singular.coeff(10, j) != 0) singular.coeffRef(10, j) = 0;  // the pattern stays
  EXPECT_FALSE(lu.factorize(singular, none, 0.0));
  EXPECT_EQ(lu.analyses(), 1);
  Eigen::MatrixXd bad = a;
  bad(3, 3) = std::nan("");
  EXPECT_FALSE(lu.factorize(bad.sparseView(), none, 0.0));
}

}  // namespace
}  // namespace taut::sqp
