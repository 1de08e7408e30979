#include "taut/fem/p2_curve.hpp"

#include <gtest/gtest.h>

#include <algorithm>

#include <cmath>
#include <vector>

#include "taut/geom/segment_distance.hpp"
#include "taut/topology/isotopy.hpp"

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
// The bound on the curve's distance from its sample polygon holds and is nearly attained: every
// arc of a circle of 6 elements, sampled densely, against the polygon through 4 samples per element.
TEST(P2Curve, ChordDeviationBoundHoldsAndIsTight) {
  const P2Curve c = interpolate([](double t) { return Vec3(std::cos(t), std::sin(t), 0.3 * std::sin(2 * t)); }, 6, true);
  for (const int per : {1, 2, 4}) {
    const double bound = chord_deviation_bound(c, per);
    const geom::Component poly = sample(c, per);
    double worst = 0, worst_offset = 0;
    int compared = 0;
    for (int e = 0; e < c.element_count(); ++e)
      for (int k = 0; k < per; ++k) {
        const Vec3 a = poly.vertex(e * per + k), b = poly.vertex((e * per + k + 1) % poly.vertex_count());
        for (int j = 0; j <= 50; ++j) {
          const Vec3 x = element_position(c, e, (k + j / 50.0) / per);
          worst = std::max(worst, geom::closest_point(x, a, b).distance);
          worst_offset = std::max(worst_offset, (x - (a + (b - a) * (j / 50.0))).norm());
          ++compared;
        }
      }
    ASSERT_GT(compared, 0);
    EXPECT_LE(worst, bound * (1 + 1e-12)) << per;  // what the certificate needs: the distance to the chord
    // The bound is the offset from the chord at the same parameter, attained at the worst midpoint.
    EXPECT_LE(worst_offset, bound * (1 + 1e-12)) << per;
    EXPECT_GE(worst_offset, bound * (1 - 1e-9)) << per;
  }
}

// Two elements bulge towards each other until their arcs cross, while the polygon through their
// end and middle samples stays apart: the polygon's certificate passes, the curve's (the margin
// of twice the chord deviation) refuses.
TEST(P2Curve, TheCurvesCertificateSeesArcsThePolygonMisses) {
  P2Curve c;
  c.closed = true;
  // A long thin loop: element 0 runs along y = 0 from x = 0 to 4, element 2 back along y = 0.2;
  // the middle nodes pull each arc 0.3 towards the other (so the arcs cross), the ends are joined
  // by elements 1 and 3.
  const std::vector<Vec3> nodes = {{0, 0, 0},   {2, 0.3, 0},   {4, 0, 0},   {4.5, 0.1, 0},
                                   {4, 0.2, 0}, {2, -0.1, 0},  {0, 0.2, 0}, {-0.5, 0.1, 0}};
  c.x.resize(3 * static_cast<long>(nodes.size()));
  for (size_t i = 0; i < nodes.size(); ++i) c.x.segment<3>(3 * static_cast<long>(i)) = nodes[i];
  // The arcs at x = 2: element 0 at y = 0.3, element 2 at y = -0.1 (they have crossed).
  EXPECT_GT(element_position(c, 0, 0.5).y(), element_position(c, 2, 0.5).y());
  geom::Link poly;
  poly.components.push_back(sample(c, 1));  // the chords 0-4 and 4-0 along y = 0 and 0.2
  const auto plain = topology::certify_isotopy(poly, poly);
  EXPECT_TRUE(plain.certified);
  topology::IsotopyOptions curve;
  curve.margin = 2 * chord_deviation_bound(c, 1);
  EXPECT_GT(curve.margin, plain.clearance);
  EXPECT_FALSE(topology::certify_isotopy(poly, poly, curve).certified);
}

}  // namespace taut::fem
