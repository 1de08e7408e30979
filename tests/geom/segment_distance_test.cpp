#include "taut/geom/segment_distance.hpp"

#include <gtest/gtest.h>

#include <random>

#include "support/finite_difference.hpp"

namespace taut::geom {
namespace {

// Dense sampling of the parameter square: an upper bound close to the true minimum.
double sampled_min(const Vec3& p0, const Vec3& p1, const Vec3& q0, const Vec3& q1) {
  double best = 1e300;
  const int n = 400;
  for (int i = 0; i <= n; ++i)
    for (int j = 0; j <= n; ++j) {
      const double s = double(i) / n, t = double(j) / n;
      best = std::min(best, ((p0 + s * (p1 - p0)) - (q0 + t * (q1 - q0))).norm());
    }
  return best;
}

TEST(SegmentDistance, SkewPerpendicularSegments) {
  const auto r = closest_points(Vec3(-1, 0, 0), Vec3(1, 0, 0), Vec3(0, -1, 2), Vec3(0, 1, 2));
  EXPECT_NEAR(r.distance, 2.0, 1e-15);
  EXPECT_NEAR(r.s, 0.5, 1e-15);
  EXPECT_NEAR(r.t, 0.5, 1e-15);
  EXPECT_FALSE(r.parallel);
}

TEST(SegmentDistance, ParallelOverlappingAndDisjoint) {
  auto r = closest_points(Vec3(0, 0, 0), Vec3(2, 0, 0), Vec3(1, 1, 0), Vec3(3, 1, 0));
  EXPECT_TRUE(r.parallel);
  EXPECT_NEAR(r.distance, 1.0, 1e-15);
  r = closest_points(Vec3(0, 0, 0), Vec3(1, 0, 0), Vec3(3, 1, 0), Vec3(2, 1, 0));
  EXPECT_NEAR(r.distance, std::sqrt(2.0), 1e-15);
  EXPECT_NEAR(r.s, 1.0, 0);
  EXPECT_NEAR(r.t, 1.0, 0);
}

TEST(SegmentDistance, DegenerateAndIntersecting) {
  auto r = closest_points(Vec3(0, 0, 0), Vec3(0, 0, 0), Vec3(-1, 1, 0), Vec3(1, 1, 0));
  EXPECT_NEAR(r.distance, 1.0, 1e-15);
  r = closest_points(Vec3(0, 0, 0), Vec3(0, 0, 0), Vec3(2, 0, 0), Vec3(2, 0, 0));
  EXPECT_NEAR(r.distance, 2.0, 1e-15);
  r = closest_points(Vec3(-1, 0, 0), Vec3(1, 0, 0), Vec3(0, -1, 0), Vec3(0, 1, 0));
  EXPECT_EQ(r.distance, 0.0);
}

TEST(SegmentDistance, MatchesDenseSamplingOnRandomSegments) {
  std::mt19937 rng(7);
  std::uniform_real_distribution<double> u(-1, 1);
  int compared = 0;
  for (int k = 0; k < 200; ++k) {
    const Vec3 p0(u(rng), u(rng), u(rng)), p1(u(rng), u(rng), u(rng));
    Vec3 q0(u(rng), u(rng), u(rng)), q1(u(rng), u(rng), u(rng));
    if (k % 4 == 0) q1 = q0 + (p1 - p0) * (1 + 1e-9 * u(rng));  // nearly parallel
    const auto r = closest_points(p0, p1, q0, q1);
    const double sampled = sampled_min(p0, p1, q0, q1);
    EXPECT_LE(r.distance, sampled + 1e-12);
    EXPECT_GE(r.distance, sampled - 1e-2);  // sampling resolution
    EXPECT_NEAR(r.distance, (r.p - r.q).norm(), 1e-14);
    ++compared;
  }
  EXPECT_EQ(compared, 200);
}

TEST(SegmentDistance, GradientMatchesFiniteDifferences) {
  std::mt19937 rng(11);
  std::uniform_real_distribution<double> u(-1, 1);
  int compared = 0;
  for (int k = 0; k < 50; ++k) {
    Eigen::VectorXd x(12);
    for (int i = 0; i < 12; ++i) x[i] = u(rng);
    auto f = [](const Eigen::VectorXd& y) {
      return closest_points(y.segment<3>(0), y.segment<3>(3), y.segment<3>(6), y.segment<3>(9))
          .distance;
    };
    const auto r =
        closest_points(x.segment<3>(0), x.segment<3>(3), x.segment<3>(6), x.segment<3>(9));
    const auto fd = test::check_gradient(f, x, distance_gradient(r));
    EXPECT_LT(fd.max_error, 1e-6);
    compared += fd.compared;
  }
  EXPECT_EQ(compared, 50 * 12);
}

TEST(PointSegmentDistance, ValueAndGradient) {
  const auto ps = closest_point(Vec3(0.5, 2, 0), Vec3(0, 0, 0), Vec3(1, 0, 0));
  EXPECT_NEAR(ps.distance, 2.0, 1e-15);
  EXPECT_NEAR(ps.t, 0.5, 1e-15);
  EXPECT_NEAR(closest_point(Vec3(3, 0, 4), Vec3(0, 0, 0), Vec3(0, 0, 0)).distance, 5.0, 1e-15);
  std::mt19937 rng(3);
  std::uniform_real_distribution<double> u(-1, 1);
  int compared = 0;
  for (int k = 0; k < 50; ++k) {
    Eigen::VectorXd x(9);
    for (int i = 0; i < 9; ++i) x[i] = u(rng);
    auto f = [](const Eigen::VectorXd& y) {
      return closest_point(y.segment<3>(0), y.segment<3>(3), y.segment<3>(6)).distance;
    };
    const auto r = closest_point(x.segment<3>(0), x.segment<3>(3), x.segment<3>(6));
    const auto fd = test::check_gradient(f, x, distance_gradient(Vec3(x.segment<3>(0)), r));
    EXPECT_LT(fd.max_error, 1e-6);
    compared += fd.compared;
  }
  EXPECT_EQ(compared, 50 * 9);
}

}  // namespace
}  // namespace taut::geom
