#include "taut/thickness/rho_g.hpp"

#include <gtest/gtest.h>

#include <random>

#include "support/random_curves.hpp"
#include "taut/catalog/builtin.hpp"
#include "taut/thickness/minrad.hpp"

namespace taut::thickness {
namespace {

TEST(RhoG, PointTangentRadiusOfACircle) {
  // Chord from (1,0,0) to (0,1,0) of the unit circle with the circle's tangent at (0,1,0).
  EXPECT_NEAR(point_tangent_radius(Vec3(1, -1, 0), Vec3(-1, 0, 0)), 1.0, 1e-15);
  EXPECT_TRUE(std::isinf(point_tangent_radius(Vec3(1, 0, 0), Vec3(1, 0, 0))));
}

TEST(RhoG, RegularPolygonIsItsMinRad) {
  geom::Link link;
  link.components.push_back(geom::regular_polygon(50));
  const auto rho = global_radius_of_curvature(link);
  const double minrad = vertex_minrads(link)[0][0].value();
  for (const double v : rho[0]) EXPECT_NEAR(v, minrad, 1e-12);
}

TEST(RhoG, TreeAndBruteForceAgree) {
  std::mt19937 rng(8);
  int compared = 0;
  for (int trial = 0; trial < 300; ++trial) {
    const geom::Link link = test::random_link(rng, 1 + trial % 3, trial % 4 == 0);
    const auto fast = global_radius_of_curvature(link);
    const auto slow = global_radius_of_curvature_brute_force(link);
    for (size_t k = 0; k < slow.size(); ++k)
      for (size_t i = 0; i < slow[k].size(); ++i) {
        EXPECT_EQ(fast[k][i], slow[k][i]) << "trial " << trial;
        ++compared;
      }
    double brute_min = 1e300;
    for (const auto& comp : slow)
      for (const double v : comp) brute_min = std::min(brute_min, v);
    EXPECT_EQ(min_global_radius_of_curvature(link), brute_min) << "trial " << trial;
  }
  const auto t = catalog::parametric_trefoil(200);
  double brute_min = 1e300;
  for (const auto& comp : global_radius_of_curvature_brute_force(t))
    for (const double v : comp) brute_min = std::min(brute_min, v);
  EXPECT_EQ(min_global_radius_of_curvature(t), brute_min);
  EXPECT_EQ(global_radius_of_curvature(t), global_radius_of_curvature_brute_force(t));
  EXPECT_GT(compared, 1000);
}

}  // namespace
}  // namespace taut::thickness
