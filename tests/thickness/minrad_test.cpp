#include "taut/thickness/minrad.hpp"

#include <gtest/gtest.h>

#include <cmath>
#include <numbers>
#include <random>

#include "support/finite_difference.hpp"

namespace taut::thickness {
namespace {

TEST(MinRad, RightAngleCornerIsHalfTheShorterEdge) {
  const Vec3 prev(-2, 0, 0), v(0, 0, 0), next(0, 1, 0);
  EXPECT_NEAR(turning_angle(prev, v, next), std::numbers::pi / 2, 1e-15);
  EXPECT_NEAR(minrad_plus(prev, v, next), 0.5, 1e-15);
  EXPECT_NEAR(minrad_minus(prev, v, next), 1.0, 1e-15);
}

TEST(MinRad, StraightIsInfiniteAndFoldIsZero) {
  EXPECT_TRUE(std::isinf(minrad_plus(Vec3(-1, 0, 0), Vec3(0, 0, 0), Vec3(1, 0, 0))));
  EXPECT_EQ(minrad_plus(Vec3(1, 0, 0), Vec3(0, 0, 0), Vec3(2, 0, 0)), 0.0);
}

TEST(MinRad, RegularPolygonMatchesClosedForm) {
  for (const int n : {3, 7, 100, 1000}) {
    const auto c = geom::regular_polygon(n);
    const double edge = 2 * std::sin(std::numbers::pi / n);
    const double expected = edge / (2 * std::tan(std::numbers::pi / n));
    // Vertices stored as doubles carry a relative error of ~2^-53 n^2 / (2 pi^2) in MinRad.
    const double tolerance = std::max(1e-14, 0x1p-53 * n * n / 10);
    EXPECT_NEAR(minrad_plus(c.vertex(n - 1), c.vertex(0), c.vertex(1)) / expected, 1.0, tolerance);
  }
}

TEST(MinRad, GradientsMatchFiniteDifferences) {
  std::mt19937 rng(17);
  std::uniform_real_distribution<double> u(-1, 1);
  int compared = 0;
  for (int k = 0; k < 100; ++k) {
    Eigen::VectorXd x(9);
    for (int i = 0; i < 9; ++i) x[i] = u(rng);
    for (const bool plus : {true, false}) {
      auto f = [plus](const Eigen::VectorXd& y) {
        return plus ? minrad_plus(y.segment<3>(0), y.segment<3>(3), y.segment<3>(6))
                    : minrad_minus(y.segment<3>(0), y.segment<3>(3), y.segment<3>(6));
      };
      const MinRadValue m =
          plus ? minrad_plus_with_gradient(x.segment<3>(0), x.segment<3>(3), x.segment<3>(6))
               : minrad_minus_with_gradient(x.segment<3>(0), x.segment<3>(3), x.segment<3>(6));
      EXPECT_NEAR(m.value, f(x), 1e-14 * std::max(1.0, m.value));
      const auto fd = test::check_gradient(f, x, m.gradient, 1e-7);
      EXPECT_LT(fd.max_error, 1e-5) << "corner " << k << (plus ? " plus" : " minus");
      compared += fd.compared;
    }
  }
  EXPECT_EQ(compared, 100 * 2 * 9);
}

TEST(LengthGradient, MatchesFiniteDifferences) {
  std::mt19937 rng(5);
  std::uniform_real_distribution<double> u(-1, 1);
  for (const bool closed : {true, false}) {
    geom::Component c;
    c.closed = closed;
    c.vertices.resize(9, 3);
    for (int i = 0; i < 9; ++i) c.vertices.row(i) << u(rng), u(rng), u(rng);
    const geom::Vertices g = length_gradient(c);
    Eigen::VectorXd x = Eigen::Map<const Eigen::VectorXd>(c.vertices.data(), 27);
    Eigen::VectorXd gx = Eigen::Map<const Eigen::VectorXd>(g.data(), 27);
    auto f = [&](const Eigen::VectorXd& y) {
      geom::Component d = c;
      d.vertices = Eigen::Map<const geom::Vertices>(y.data(), 9, 3);
      return geom::component_length(d);
    };
    const auto fd = test::check_gradient(f, x, gx);
    EXPECT_EQ(fd.compared, 27);
    EXPECT_LT(fd.max_error, 1e-7);
  }
}

}  // namespace
}  // namespace taut::thickness
