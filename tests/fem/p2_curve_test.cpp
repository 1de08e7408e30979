#include "taut/fem/p2_curve.hpp"

#include <gtest/gtest.h>

#include <cmath>

namespace taut::fem {
namespace {

Vec3 circle(double t) { return Vec3(std::cos(2 * M_PI * t), std::sin(2 * M_PI * t), 0); }

TEST(P2Curve, NodesAndElements) {
  const P2Curve open = interpolate([](double t) { return Vec3(t, 0, 0); }, 5, false);
  EXPECT_EQ(open.node_count(), 11);
  EXPECT_EQ(open.element_count(), 5);
  EXPECT_EQ(open.element_nodes(4), (std::array<int, 3>{8, 9, 10}));
  EXPECT_TRUE(open.is_boundary_node(10));
  const P2Curve closed = interpolate(circle, 5, true);
  EXPECT_EQ(closed.node_count(), 10);
  EXPECT_EQ(closed.element_nodes(4), (std::array<int, 3>{8, 9, 0}));
  EXPECT_FALSE(closed.is_boundary_node(0));
}

TEST(P2Curve, QuadratureIsExactForDegreeSeven) {
  double s = 0;
  for (int q = 0; q < kQuadraturePoints; ++q) s += quadrature_weights()[q] * std::pow(quadrature_points()[q], 7);
  EXPECT_NEAR(s, 1.0 / 8, 1e-15);
}

TEST(P2Curve, CircleLengthConvergesAtFourthOrder) {
  const double e1 = std::abs(element_lengths(interpolate(circle, 20, true)).sum() - 2 * M_PI);
  const double e2 = std::abs(element_lengths(interpolate(circle, 40, true)).sum() - 2 * M_PI);
  EXPECT_LT(e1, 1e-4);
  EXPECT_GT(e1 / e2, 12);  // about 16
}

TEST(P2Curve, RefineKeepsTheCurve) {
  const P2Curve c = interpolate([](double t) { return Vec3(t, t * t, 1 - t); }, 3, false);
  const P2Curve r = refine(c);
  EXPECT_EQ(r.element_count(), 6);
  EXPECT_NEAR(element_lengths(r).sum(), element_lengths(c).sum(), 1e-9);
  // A quadratic is reproduced exactly.
  for (int i = 0; i < r.node_count(); ++i) {
    const double t = i / 12.0;
    EXPECT_NEAR((r.node(i) - Vec3(t, t * t, 1 - t)).norm(), 0, 1e-14);
  }
}

TEST(P2Curve, FromPolygonAndSample) {
  geom::Component square;
  square.closed = true;
  square.vertices.resize(4, 3);
  square.vertices << 0, 0, 0, 1, 0, 0, 1, 1, 0, 0, 1, 0;
  const P2Curve c = from_polygon(square);
  EXPECT_EQ(c.element_count(), 4);
  EXPECT_NEAR(element_lengths(c).sum(), 4, 1e-14);
  const geom::Component s = sample(c, 3);
  EXPECT_EQ(s.vertex_count(), 12);
  EXPECT_TRUE(s.closed);
  EXPECT_NEAR((s.vertex(1) - Vec3(1.0 / 3, 0, 0)).norm(), 0, 1e-14);
}

}  // namespace
}  // namespace taut::fem

namespace taut::fem {
namespace {

TEST(P2Curve, FromSplineSamplesTheCurveAtEqualArcLength) {
  const geom::Component polygon = geom::regular_polygon(64, 1.5);
  const P2Curve c = from_spline(polygon, 20);
  EXPECT_TRUE(c.closed);
  EXPECT_EQ(c.element_count(), 20);
  for (int i = 0; i < c.node_count(); ++i) EXPECT_NEAR(c.node(i).norm(), 1.5, 1e-3);
  const Eigen::VectorXd len = element_lengths(c);
  EXPECT_LT(len.maxCoeff() - len.minCoeff(), 1e-3);
  geom::Component open = polygon;
  open.closed = false;
  const P2Curve o = from_spline(open, 10);
  EXPECT_EQ(o.node_count(), 21);
  EXPECT_NEAR((o.node(0) - polygon.vertex(0)).norm(), 0, 1e-12);
}

}  // namespace
}  // namespace taut::fem
