#include "taut/fem/global_curvature.hpp"

#include <gtest/gtest.h>

#include <algorithm>
#include <cmath>

#include "taut/fem/bending.hpp"
#include "taut/thickness/rho_g.hpp"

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

TEST(GlobalCurvature, GridSearchEqualsTheFullSearch) {
  // A knotted curve with strands at many distances, off the origin, against the minimum over all
  // other nodes taken directly.
  const P2Curve c = interpolate([](double t) {
    const double u = 2 * M_PI * t;
    return Vec3(3 + std::sin(u) + 2 * std::sin(2 * u), -5 + std::cos(u) - 2 * std::cos(2 * u), 0.7 - std::sin(3 * u));
  }, 300, true);
  const Eigen::VectorXd rho = global_radius_of_curvature(c);
  const std::vector<Vec3> tau = node_tangents(c);
  const Eigen::VectorXd kappa = weak_curvature(c);
  int compared = 0;
  for (int i = 0; i < c.node_count(); i += 7) {
    double best = 1 / kappa.segment<3>(3 * i).norm();
    for (int j = 0; j < c.node_count(); ++j)
      if (j != i) best = std::min(best, thickness::point_tangent_radius(c.node(i) - c.node(j), tau[j]));
    EXPECT_DOUBLE_EQ(rho[i], best) << i;
    ++compared;
  }
  EXPECT_EQ(compared, (c.node_count() + 6) / 7);
}

}  // namespace
}  // namespace taut::fem
