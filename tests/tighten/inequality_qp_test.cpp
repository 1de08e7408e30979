#include "taut/tighten/inequality_qp.hpp"

#include <gtest/gtest.h>

#include <Eigen/Dense>

#include <random>

namespace taut::tighten {
namespace {

using SpMat = Eigen::SparseMatrix<double>;

SpMat sparse(const Eigen::MatrixXd& m) { return m.sparseView(); }

TEST(InequalityQp, OneActiveBoundInThePlane) {
  // min ½|d|² − d₀ − d₁ with d₀ ≤ 0.5: d = (0.5, 1), multiplier 0.5.
  Eigen::MatrixXd g(2, 1);
  g << -1, 0;
  const auto r = solve_inequality_qp(sparse(Eigen::MatrixXd::Identity(2, 2)), Eigen::Vector2d(-1, -1), sparse(g),
                                     Eigen::VectorXd::Constant(1, -0.5));
  ASSERT_TRUE(r.ok);
  EXPECT_NEAR(r.d[0], 0.5, 1e-9);
  EXPECT_NEAR(r.d[1], 1.0, 1e-9);
  EXPECT_NEAR(r.lambda[0], 0.5, 1e-9);
}

TEST(InequalityQp, WithoutConstraintsItIsTheNewtonStep) {
  Eigen::MatrixXd h(2, 2);
  h << 2, 1, 1, 3;
  const Eigen::Vector2d g(1, -2);
  const auto r = solve_inequality_qp(sparse(h), g, SpMat(2, 0), Eigen::VectorXd(0));
  ASSERT_TRUE(r.ok);
  EXPECT_LT((h * r.d + g).norm(), 1e-9 * g.norm());
}

// Random degenerate problems — more constraints than unknowns, repeated and nearly parallel
// rows, as the struts of a finely resolved tight curve — checked against the KKT conditions.
TEST(InequalityQp, DegenerateProblemsMeetTheKktConditions) {
  std::mt19937 rng(3);
  std::normal_distribution<double> z;
  int checked = 0;
  for (int trial = 0; trial < 20; ++trial) {
    const int n = 6, m = 15;
    Eigen::MatrixXd b(n, n);
    for (auto& v : b.reshaped()) v = z(rng);
    const Eigen::MatrixXd h = b * b.transpose() + 0.1 * Eigen::MatrixXd::Identity(n, n);
    Eigen::MatrixXd g(n, m);
    for (auto& v : g.reshaped()) v = z(rng);
    g.col(1) = g.col(0);                                                 // a repeated constraint
    g.col(2) = g.col(0) + 1e-9 * Eigen::VectorXd::Ones(n);               // and a nearly parallel one
    Eigen::VectorXd r(m);
    for (auto& v : r) v = -std::abs(z(rng));  // d = 0 is feasible
    r[1] = r[0];
    r[2] = r[0];
    Eigen::VectorXd grad(n);
    for (auto& v : grad) v = 3 * z(rng);
    const auto out = solve_inequality_qp(sparse(h), grad, sparse(g), r);
    ASSERT_TRUE(out.ok) << "trial " << trial;
    const Eigen::VectorXd slack = g.transpose() * out.d - r;
    EXPECT_LT((h * out.d + grad - g * out.lambda).norm(), 1e-7 * grad.norm()) << "stationarity";
    EXPECT_GT(slack.minCoeff(), -1e-9) << "feasibility";
    EXPECT_GE(out.lambda.minCoeff(), 0.0) << "dual feasibility";
    EXPECT_LT(slack.cwiseProduct(out.lambda).cwiseAbs().maxCoeff(), 1e-8) << "complementarity";
    // Binding somewhere, or the unconstrained minimizer: the test compares a real case.
    const Eigen::VectorXd free = h.ldlt().solve(-grad);
    if ((g.transpose() * free - r).minCoeff() < 0) EXPECT_GT(out.lambda.maxCoeff(), 1e-6);
    ++checked;
  }
  EXPECT_EQ(checked, 20);
}

}  // namespace
}  // namespace taut::tighten
