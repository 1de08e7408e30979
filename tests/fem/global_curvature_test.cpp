#include "taut/fem/global_curvature.hpp"

#include <gtest/gtest.h>

#include <random>

#include <cmath>

namespace taut::fem {
namespace {

TEST(GlobalCurvature, CircleHasItsRadiusEverywhere) {
  const double r = 1.4;
  const P2Curve c = interpolate([r](double t) { return Vec3(r * std::cos(2 * M_PI * t), r * std::sin(2 * M_PI * t), 0); }, 60, true);
  const Eigen::VectorXd rho = global_radius_of_curvature(c);
  ASSERT_EQ(rho.size(), c.node_count());
  EXPECT_NEAR(rho.minCoeff(), r, 2e-3 * r);
  EXPECT_NEAR(rho.maxCoeff(), r, 2e-3 * r);
}

TEST(GlobalCurvature, NearbyStrandsGiveHalfTheirDistance) {
  // A long thin loop: straight strands 0.3 apart joined by half circles of radius 0.15. The
  // nodes in the middle of the strands see the other strand at distance 0.3: ρ_G = 0.15 there,
  // which is also the radius of the ends.
  const double h = 0.3, half = 2.0;
  const double len = 4 * half + M_PI * h;
  auto alpha = [=](double t) {
    double s = t * len;
    if (s < 2 * half) return Vec3(-half + s, 0, 0);
    s -= 2 * half;
    if (s < M_PI * h / 2) { const double a = s / (h / 2); return Vec3(half + h / 2 * std::sin(a), h / 2 - h / 2 * std::cos(a), 0); }
    s -= M_PI * h / 2;
    if (s < 2 * half) return Vec3(half - s, h, 0);
    s -= 2 * half;
    const double a = s / (h / 2);
    return Vec3(-half - h / 2 * std::sin(a), h / 2 + h / 2 * std::cos(a), 0);
  };
  const P2Curve c = interpolate(alpha, 200, true);
  const Eigen::VectorXd rho = global_radius_of_curvature(c);
  EXPECT_NEAR(rho[20], h / 2, 1e-3);  // a node on the lower strand
  // Where the strands meet the half circles the curvature jumps, which the P2 curvature of (66)
  // overshoots: the minimum is a little below h / 2 there.
  EXPECT_LE(rho.minCoeff(), h / 2 + 1e-3);
  EXPECT_GT(rho.minCoeff(), 0.7 * h / 2);
}

TEST(GlobalCurvature, TreeSearchEqualsTheQuadraticOne) {
  // Smooth closed and open curves (where the cones cut most of the search) and rough random
  // ones, turned at random: every node's value must be the brute force's, bit for bit.
  std::mt19937 rng(5);
  std::uniform_real_distribution<double> u(-1, 1);
  int nodes = 0;
  for (int trial = 0; trial < 24; ++trial) {
    const int q = 3 + trial % 4;
    const bool closed = trial % 3 != 2, rough = trial % 4 == 3;
    const double a = u(rng), b = u(rng);
    const P2Curve c = interpolate([&](double t) {
      const double s = 2 * M_PI * t;
      const Vec3 x((2 + 0.7 * std::cos(q * s)) * std::cos(2 * s), (2 + 0.7 * std::cos(q * s)) * std::sin(2 * s),
                   0.7 * std::sin(q * s) + a * std::sin(5 * s + b));
      return rough ? Vec3(x + 0.05 * Vec3(std::sin(97 * s), std::cos(89 * s), std::sin(101 * s))) : x;
    }, 60 + 20 * (trial % 5), closed);
    const Eigen::VectorXd fast = global_radius_of_curvature(c);
    const Eigen::VectorXd slow = global_radius_of_curvature_brute_force(c);
    ASSERT_EQ(fast.size(), slow.size());
    for (int i = 0; i < fast.size(); ++i) EXPECT_EQ(fast[i], slow[i]) << "trial " << trial << " node " << i;
    EXPECT_EQ(min_global_radius_of_curvature(c), slow.minCoeff()) << "trial " << trial;
    nodes += static_cast<int>(fast.size());
  }
  EXPECT_GT(nodes, 3000);
}

}  // namespace
}  // namespace taut::fem
