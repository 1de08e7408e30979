#include "taut/fem/bending.hpp"

#include <gtest/gtest.h>

#include <algorithm>
#include <cmath>

#include "support/sparse_identical.hpp"

namespace taut::fem {
namespace {

Vec3 ellipse_knot(double t) {
  const double u = 2 * M_PI * t;
  return Vec3(1.5 * std::cos(u), std::sin(u), 0.4 * std::sin(2 * u));
}

// A smooth perturbation field, evaluated at the nodes.
Eigen::VectorXd smooth_field(const P2Curve& c) {
  Eigen::VectorXd v(c.x.size());
  for (int i = 0; i < c.node_count(); ++i) {
    const Vec3 p = c.node(i);
    v.segment<3>(3 * i) = Vec3(std::sin(p.y() + 0.3), 0.5 * p.x() * p.z(), std::cos(p.x()) - 0.2 * p.y());
  }
  return v;
}

// Relative error of the sensitivity (42) against a central difference of the discrete J_b.
double sensitivity_error(const P2Curve& c) {
  const Eigen::VectorXd v = smooth_field(c);
  const Eigen::VectorXd kappa = weak_curvature(c);
  const double analytic = v.dot(bending_operator(c) * kappa);
  const double h = 1e-6;
  P2Curve a = c, b = c;
  a.x += h * v;
  b.x -= h * v;
  const double numeric = (bending_energy(a) - bending_energy(b)) / (2 * h);
  return std::abs(analytic - numeric) / std::abs(numeric);
}

TEST(Bending, CircleCurvatureAndEnergy) {
  const double r = 1.7;
  const P2Curve c = interpolate([r](double t) { return Vec3(r * std::cos(2 * M_PI * t), r * std::sin(2 * M_PI * t), 0); }, 40, true);
  const Eigen::VectorXd k = weak_curvature(c);
  for (int i = 0; i < c.node_count(); ++i) EXPECT_NEAR((k.segment<3>(3 * i) - c.node(i) / (r * r)).norm(), 0, 2e-3);  // O(h²) at the nodes
  EXPECT_NEAR(bending_energy(c), M_PI / r, 1e-5);
}

TEST(Bending, StraightLineHasNoBending) {
  const P2Curve c = interpolate([](double t) { return Vec3(t, 2 * t, -t); }, 10, false);
  EXPECT_NEAR(weak_curvature(c).norm(), 0, 1e-12);
  EXPECT_NEAR(bending_energy(c), 0, 1e-20);
}

TEST(Bending, RadialScalingOfACircle) {
  // δJ_b(X) for V = X on a circle is -π/R (J_b = π/R and the circle scales).
  const double r = 0.8;
  const P2Curve c = interpolate([r](double t) { return Vec3(r * std::cos(2 * M_PI * t), r * std::sin(2 * M_PI * t), 0); }, 40, true);
  EXPECT_NEAR(c.x.dot(bending_operator(c) * weak_curvature(c)), -M_PI / r, 1e-4);
}

TEST(Bending, SensitivityMatchesFiniteDifferencesOnCurvedMeshes) {
  // (42) is the shape derivative of the continuous energy; on the P2 mesh it approaches the
  // derivative of the discrete J_b as the mesh is refined.
  const double coarse = sensitivity_error(interpolate(ellipse_knot, 25, true));
  const double fine = sensitivity_error(interpolate(ellipse_knot, 100, true));
  EXPECT_LT(fine, 2e-3);
  EXPECT_LT(fine, coarse / 4);
  const auto open_arc = [](double t) { return Vec3(std::cos(3 * t), std::sin(3 * t), 0.3 * t * t); };
  const double open_coarse = sensitivity_error(interpolate(open_arc, 25, false));
  const double open_fine = sensitivity_error(interpolate(open_arc, 100, false));
  RecordProperty("closed_error", std::to_string(fine));
  EXPECT_LT(open_fine, 2e-2);
  EXPECT_LT(open_fine, open_coarse);
}

// Largest entry-wise difference between bending_gradient and central differences of J_b, over
// the largest entry of the gradient; `compared` counts the entries checked.
double gradient_error(const P2Curve& c, int& compared) {
  const Eigen::VectorXd g = bending_gradient(c, weak_curvature(c));
  const double h = 1e-6;
  double worst = 0;
  for (int i = 0; i < c.x.size(); ++i) {
    P2Curve a = c, b = c;
    a.x[i] += h;
    b.x[i] -= h;
    worst = std::max(worst, std::abs(g[i] - (bending_energy(a) - bending_energy(b)) / (2 * h)));
    ++compared;
  }
  return worst / g.lpNorm<Eigen::Infinity>();
}

TEST(Bending, ExactGradientMatchesFiniteDifferencesNodeByNode) {
  int compared = 0;
  EXPECT_LT(gradient_error(interpolate(ellipse_knot, 12, true), compared), 1e-7);
  const auto open_arc = [](double t) { return Vec3(std::cos(3 * t) + 0.2 * t, std::sin(5 * t), 0.3 * t * t); };
  EXPECT_LT(gradient_error(interpolate(open_arc, 11, false), compared), 1e-7);
  EXPECT_EQ(compared, 3 * 24 + 3 * 23);
}

TEST(Bending, ExactGradientDiffersFromTheSensitivityOnACoarseMesh) {
  // Why the SQP forcing uses it: (42) on the nodes is off by a visible fraction.
  const P2Curve c = interpolate(ellipse_knot, 12, true);
  const Eigen::VectorXd kappa = weak_curvature(c);
  const Eigen::VectorXd exact = bending_gradient(c, kappa);
  EXPECT_GT((exact - bending_operator(c) * kappa).norm(), 1e-3 * exact.norm());
}

TEST(Bending, TheOperatorAssemblerGivesTheOperatorBitForBit) {
  // Two iterations of a run (same pattern, moved nodes), then another mesh (an open curve).
  P2Curve closed = interpolate([](double t) {
    return Vec3(std::cos(2 * M_PI * t), std::sin(4 * M_PI * t), 0.3 * std::sin(6 * M_PI * t));
  }, 30, true);
  const P2Curve open = interpolate([](double t) { return Vec3(t, t * t, std::sin(3 * t)); }, 12, false);
  BendingOperatorAssembler assembler;
  int compared = 0;
  for (int step = 0; step < 2; ++step) {
    test::expect_identical(assembler.assemble(closed), bending_operator(closed));
    ++compared;
    for (int i = 0; i < closed.x.size(); ++i) closed.x[i] += 1e-3 * std::sin(1.7 * i);
  }
  test::expect_identical(assembler.assemble(open), bending_operator(open));
  test::expect_identical(assembler.assemble(closed), bending_operator(closed));
  EXPECT_EQ(compared, 2);
}

}  // namespace
}  // namespace taut::fem
