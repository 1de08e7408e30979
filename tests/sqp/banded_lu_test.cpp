#include "taut/sqp/banded_lu.hpp"

#include <gtest/gtest.h>

#include <random>

namespace taut::sqp {
namespace {

// A banded matrix with zero diagonal blocks (like the multiplier rows of (66)) and a border.
Eigen::MatrixXd saddle_like(int n, int band, int border, unsigned seed) {
  std::mt19937 rng(seed);
  std::normal_distribution<double> normal(0, 1);
  Eigen::MatrixXd a = Eigen::MatrixXd::Zero(n, n);
  for (int i = 0; i < n - border; ++i)
    for (int j = std::max(0, i - band); j < std::min(n - border, i + band + 1); ++j)
      if (i % 5 != 4 || j % 5 != 4) a(i, j) = normal(rng);
  for (int k = n - border; k < n; ++k) {
    for (int j = 0; j < 3; ++j) {
      a(k, j) = normal(rng);
      a(j, k) = normal(rng);
      a(k, n - border - 1 - j) = normal(rng);
      a(n - border - 1 - j, k) = normal(rng);
    }
    for (int j = n - border; j < n; ++j) a(k, j) = normal(rng);
  }
  return a;
}

TEST(BorderedBandedLU, MatchesDenseLu) {
  for (int border : {0, 6}) {
    const int n = 200;
    const Eigen::MatrixXd a = saddle_like(n, 7, border, 3 + border);
    const Eigen::MatrixXd b = saddle_like(n, 7, border, 11 + border) * 0.1;
    std::vector<int> order(n);
    for (int i = 0; i < n; ++i) order[i] = (i * 1) % n;  // identity numbering
    BorderedBandedLU lu;
    const double beta = 0.3;
    ASSERT_TRUE(lu.factorize(a.sparseView(), b.sparseView(), beta, order, border));
    EXPECT_EQ(lu.lower_bandwidth(), 7);
    const Eigen::MatrixXd rhs = Eigen::MatrixXd::Random(n, 2);
    const Eigen::MatrixXd x = lu.solve(rhs);
    const Eigen::MatrixXd full = a + beta * b;
    const Eigen::MatrixXd reference = full.fullPivLu().solve(rhs);
    EXPECT_LT((x - reference).norm() / reference.norm(), 1e-10) << "border " << border;
    EXPECT_LT((full * x - rhs).norm(), 1e-9);
  }
}

TEST(BorderedBandedLU, RenumberingIsApplied) {
  // order = reversal: the factorized matrix is P A Pᵀ, so solving P A Pᵀ y = P b gives y = P x.
  const int n = 60;
  const Eigen::MatrixXd a = saddle_like(n, 4, 0, 5);
  std::vector<int> order(n);
  for (int i = 0; i < n; ++i) order[i] = n - 1 - i;
  BorderedBandedLU lu;
  ASSERT_TRUE(lu.factorize(a.sparseView(), Eigen::SparseMatrix<double>(n, n), 0.0, order, 0));
  const Eigen::VectorXd b = Eigen::VectorXd::Random(n);
  Eigen::VectorXd pb(n);
  for (int i = 0; i < n; ++i) pb[order[i]] = b[i];
  const Eigen::VectorXd y = lu.solve(pb);
  Eigen::VectorXd x(n);
  for (int i = 0; i < n; ++i) x[i] = y[order[i]];
  EXPECT_LT((a * x - b).norm(), 1e-10);
}

TEST(BorderedBandedLU, ReportsSingularMatrices) {
  const int n = 30;
  Eigen::MatrixXd a = saddle_like(n, 3, 0, 9);
  a.row(10).setZero();
  std::vector<int> order(n);
  for (int i = 0; i < n; ++i) order[i] = i;
  BorderedBandedLU lu;
  EXPECT_FALSE(lu.factorize(a.sparseView(), Eigen::SparseMatrix<double>(n, n), 0.0, order, 0));
}

}  // namespace
}  // namespace taut::sqp
