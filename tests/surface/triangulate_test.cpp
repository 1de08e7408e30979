#include "taut/surface/triangulate.hpp"

#include <gtest/gtest.h>

#include <cmath>

#include "../support/mesh_checks.hpp"

namespace taut::surface {
namespace {

TEST(Triangulate, SphereIsClosedOutwardAndHoldsItsVolume) {
  const Sphere sphere(Vec3(0.1, -0.2, 0.3), 1.3);
  const Box box{Vec3(-1.5, -1.7, -1.3), Vec3(1.7, 1.3, 1.9)};
  const geom::TriangleMesh m = triangulate(sphere, box, {.cells = 40});
  ASSERT_GT(m.triangles.size(), 1000u);
  EXPECT_GT(taut::testing::check_closed_manifold(m), 1000);
  for (const Vec3& v : m.vertices) EXPECT_NEAR((v - Vec3(0.1, -0.2, 0.3)).norm(), 1.3, 0.01);
  // Outward normals: positive volume, close to 4/3 pi r^3 (the inscribed mesh is a little smaller).
  const double exact = 4.0 / 3.0 * M_PI * std::pow(1.3, 3);
  EXPECT_NEAR(geom::enclosed_volume(m) / exact, 1.0, 0.02);
}

TEST(Triangulate, GrowsABoxThatCutsTheSurface) {
  const Torus torus(1.0, 0.3);
  // A box around one side of the torus: grown until the whole torus is inside.
  const geom::TriangleMesh m =
      triangulate(torus, {Vec3(0.2, -0.5, -0.4), Vec3(1.4, 0.5, 0.4)}, {.cells = 48});
  EXPECT_GT(taut::testing::check_closed_manifold(m), 1000);
  const double exact = 2 * M_PI * M_PI * 1.0 * 0.3 * 0.3;
  EXPECT_NEAR(geom::enclosed_volume(m) / exact, 1.0, 0.05);
}

TEST(Triangulate, LevelSetSurfaceOfTheRoundedCube) {
  const auto cube = rounded_cube();
  const geom::TriangleMesh m =
      triangulate(*cube, {Vec3::Constant(-1), Vec3::Constant(1)}, {.cells = 40});
  EXPECT_GT(taut::testing::check_closed_manifold(m), 1000);
  for (const Vec3& v : m.vertices) EXPECT_NEAR(v.lpNorm<8>(), 0.8, 0.01);
  // The volume of the superball |x|^p + |y|^p + |z|^p <= a^p is (2 a Gamma(1 + 1/p))^3 / Gamma(1 + 3/p).
  const double exact = std::pow(2 * 0.8 * std::tgamma(1.125), 3) / std::tgamma(1.375);
  EXPECT_NEAR(geom::enclosed_volume(m) / exact, 1.0, 0.02);
}

TEST(Triangulate, PiecesNearKeepsOnlyWhatTouchesThePoints) {
  // Two spheres as one level set: min of the two distances.
  const LevelSetSurface two(
      "two spheres", [](const Vec3& x) { return std::min((x - Vec3(-2, 0, 0)).norm(), (x - Vec3(2, 0, 0)).norm()) - 1; },
      [](const Vec3& x) {
        const Vec3 a = x - Vec3(-2, 0, 0), b = x - Vec3(2, 0, 0);
        return Vec3(a.norm() < b.norm() ? a.normalized() : b.normalized());
      });
  const geom::TriangleMesh both = triangulate(two, {Vec3(-3.5, -1.5, -1.5), Vec3(3.5, 1.5, 1.5)}, {.cells = 40});
  const geom::TriangleMesh left = pieces_near(both, {Vec3(-2, 0, 1.05)}, 0.2);
  ASSERT_GT(left.triangles.size(), 100u);
  EXPECT_NEAR(static_cast<double>(left.triangles.size()) / static_cast<double>(both.triangles.size()), 0.5, 0.05);
  EXPECT_GT(taut::testing::check_closed_manifold(left), 100);
  EXPECT_LT(bounding_box(left).hi.x(), -0.9);
  EXPECT_TRUE(pieces_near(both, {Vec3(0, 0, 0)}, 0.2).triangles.empty());
}

TEST(Triangulate, RejectsBadOptions) {
  const Sphere sphere(Vec3::Zero(), 1);
  EXPECT_THROW(triangulate(sphere, {}, {.cells = 1}), std::invalid_argument);
  EXPECT_THROW(triangulate(sphere, {Vec3::Zero(), Vec3::Zero()}), std::invalid_argument);
}

}  // namespace
}  // namespace taut::surface
