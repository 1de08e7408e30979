#include "taut/fem/global_curvature.hpp"

#include <gtest/gtest.h>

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

}  // namespace
}  // namespace taut::fem
