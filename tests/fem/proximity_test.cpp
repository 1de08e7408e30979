#include "taut/fem/proximity.hpp"

#include <gtest/gtest.h>

#include <cmath>
#include <random>

#include "support/finite_difference.hpp"

namespace taut::fem {
namespace {

// A hairpin: a straight strand along x, a half circle, and a straight strand back at height h.
struct Hairpin {
  double half = 5, h = 0.3;
  double length() const { return 4 * half + M_PI * h / 2; }
  Vec3 operator()(double t) const {
    double s = t * length();
    if (s <= 2 * half) return Vec3(-half + s, 0, 0);
    s -= 2 * half;
    const double arc = M_PI * h / 2;
    if (s <= arc) {
      const double a = s / (h / 2);
      return Vec3(half + (h / 2) * std::sin(a), h / 2 - (h / 2) * std::cos(a), 0);
    }
    s -= arc;
    return Vec3(half - s, h, 0);
  }
};

TEST(Proximity, ContactValueIsTheModifiedPointTangentRadius) {
  // |a| / N² with N² = 1 − (â·τ)²: a at 60 degrees to τ has N² = 3/4.
  const Vec3 tau(1, 0, 0);
  const Vec3 a(0.5, std::sqrt(3.0) / 2, 0);
  EXPECT_NEAR(contact_value(a, tau).radius_sum, 4.0 / 3, 1e-15);
  EXPECT_TRUE(std::isinf(contact_value(Vec3(2, 0, 0), tau).radius_sum));
  const auto r = test::check_gradient([&](const Eigen::VectorXd& v) { return contact_value(v, tau).radius_sum; },
                                      a, contact_value(a, tau).d_a);
  EXPECT_EQ(r.compared, 3);
  EXPECT_LT(r.max_error, 1e-8);
  const Vec3 a2(0.3, -0.2, 0.5);
  const auto rt = test::check_gradient([&](const Eigen::VectorXd& t) { return contact_value(a2, t).radius_sum; },
                                       Vec3(0.6, 0.0, 0.8), contact_value(a2, Vec3(0.6, 0.0, 0.8)).d_tau);
  EXPECT_EQ(rt.compared, 3);
  EXPECT_LT(rt.max_error, 1e-8);
}

TEST(Proximity, ParallelStrandsMatchTheOneDimensionalIntegral) {
  // At the middle of the lower strand only the upper strand is near: with a = (s, -h) and
  // τ = (−1, 0), S_c = (s² + h²)^{3/2} / h² − 2d, so Q_p = ∫ ψ(S_c) ds over the line.
  const Hairpin hp;
  const double d = 0.2;
  const int elements = 1000;
  const P2Curve c = interpolate(hp, elements, false);
  const ProximityResult r = proximity(c, d, false);
  EXPECT_GT(r.active_pairs, 0);
  const int mid = elements / 2 - 40;  // an end node on the lower strand near x = -0.4
  const Vec3 x = c.node(mid);
  ASSERT_NEAR(x.y(), 0, 1e-12);
  double exact = 0;
  const int steps = 200000;
  const double smax = 1.0, ds = 2 * smax / steps;
  for (int k = 0; k < steps; ++k) {
    const double s = -smax + (k + 0.5) * ds;
    const double sc = std::pow(s * s + hp.h * hp.h, 1.5) / (hp.h * hp.h) - 2 * d;
    if (sc < 0) exact += 0.5 * sc * sc * ds;
  }
  EXPECT_GT(exact, 1e-4);
  EXPECT_NEAR(r.node_penalty[mid], exact, 2e-3 * exact);
  // No self-contact anywhere when the strands are 2d apart or more.
  Hairpin wide;
  wide.h = 0.41;
  EXPECT_EQ(proximity(interpolate(wide, 400, false), d, false).energy, 0);
}

P2Curve squashed_loop(unsigned seed) {
  P2Curve c = interpolate([](double t) {
    const double u = 2 * M_PI * t;
    return Vec3(1.5 * std::cos(u), 0.17 * std::sin(u), 0.05 * std::sin(3 * u));
  }, 40, true);
  std::mt19937 rng(seed);
  std::normal_distribution<double> n(0, 0.01);
  for (int i = 0; i < c.x.size(); ++i) c.x[i] += n(rng);
  return c;
}

TEST(Proximity, GradientMatchesFiniteDifferences) {
  const double d = 0.2;
  const P2Curve c = squashed_loop(3);
  Eigen::VectorXd f(c.node_count());
  for (int i = 0; i < f.size(); ++i) f[i] = 1 + 0.5 * std::sin(0.3 * i);
  for (const Eigen::VectorXd* w : std::vector<const Eigen::VectorXd*>{nullptr, &f}) {
    const ProximityResult r = proximity(c, d, true, w);
    ASSERT_GT(r.active_pairs, 100);
    ASSERT_GT(r.energy, 0);
    const auto fd = test::check_gradient([&](const Eigen::VectorXd& x) {
      P2Curve e = c;
      e.x = x;
      return proximity(e, d, false, w).energy;
    }, c.x, r.gradient, 1e-7);
    EXPECT_EQ(fd.compared, c.x.size());
    EXPECT_LT(fd.max_error, 1e-6);
  }
}

TEST(Proximity, OpenCurveGradient) {
  const double d = 0.2;
  Hairpin hp;
  hp.half = 0.6;
  hp.h = 0.25;
  P2Curve c = interpolate(hp, 30, false);
  std::mt19937 rng(5);
  std::normal_distribution<double> n(0, 0.01);
  for (int i = 0; i < c.x.size(); ++i) c.x[i] += n(rng);
  const ProximityResult r = proximity(c, d, true);
  ASSERT_GT(r.active_pairs, 10);
  const auto fd = test::check_gradient([&](const Eigen::VectorXd& x) {
    P2Curve e = c;
    e.x = x;
    return proximity(e, d, false).energy;
  }, c.x, r.gradient, 1e-7);
  EXPECT_EQ(fd.compared, c.x.size());
  EXPECT_LT(fd.max_error, 1e-6);
}

}  // namespace
}  // namespace taut::fem

namespace taut::fem {
namespace {

// Q_p at every node by summing over every quadrature point of every element: no tree, no pruning.
Eigen::VectorXd brute_force_penalty(const P2Curve& c, double d) {
  Eigen::VectorXd q = Eigen::VectorXd::Zero(c.node_count());
  for (int i = 0; i < c.node_count(); ++i)
    for (int e = 0; e < c.element_count(); ++e)
      for (const QuadraturePoint& p : element_quadrature(c, e)) {
        const double s = contact_value(c.node(i) - p.position, p.tangent).radius_sum - 2 * d;
        if (s < 0) q[i] += p.weight * 0.5 * s * s;
      }
  return q;
}

TEST(Proximity, PruningKeepsEveryContact) {
  // A squashed loop (strand contacts), a helix of radius below d (contacts along its own arc,
  // one turn away) and a tight open coil with random noise.
  std::vector<P2Curve> curves = {squashed_loop(11)};
  curves.push_back(interpolate([](double t) {
    return Vec3(0.12 * std::cos(12 * M_PI * t), 0.12 * std::sin(12 * M_PI * t), 0.9 * t);
  }, 180, false));
  P2Curve coil = interpolate([](double t) {
    return Vec3(0.3 * std::cos(6 * M_PI * t), 0.3 * std::sin(6 * M_PI * t), 0.5 * t);
  }, 90, false);
  std::mt19937 rng(2);
  std::normal_distribution<double> n(0, 0.02);
  for (int i = 0; i < coil.x.size(); ++i) coil.x[i] += n(rng);
  curves.push_back(coil);
  int compared = 0;
  for (const P2Curve& c : curves) {
    const Eigen::VectorXd reference = brute_force_penalty(c, 0.2);
    ASSERT_GT(reference.maxCoeff(), 0);
    const ProximityResult r = proximity(c, 0.2, false);
    for (int i = 0; i < c.node_count(); ++i) {
      EXPECT_NEAR(r.node_penalty[i], reference[i], 1e-13 + 1e-12 * reference[i]) << "node " << i;
      ++compared;
    }
  }
  EXPECT_GT(compared, 500);
}

TEST(Proximity, AskingForTheGradientLeavesTheValuesAlone) {
  // The gradient is summed over the contacts the value sweep recorded: the values, the count of
  // contacts and (for both kinds) a non-zero gradient come from the one sweep.
  const P2Curve c = squashed_loop(11);
  Eigen::VectorXd f(c.node_count());
  for (int i = 0; i < f.size(); ++i) f[i] = 1 + 0.5 * std::sin(0.3 * i);
  const ProximityResult plain = proximity(c, 0.2, false, &f);
  ASSERT_GT(plain.active_pairs, 0);
  for (ProximityGradient kind : {ProximityGradient::exact, ProximityGradient::walker}) {
    const ProximityResult r = proximity(c, 0.2, true, &f, kind);
    EXPECT_EQ(r.energy, plain.energy);
    EXPECT_EQ(r.active_pairs, plain.active_pairs);
    EXPECT_EQ(r.node_penalty, plain.node_penalty);
    EXPECT_GT(r.gradient.norm(), 0);
  }
  EXPECT_TRUE(plain.gradient.size() == 0);
}

}  // namespace
}  // namespace taut::fem

namespace taut::fem {
namespace {

TEST(Proximity, WalkersSensitivityIsAboutHalfTheForceBetweenParallelStrands) {
  // (43) keeps the derivative through x only; between two parallel strands the terms through the
  // other strand's points are as large, so the exact force is about twice Walker's.
  Hairpin hp;
  hp.h = 0.3;
  const P2Curve c = interpolate(hp, 800, false);
  const ProximityResult exact = proximity(c, 0.2, true);
  const ProximityResult walker = proximity(c, 0.2, true, nullptr, ProximityGradient::walker);
  const int node = 400 - 60;  // on the lower strand, away from the bend
  ASSERT_NEAR(c.node(node).y(), 0, 1e-12);
  const double fe = exact.gradient[3 * node + 1], fw = walker.gradient[3 * node + 1];
  ASSERT_GT(std::abs(fe), 0);
  EXPECT_NEAR(fw / fe, 0.5, 0.05);
  EXPECT_EQ(exact.energy, walker.energy);
}

}  // namespace
}  // namespace taut::fem
