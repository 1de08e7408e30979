// The finite-difference helper itself: it must fail a wrong or non-finite gradient.

#include "support/finite_difference.hpp"

#include <gtest/gtest.h>

#include <limits>

namespace taut::test {
namespace {

double energy(const Eigen::VectorXd& x) { return x.squaredNorm() + x[0] * x[1]; }

Eigen::VectorXd exact_gradient(const Eigen::VectorXd& x) {
  Eigen::VectorXd g = 2 * x;
  g[0] += x[1];
  g[1] += x[0];
  return g;
}

TEST(FiniteDifference, PassesTheExactGradientAndFailsWrongOrNonFiniteOnes) {
  const Eigen::VectorXd x = Eigen::VectorXd::LinSpaced(5, -1, 2);
  const FdResult good = check_gradient(energy, x, exact_gradient(x));
  EXPECT_EQ(good.compared, 5);
  EXPECT_LT(good.max_error, 1e-8);
  Eigen::VectorXd wrong = exact_gradient(x);
  wrong[3] += 0.1;
  EXPECT_GT(check_gradient(energy, x, wrong).max_error, 0.01);
  const Eigen::VectorXd nan = Eigen::VectorXd::Constant(5, std::numeric_limits<double>::quiet_NaN());
  const FdResult r = check_gradient(energy, x, nan);
  EXPECT_EQ(r.compared, 5);
  EXPECT_FALSE(r.max_error < 1e-6);  // NaN is no agreement (std::max(e, NaN) had kept e = 0)
  Eigen::VectorXd one_inf = exact_gradient(x);
  one_inf[2] = std::numeric_limits<double>::infinity();
  EXPECT_FALSE(check_gradient(energy, x, one_inf).max_error < 1e-6);
}

}  // namespace
}  // namespace taut::test
