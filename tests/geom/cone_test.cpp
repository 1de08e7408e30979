#include "taut/geom/cone.hpp"

#include <gtest/gtest.h>

#include <cmath>
#include <random>

namespace taut::geom {
namespace {

TEST(DirectionCone, HoldsEveryDirectionAndIsTightForASymmetricFan) {
  // Four directions at 0.3 rad around z: the axis is z and the half angle 0.3.
  std::vector<Vec3> fan;
  for (int k = 0; k < 4; ++k)
    fan.emplace_back(std::sin(0.3) * std::cos(k * M_PI / 2), std::sin(0.3) * std::sin(k * M_PI / 2), std::cos(0.3));
  const DirectionCone c = bounding_cone(fan);
  EXPECT_TRUE(c.narrow());
  EXPECT_NEAR((c.axis - Vec3::UnitZ()).norm(), 0, 1e-15);
  EXPECT_NEAR(c.half_angle, 0.3, 1e-12);

  std::mt19937 rng(3);
  std::normal_distribution<double> n(0, 1);
  int checked = 0;
  for (int trial = 0; trial < 200; ++trial) {
    std::vector<Vec3> d;
    const Vec3 mean(n(rng), n(rng), n(rng));
    for (int k = 0; k < 1 + trial % 9; ++k) d.push_back(Vec3(mean + 0.3 * Vec3(n(rng), n(rng), n(rng))).normalized());
    const DirectionCone cone = bounding_cone(d);
    for (const Vec3& v : d) {
      EXPECT_LE(std::acos(std::clamp(cone.axis.dot(v), -1.0, 1.0)), cone.half_angle + 1e-15);
      ++checked;
    }
  }
  EXPECT_GT(checked, 800);
}

TEST(DirectionCone, UnboundedForAZeroDirectionOrOpposedOnes) {
  EXPECT_FALSE(bounding_cone({Vec3::UnitX(), Vec3::Zero()}).narrow());
  EXPECT_FALSE(bounding_cone({Vec3::UnitX(), -Vec3::UnitX()}).narrow());
  EXPECT_FALSE(bounding_cone({Vec3::UnitX(), Vec3(NAN, 0, 0)}).narrow());
  EXPECT_FALSE(bounding_cone({Vec3::UnitX(), Vec3::UnitY(), -Vec3::UnitX()}).narrow());  // wider than a half space
}

}  // namespace
}  // namespace taut::geom
