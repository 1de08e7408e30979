#include "taut/relax/sobolev.hpp"

#include <gtest/gtest.h>

#include <Eigen/Eigenvalues>
#include <random>

#include "taut/catalog/builtin.hpp"

namespace taut::relax {
namespace {

TEST(Sobolev, MatrixIsSymmetricSemidefiniteWithTheConstantsAsKernel) {
  const geom::Link link = catalog::builtin_curve("trefoil:30");
  const Eigen::MatrixXd a = sobolev_matrix(link);
  ASSERT_EQ(a.rows(), 30);
  EXPECT_LT((a - a.transpose()).norm(), 1e-12 * a.norm());
  EXPECT_LT((a * Eigen::VectorXd::Ones(30)).norm(), 1e-12 * a.norm());
  const Eigen::SelfAdjointEigenSolver<Eigen::MatrixXd> eig(a);
  EXPECT_GT(eig.eigenvalues()[0], -1e-10 * eig.eigenvalues()[29]);
  EXPECT_GT(eig.eigenvalues()[1], 1e-8 * eig.eigenvalues()[29]);  // one null vector only
}

// g represents the differential in the A metric on the fields that keep the barycentre and the
// length: <g, v>_A = <f, v> for every such v, and g is one of them.
TEST(Sobolev, GradientRepresentsTheDifferentialOnTheConstraintSpace) {
  const geom::Link link = catalog::builtin_curve("trefoil:30");
  const long n = 30;
  const Eigen::MatrixXd a = sobolev_matrix(link);
  std::mt19937 rng(3);
  std::normal_distribution<double> z;
  Eigen::VectorXd f(3 * n), lg(3 * n);
  for (long i = 0; i < 3 * n; ++i) f[i] = z(rng), lg[i] = z(rng);
  const Eigen::VectorXd g = sobolev_gradient(a, f, lg);
  auto mean_free = [&](Eigen::VectorXd v) {
    for (int c = 0; c < 3; ++c) {
      double m = 0;
      for (long i = 0; i < n; ++i) m += v[3 * i + c] / static_cast<double>(n);
      for (long i = 0; i < n; ++i) v[3 * i + c] -= m;
    }
    return v;
  };
  auto a_product = [&](const Eigen::VectorXd& u, const Eigen::VectorXd& v) {
    double s = 0;
    for (int c = 0; c < 3; ++c) {
      Eigen::VectorXd uc(n), vc(n);
      for (long i = 0; i < n; ++i) uc[i] = u[3 * i + c], vc[i] = v[3 * i + c];
      s += uc.dot(a * vc);
    }
    return s;
  };
  EXPECT_LT((mean_free(g) - g).norm(), 1e-10 * g.norm());
  EXPECT_NEAR(lg.dot(g), 0, 1e-10 * lg.norm() * g.norm());
  int compared = 0;
  for (int trial = 0; trial < 5; ++trial) {
    Eigen::VectorXd v(3 * n);
    for (long i = 0; i < 3 * n; ++i) v[i] = z(rng);
    v = mean_free(v);
    const Eigen::VectorXd lm = mean_free(lg);
    v -= (lg.dot(v) / lg.dot(lm)) * lm;  // keeps the length to first order, still mean-free
    ASSERT_NEAR(lg.dot(v), 0, 1e-10 * v.norm() * lg.norm());
    EXPECT_NEAR(a_product(g, v), f.dot(v), 1e-9 * std::abs(f.dot(v)) + 1e-9);
    ++compared;
  }
  EXPECT_EQ(compared, 5);
}

// The Schur-complement shortcut (C G C^t as (Delta G Delta^t) o (t_I . t_J)) equals the generic
// constrained solve with every edge's row, on a link (two components: the rows couple nothing
// across them) and with the Sobolev inverse and the identity (L2).
TEST(Sobolev, TheEdgeLengthSolveEqualsTheGenericConstrainedSolve) {
  const geom::Link link = catalog::builtin_curve("hopf");
  const long n = link.vertex_count();
  const Eigen::MatrixXd a = sobolev_matrix(link);
  std::mt19937 rng(5);
  std::normal_distribution<double> z;
  Eigen::VectorXd f(3 * n);
  for (long i = 0; i < 3 * n; ++i) f[i] = z(rng);
  for (int c = 0; c < 3; ++c) {
    double m = 0;
    for (long i = 0; i < n; ++i) m += f[3 * i + c] / static_cast<double>(n);
    for (long i = 0; i < n; ++i) f[3 * i + c] -= m;
  }
  std::vector<Eigen::VectorXd> rows;
  int first = 0;
  for (const auto& c : link.components) {
    for (int e = 0; e < c.edge_count(); ++e) {
      const int p = first + e, q = first + c.edge_end(e);
      const geom::Vec3 t = (c.vertex(c.edge_end(e)) - c.vertex(e)).normalized();
      Eigen::VectorXd r = Eigen::VectorXd::Zero(3 * n);
      r.segment<3>(3L * q) += t;
      r.segment<3>(3L * p) -= t;
      rows.push_back(r);
    }
    first += c.vertex_count();
  }
  const Eigen::MatrixXd g = sobolev_inverse(a);
  // G inverts A on mean-free fields.
  Eigen::VectorXd u = Eigen::VectorXd::Random(n);
  u.array() -= u.mean();
  EXPECT_LT((a * (g * u) - u).norm(), 1e-8 * u.norm());
  EXPECT_LT(std::abs((g * u).mean()), 1e-10 * (g * u).norm());
  int compared = 0;
  for (const Eigen::MatrixXd& inverse : {g, Eigen::MatrixXd(Eigen::MatrixXd::Identity(n, n))}) {
    const auto apply = [&](const Eigen::VectorXd& v) {
      Eigen::VectorXd out(3 * n);
      for (int c = 0; c < 3; ++c) {
        Eigen::VectorXd vc(n);
        for (long i = 0; i < n; ++i) vc[i] = v[3 * i + c];
        const Eigen::VectorXd w = inverse * vc;
        for (long i = 0; i < n; ++i) out[3 * i + c] = w[i];
      }
      return out;
    };
    const Eigen::VectorXd generic = constrained_solve(apply, f, rows);
    const Eigen::VectorXd fast = solve_keeping_edge_lengths(inverse, link, f);
    ASSERT_GT(generic.norm(), 0);
    EXPECT_LT((fast - generic).norm(), 1e-8 * generic.norm());
    for (const auto& r : rows) EXPECT_NEAR(r.dot(fast), 0, 1e-9 * fast.norm());
    ++compared;
  }
  EXPECT_EQ(compared, 2);
}

}  // namespace
}  // namespace taut::relax
