#include "taut/tighten/nnls.hpp"

#include <gtest/gtest.h>

#include <random>

namespace taut::tighten {
namespace {

using SpMat = Eigen::SparseMatrix<double>;

// A random sparse matrix with `per_column` non-zeros per column, like a rigidity matrix.
SpMat random_sparse(std::mt19937& rng, int rows, int cols, int per_column) {
  std::uniform_int_distribution<int> row(0, rows - 1);
  std::normal_distribution<double> value;
  std::vector<Eigen::Triplet<double>> t;
  for (int c = 0; c < cols; ++c)
    for (int k = 0; k < per_column; ++k) t.emplace_back(row(rng), c, value(rng));
  SpMat A(rows, cols);
  A.setFromTriplets(t.begin(), t.end());
  return A;
}

Eigen::VectorXd random_vector(std::mt19937& rng, int n) {
  std::normal_distribution<double> value;
  Eigen::VectorXd v(n);
  for (int i = 0; i < n; ++i) v[i] = value(rng);
  return v;
}

TEST(Nnls, TinyProblemWithKnownAnswer) {
  // min |x1 e1 + x2 e2 - (1, -1)| over x >= 0: x = (1, 0), residual 1.
  SpMat A(2, 2);
  A.insert(0, 0) = 1;
  A.insert(1, 1) = 1;
  const Eigen::Vector2d b(1, -1);
  const auto r = solve_nnls(A, b, NnlsOptions::exact());
  EXPECT_NEAR(r.x[0], 1.0, 1e-14);
  EXPECT_EQ(r.x[1], 0.0);
  EXPECT_NEAR(r.residual_norm, 1.0, 1e-14);
  EXPECT_EQ(r.method, NnlsMethod::block_pivoting);
}

TEST(Nnls, MatchesDenseReferenceOnRandomSparseProblems) {
  std::mt19937 rng(42);
  int compared = 0, pivoting = 0;
  for (int trial = 0; trial < 200; ++trial) {
    const int rows = 30 + trial % 50, cols = 5 + trial % 40;
    const SpMat A = random_sparse(rng, rows, cols, 1 + trial % 12);
    const Eigen::VectorXd b = random_vector(rng, rows);
    const auto fast = solve_nnls(A, b, NnlsOptions::exact());
    const auto ref = solve_nnls_dense(Eigen::MatrixXd(A), b);
    // The projection A x is unique even when x is not.
    EXPECT_NEAR(fast.residual_norm, ref.residual_norm, 1e-9 * (1 + ref.residual_norm)) << trial;
    EXPECT_LT((A * fast.x - A * ref.x).norm(), 1e-7 * (1 + b.norm())) << trial;
    EXPECT_LT(nnls_kkt_violation(A, b, fast.x), 1e-8) << trial;
    EXPECT_TRUE((fast.x.array() >= 0).all());
    pivoting += fast.method == NnlsMethod::block_pivoting;
    ++compared;
  }
  EXPECT_EQ(compared, 200);
  EXPECT_GT(pivoting, 150);  // the fast path is the usual one
}

TEST(Nnls, WarmStartFromTheFinalFreeSetGivesTheSameSolutionInFewerPivots) {
  std::mt19937 rng(7);
  int compared = 0;
  for (int trial = 0; trial < 40; ++trial) {
    const int rows = 60, cols = 30 + trial;
    const SpMat A = random_sparse(rng, rows, cols, 6);
    const Eigen::VectorXd b = random_vector(rng, rows);
    const auto cold = solve_nnls(A, b);
    ASSERT_TRUE(cold.factor);
    std::vector<char> free(cols, 0);
    for (const int j : cold.factor->free()) free[j] = 1;
    const auto warm = solve_nnls(A, b, NnlsOptions{}, free);
    EXPECT_LT((A * warm.x - A * cold.x).norm(), 1e-9 * (1 + b.norm())) << trial;
    EXPECT_EQ(warm.iterations, 1) << trial;  // the right free set is confirmed by one solve
    EXPECT_LE(warm.iterations, cold.iterations);
    // The factor it returns solves the normal equations of its free set.
    const auto& F = warm.factor->free();
    Eigen::VectorXd rhs = Eigen::VectorXd::Ones(static_cast<long>(F.size())), z;
    EXPECT_TRUE(warm.factor->solve(rhs, z));
    EXPECT_EQ(z.size(), rhs.size());
    ++compared;
  }
  EXPECT_EQ(compared, 40);
  EXPECT_THROW(solve_nnls(SpMat(3, 2), Eigen::VectorXd::Ones(3), NnlsOptions{}, {1}),
               std::invalid_argument);
}

// Problems with dependent columns, like repeated struts: b inside the cone, so that dependent
// columns are active at the optimum.
struct RankDeficient {
  Eigen::MatrixXd D;
  Eigen::VectorXd b;
};
RankDeficient rank_deficient(std::mt19937& rng) {
  const int rows = 40, cols = 20;
  Eigen::MatrixXd D(random_sparse(rng, rows, cols, 6));
  D.conservativeResize(rows, cols + 3);
  D.col(cols) = D.col(0);
  D.col(cols + 1) = D.col(1) + D.col(2);
  D.col(cols + 2) = 2 * D.col(3);
  const Eigen::VectorXd w = random_vector(rng, cols + 3).cwiseAbs();
  return {D, D * w + 1e-3 * random_vector(rng, rows)};
}

TEST(Nnls, RankDeficientProblemsAreSolvedExactlyByProximalSteps) {
  std::mt19937 rng(7);
  int compared = 0;
  for (int trial = 0; trial < 60; ++trial) {
    const auto [D, b] = rank_deficient(rng);
    const SpMat S = D.sparseView();
    const auto fast = solve_nnls(S, b, NnlsOptions::exact());
    const auto ref = solve_nnls_dense(D, b);
    EXPECT_NEAR(fast.residual_norm, ref.residual_norm, 1e-8 * (1 + b.norm())) << trial;
    EXPECT_LT(nnls_kkt_violation(S, b, fast.x), 1e-7) << trial;
    EXPECT_EQ(fast.method, NnlsMethod::block_pivoting) << fast.fallback_reason;
    ++compared;
  }
  EXPECT_EQ(compared, 60);
}

TEST(Nnls, DefaultRegularisedSolveIsCloseToExact) {
  std::mt19937 rng(9);
  for (int trial = 0; trial < 60; ++trial) {
    const auto [D, b] = rank_deficient(rng);
    const auto fast = solve_nnls(D.sparseView(), b);
    const auto ref = solve_nnls_dense(D, b);
    EXPECT_LT((D * fast.x - D * ref.x).norm(), 1e-4 * b.norm()) << trial;
  }
}

TEST(Nnls, WithoutRegularisationSingularNormalEquationsRaiseItAndStayExact) {
  std::mt19937 rng(11);
  const auto [D, b] = rank_deficient(rng);
  NnlsOptions o;
  o.regularization = 0;  // singular normal equations: the factorisation fails at mu = 0
  o.interior_point = false;
  const auto r = solve_nnls(D.sparseView(), b, o);
  EXPECT_EQ(r.method, NnlsMethod::block_pivoting);
  EXPECT_TRUE(r.fallback_reason.empty());
  EXPECT_GT(r.regularization, 0);
  EXPECT_NEAR(r.residual_norm, solve_nnls_dense(D, b).residual_norm, 1e-8 * b.norm());
}

TEST(Nnls, PivotingThatDoesNotConvergeFallsBackToTheActiveSetMethod) {
  std::mt19937 rng(11);
  const auto [D, b] = rank_deficient(rng);
  NnlsOptions o;
  o.max_iterations = 1;  // no pivoting converges in one exchange, at any regularization
  o.start_all_free = false;
  o.interior_point = false;
  const auto r = solve_nnls(D.sparseView(), b, o);
  EXPECT_EQ(r.method, NnlsMethod::active_set);
  EXPECT_FALSE(r.fallback_reason.empty());
  EXPECT_NEAR(r.residual_norm, solve_nnls_dense(D, b).residual_norm, 1e-10 * b.norm());
}

TEST(Nnls, PivotingThatDoesNotConvergeHandsOverToTheInteriorPointMethodWhichIsExact) {
  std::mt19937 rng(13);
  int compared = 0;
  for (int trial = 0; trial < 40; ++trial) {
    const auto [D, b] = rank_deficient(rng);
    const SpMat S = D.sparseView();
    NnlsOptions o;
    o.max_iterations = 1;  // the pivoting gives up at once
    o.start_all_free = false;
    const auto r = solve_nnls(S, b, o);
    const auto ref = solve_nnls_dense(D, b);
    ASSERT_EQ(r.method, NnlsMethod::interior_point) << trial;
    EXPECT_TRUE(r.fallback_reason.empty());
    EXPECT_NEAR(r.residual_norm, ref.residual_norm, 1e-8 * (1 + b.norm())) << trial;
    EXPECT_LT((D * r.x - D * ref.x).norm(), 1e-6 * b.norm()) << trial;
    EXPECT_LT(nnls_kkt_violation(S, b, r.x), 1e-6) << trial;
    EXPECT_GE(r.x.minCoeff(), 0.0);
    // The factorisation of its loaded set is kept for the caller (the chord correction).
    ASSERT_TRUE(r.factor);
    for (const int c : r.factor->free()) EXPECT_GE(r.x[c], 0.0);
    ++compared;
  }
  EXPECT_EQ(compared, 40);
}

TEST(Nnls, EmptyAndZeroProblems) {
  SpMat A(5, 0);
  const auto r = solve_nnls(A, Eigen::VectorXd::Ones(5));
  EXPECT_EQ(r.x.size(), 0);
  EXPECT_NEAR(r.residual_norm, std::sqrt(5.0), 1e-14);
  NnlsOptions bad;
  bad.max_iterations = 0;
  EXPECT_THROW(bad.validate(), std::invalid_argument);
}

}  // namespace
}  // namespace taut::tighten
