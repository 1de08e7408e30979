#include "taut/tighten/newton.hpp"

#include <gtest/gtest.h>

#include <random>

#include "taut/catalog/builtin.hpp"
#include "taut/geom/segment_distance.hpp"
#include "taut/thickness/minrad.hpp"
#include "taut/tighten/rigidity.hpp"
#include "taut/tighten/tighten.hpp"

namespace taut::tighten {
namespace {

using geom::Vec3;

// Second differences of a value function f: R^N -> R, independent of the gradients the
// Hessians are built from.
template <int N, typename F>
Eigen::Matrix<double, N, N> second_differences(const Eigen::Matrix<double, N, 1>& x, double h, const F& f) {
  Eigen::Matrix<double, N, N> out;
  for (int i = 0; i < N; ++i)
    for (int j = 0; j < N; ++j) {
      auto at = [&](double a, double b) {
        Eigen::Matrix<double, N, 1> y = x;
        y[i] += a;
        y[j] += b;
        return f(y);
      };
      out(i, j) = (at(h, h) - at(h, -h) - at(-h, h) + at(-h, -h)) / (4 * h * h);
    }
  return out;
}

TEST(Newton, SegmentDistanceHessianMatchesSecondDifferencesOfTheDistance) {
  std::mt19937 rng(7);
  std::uniform_real_distribution<double> u(-1, 1);
  int compared = 0;
  for (int trial = 0; trial < 20; ++trial) {
    // Two skew segments whose closest points are inside both (the strut case).
    const Vec3 p0(u(rng), u(rng), -1.5 + 0.2 * u(rng)), p1(u(rng), u(rng), 1.5 + 0.2 * u(rng));
    const Vec3 q0(-1.5 + 0.2 * u(rng), 2 + u(rng), u(rng)), q1(1.5 + 0.2 * u(rng), 2 + u(rng), u(rng));
    const auto pair = geom::closest_points(p0, p1, q0, q1);
    if (pair.s < 0.05 || pair.s > 0.95 || pair.t < 0.05 || pair.t > 0.95) continue;
    Eigen::Matrix<double, 12, 1> x;
    x << p0, p1, q0, q1;
    const auto fd = second_differences<12>(x, 1e-4, [](const Eigen::Matrix<double, 12, 1>& y) {
      return geom::closest_points(y.segment<3>(0), y.segment<3>(3), y.segment<3>(6), y.segment<3>(9)).distance;
    });
    const auto h = segment_distance_hessian(p0, p1, q0, q1);
    EXPECT_LT((h - fd).norm(), 1e-5 * std::max(1.0, fd.norm())) << "trial " << trial;
    EXPECT_GT(fd.norm(), 1e-3);  // a Hessian that is not zero was compared
    ++compared;
  }
  EXPECT_GE(compared, 5);
}

TEST(Newton, MinRadHessianMatchesSecondDifferencesOfMinRad) {
  std::mt19937 rng(11);
  std::uniform_real_distribution<double> u(-0.3, 0.3);
  int compared = 0;
  for (int trial = 0; trial < 10; ++trial) {
    const Vec3 prev(-1 + u(rng), u(rng), u(rng)), v(u(rng), 0.5 + u(rng), u(rng)), next(1 + u(rng), u(rng), u(rng));
    for (const int side : {+1, -1}) {
      Eigen::Matrix<double, 9, 1> x;
      x << prev, v, next;
      const auto fd = second_differences<9>(x, 1e-4, [side](const Eigen::Matrix<double, 9, 1>& y) {
        return side > 0 ? thickness::minrad_plus(y.segment<3>(0), y.segment<3>(3), y.segment<3>(6))
                        : thickness::minrad_minus(y.segment<3>(0), y.segment<3>(3), y.segment<3>(6));
      });
      const auto h = minrad_hessian(prev, v, next, side);
      EXPECT_LT((h - fd).norm(), 1e-5 * std::max(1.0, fd.norm())) << "trial " << trial << " side " << side;
      EXPECT_GT(fd.norm(), 1e-3);
      ++compared;
    }
  }
  EXPECT_EQ(compared, 20);
}

TEST(Newton, LengthHessianIsTheDerivativeOfTheLengthGradient) {
  geom::Link link = catalog::builtin_curve("trefoil:24");
  const Eigen::VectorXd x = flatten(link);
  const Eigen::SparseMatrix<double> h = length_hessian(link);
  std::mt19937 rng(3);
  std::normal_distribution<double> g;
  Eigen::VectorXd dir(x.size());
  for (int i = 0; i < dir.size(); ++i) dir[i] = g(rng);
  const double eps = 1e-6;
  geom::Link up = link, down = link;
  unflatten(x + eps * dir, up);
  unflatten(x - eps * dir, down);
  const Eigen::VectorXd fd = (length_gradient(up) - length_gradient(down)) / (2 * eps);
  const Eigen::VectorXd hv = h * dir;
  EXPECT_GT(hv.norm(), 1e-2);
  EXPECT_LT((hv - fd).norm(), 1e-6 * hv.norm());
  // Symmetric and positive semi-definite (each edge's block is a projection over its length).
  EXPECT_LT((Eigen::MatrixXd(h) - Eigen::MatrixXd(h).transpose()).norm(), 1e-12);
  EXPECT_GE(dir.dot(hv), 0.0);
}

// A point where the first-order method has converged (curve left at unit thickness, with its
// active struts and kinks and NNLS multipliers in the summary), computed once for the tests.
struct ConvergedPoint {
  geom::Link link;
  TightenSummary summary;
};

const ConvergedPoint& converged_trefoil() {
  static const ConvergedPoint point = [] {
    ConvergedPoint p{catalog::builtin_curve("trefoil:60"), {}};
    TightenOptions o;
    o.stop_residual = 3e-4;
    o.max_steps = 20000;
    p.summary = tighten(p.link, o);
    return p;
  }();
  return point;
}

TEST(Newton, AtAConvergedPointOfTheGradientMethodTheMultipliersAgree) {
  const geom::Link& link = converged_trefoil().link;
  const TightenSummary& s = converged_trefoil().summary;
  ASSERT_EQ(s.termination, Termination::converged);
  const Eigen::VectorXd gradient = length_gradient(link);
  const NewtonStep step = newton_step(link, s.final_struts, s.final_kinks, s.multipliers, gradient);
  ASSERT_TRUE(step.ok);
  EXPECT_GT(step.loaded, 10);
  // The SQP step barely moves the curve, and its multipliers (−ν of the KKT system) carry the
  // same compressions as the NNLS ones.
  EXPECT_LT(step.direction.cwiseAbs().maxCoeff(), 1e-2);
  EXPECT_GT(s.multipliers.sum(), 1.0);
  EXPECT_LT((step.multipliers - s.multipliers).norm(), 0.05 * s.multipliers.norm());
  // Both balance the length gradient to the order of the residual (Thm. 2.18).
  const Eigen::SparseMatrix<double> a = rigidity_matrix(link, s.final_struts, s.final_kinks);
  const double unbalanced = (gradient + a * step.multipliers).norm() / gradient.norm();
  EXPECT_LT(unbalanced, 20 * s.residual);  // 12x measured; a random load vector gives ~1
}

TEST(Newton, TheInequalityStepKeepsEveryConstraintAndBalancesTheLengthGradient) {
  const geom::Link& link = converged_trefoil().link;
  const TightenSummary& s = converged_trefoil().summary;
  ASSERT_EQ(s.termination, Termination::converged);
  const double tau = TightenOptions{}.tau;  // the kinks' target in the run above
  const Eigen::VectorXd gradient = length_gradient(link);
  NewtonStepOptions no;
  no.inequality = true;
  const NewtonStep step = newton_step(link, s.final_struts, s.final_kinks, s.multipliers, gradient, no);
  ASSERT_TRUE(step.ok);
  EXPECT_GT(step.loaded, 10);
  EXPECT_LT(step.direction.cwiseAbs().maxCoeff(), 1e-2);
  EXPECT_GE(step.multipliers.minCoeff(), 0.0);
  // Every listed constraint stays at or above its target to first order: c − target + ∇cᵀd ≥ 0
  // up to rounding (c − target is up to the active tolerance here)...
  const Eigen::SparseMatrix<double> a = rigidity_matrix(link, s.final_struts, s.final_kinks);
  Eigen::VectorXd after = -(a.transpose() * step.direction);  // ∇cᵀd
  for (size_t k = 0; k < s.final_struts.size(); ++k) after[static_cast<Eigen::Index>(k)] += s.final_struts[k].distance / 2 - 1;
  for (size_t k = 0; k < s.final_kinks.size(); ++k)
    after[static_cast<Eigen::Index>(s.final_struts.size() + k)] += s.final_kinks[k].minrad - tau;
  EXPECT_GT(after.minCoeff(), -1e-9);
  // Some constraint with slack uses it (the equality step holds them where they are).
  EXPECT_LT((-(a.transpose() * step.direction)).minCoeff(), -1e-6);
  // ...the step shortens the curve, and the QP's multipliers balance the length gradient (up to
  // the step's curvature term ∇²L d) with the total compression of the NNLS ones.
  EXPECT_LT(gradient.dot(step.direction), 0.0);
  EXPECT_LT((gradient + a * step.multipliers).norm() / gradient.norm(), 0.05);  // a random load gives ~1
  EXPECT_NEAR(step.multipliers.sum(), s.multipliers.sum(), 0.05 * s.multipliers.sum());
}

TEST(Newton, MethodNewtonWithInequalitiesConvergesToTheSameCriticalPoint) {
  auto run = [](double ratio) {
    geom::Link link = catalog::builtin_curve("trefoil:60");
    TightenOptions o;
    o.method = Method::newton;
    o.newton_inequality_ratio = ratio;
    o.stop_residual = 3e-4;
    o.max_steps = 20000;
    return tighten(link, o);
  };
  const TightenSummary equalities = run(1e9), inequalities = run(0);
  EXPECT_EQ(inequalities.termination, Termination::converged);
  EXPECT_GT(inequalities.newton_steps, 0);
  EXPECT_LE(inequalities.residual, 3e-4);
  EXPECT_NEAR(inequalities.ropelength, equalities.ropelength, 2e-3 * equalities.ropelength);
}

TEST(Newton, MethodNewtonConvergesInFewerStepsThanTheGradientMethod) {
  auto run = [](Method method) {
    geom::Link link = catalog::builtin_curve("trefoil:60");
    TightenOptions o;
    o.method = method;
    o.stop_residual = 3e-4;
    o.max_steps = 20000;
    return tighten(link, o);
  };
  const TightenSummary g = run(Method::gradient), n = run(Method::newton);
  EXPECT_EQ(n.termination, Termination::converged);
  EXPECT_GT(n.newton_steps, 0);
  EXPECT_EQ(g.newton_steps, 0);
  EXPECT_LE(n.residual, 3e-4);
  EXPECT_LT(n.steps, g.steps);
  EXPECT_NEAR(n.ropelength, g.ropelength, 2e-3 * g.ropelength);  // the same critical point
}

}  // namespace
}  // namespace taut::tighten
