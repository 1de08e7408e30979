#include "taut/surface/surface.hpp"

#include <gtest/gtest.h>

#include <random>

namespace taut::surface {
namespace {

std::vector<Vec3> random_points(int n, double half_width, unsigned seed) {
  std::mt19937 rng(seed);
  std::uniform_real_distribution<double> u(-half_width, half_width);
  std::vector<Vec3> p;
  for (int i = 0; i < n; ++i) p.emplace_back(u(rng), u(rng), u(rng));
  return p;
}

// φ's gradient agrees with central differences of φ; returns how many points were compared.
int check_gradient(const Surface& s, const std::vector<Vec3>& points, double tol) {
  int compared = 0;
  for (const Vec3& x : points) {
    const DistanceSample d = s.distance(x);
    Vec3 fd;
    for (int c = 0; c < 3; ++c) {
      Vec3 a = x, b = x;
      a[c] += 1e-6;
      b[c] -= 1e-6;
      fd[c] = (s.value(a) - s.value(b)) / 2e-6;
    }
    EXPECT_NEAR((fd - d.gradient).norm(), 0, tol) << s.name() << " at " << x.transpose();
    ++compared;
  }
  return compared;
}

TEST(Surface, SphereIsTheExactSignedDistance) {
  const Sphere s(Vec3(0.1, 0, -0.2), 1.3);
  EXPECT_NEAR(s.value(Vec3(2.1, 0, -0.2)), 0.7, 1e-15);
  EXPECT_NEAR(s.value(Vec3(0.1, 0, -0.2 + 0.3)), -1.0, 1e-15);
  EXPECT_NEAR((s.project(Vec3(0.1, 5, -0.2)) - Vec3(0.1, 1.3, -0.2)).norm(), 0, 1e-15);
  EXPECT_EQ(check_gradient(s, random_points(50, 3, 1), 1e-7), 50);
  EXPECT_NEAR(s.gradient(Vec3(1, 2, 3)).norm(), 1, 1e-15);
}

TEST(Surface, TorusIsTheExactSignedDistance) {
  const Torus t(2.0, 0.5);
  EXPECT_NEAR(t.value(Vec3(3, 0, 0)), 0.5, 1e-15);
  EXPECT_NEAR(t.value(Vec3(0, 2, 0.25)), -0.25, 1e-15);
  EXPECT_NEAR(t.value(Vec3(0, 0, 0)), 1.5, 1e-15);
  EXPECT_NEAR((t.project(Vec3(0, -2, 1)) - Vec3(0, -2, 0.5)).norm(), 0, 1e-15);
  EXPECT_EQ(check_gradient(t, random_points(50, 3, 2), 1e-7), 50);
}

TEST(Surface, ExpressionSphereMatchesTheSphere) {
  const auto e = make_surface("expr:x^2+y^2+z^2-1.69");
  const Sphere s(Vec3::Zero(), 1.3);
  int compared = 0;
  for (const Vec3& x : random_points(100, 2.5, 3)) {
    if (x.norm() < 0.2) continue;
    // φ = F / |∇F| = (r² − R²) / (2r) for F = r² − R².
    const double r = x.norm();
    EXPECT_NEAR(e->value(x), (r * r - 1.69) / (2 * r), 1e-8) << x.transpose();
    EXPECT_NEAR((e->project(x) - s.project(x)).norm(), 0, 1e-9);
    ++compared;
  }
  EXPECT_GT(compared, 90);
}

// For the level-set surfaces: the projection lies on F = 0, x − p is normal there, and no point
// of a fine sampling of the surface is nearer than |φ|.
void check_level_set(const Surface& s, double box, unsigned seed) {
  const auto* ls = dynamic_cast<const LevelSetSurface*>(&s);
  ASSERT_NE(ls, nullptr);
  std::vector<Vec3> samples;
  for (const Vec3& x : random_points(40000, box, seed)) {
    const Vec3 p = s.project(x);
    if (std::abs(ls->level_set(p)) < 1e-10) samples.push_back(p);
  }
  ASSERT_GT(samples.size(), 20000u);
  int compared = 0, local_minima = 0;
  // Points within 0.2 of Γ (where the constraint lives): surface samples moved along the normal.
  std::mt19937 rng(seed + 1);
  std::uniform_real_distribution<double> offset(-0.2, 0.2);
  for (int k = 0; k < 200; ++k) {
    const Vec3& base = samples[(k * 7919) % samples.size()];
    const Vec3 x = base + offset(rng) * ls->gradient(base);
    const DistanceSample d = s.distance(x);
    const Vec3 p = s.project(x);
    const double distance = (x - p).norm();
    EXPECT_NEAR(ls->level_set(p), 0, 1e-10) << x.transpose();
    // x − p is normal to Γ at p.
    const Vec3 n = ls->gradient(p);
    EXPECT_LT(((x - p) - (x - p).dot(n) * n).norm(), 1e-7);
    // φ is the distance to first order, with the sign of F.
    EXPECT_NEAR(std::abs(d.value), distance, 12 * distance * distance + 1e-12) << s.name() << " at " << x.transpose();
    if (distance > 1e-6) {
      EXPECT_EQ(d.value > 0, ls->level_set(x) > 0);
    }
    double nearest = 1e300;
    for (const Vec3& q : samples) nearest = std::min(nearest, (x - q).norm());
    // The closest point is found by local search: rarely (inside sharply curved parts) a nearby
    // local minimum of the distance wins; count those, and bound how much they miss by.
    if (nearest < distance - 1e-9) ++local_minima;
    EXPECT_GE(nearest, distance - 2e-3) << s.name() << " at " << x.transpose();
    EXPECT_LT(nearest, distance + 0.08) << s.name() << " at " << x.transpose();
    ++compared;
  }
  EXPECT_EQ(compared, 200);
  EXPECT_LE(local_minima, 2);
  std::vector<Vec3> near;
  for (int k = 0; k < 40; ++k) {
    const Vec3& base = samples[(k * 104729) % samples.size()];
    near.push_back(base + offset(rng) * ls->gradient(base));
    // On Γ, φ vanishes and its gradient is the unit normal.
    EXPECT_NEAR(s.value(base), 0, 1e-10);
    EXPECT_NEAR(s.gradient(base).norm(), 1, 1e-6);
  }
  EXPECT_EQ(check_gradient(s, near, 1e-5), 40);
}

TEST(Surface, RoundedCube) { check_level_set(*rounded_cube(), 1.3, 10); }
TEST(Surface, Equipotential) { check_level_set(*equipotential(), 2.5, 20); }
TEST(Surface, Genus2) { check_level_set(*genus2(), 1.8, 30); }

TEST(Surface, SpecsAndErrors) {
  EXPECT_NEAR(make_surface("sphere:2")->value(Vec3(3, 0, 0)), 1, 1e-15);
  EXPECT_NEAR(make_surface("sphere:1,0,0,5")->value(Vec3(0, 0, 5)), -1, 1e-15);
  EXPECT_NEAR(make_surface("torus:3,1")->value(Vec3(3, 0, 0)), -1, 1e-15);
  EXPECT_EQ(make_surface("genus2")->name(), "genus2");
  for (const char* bad : {"cylinder", "sphere:-1", "sphere:1,2", "torus:1,2", "sphere:abc",
                          "expr:", "expr:x^^2", "expr:q+1", "genus2:3", "sphere:inf"})
    EXPECT_THROW(make_surface(bad), std::invalid_argument) << bad;
}

}  // namespace
}  // namespace taut::surface
