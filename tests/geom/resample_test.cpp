#include "taut/geom/resample.hpp"

#include <gtest/gtest.h>

#include <numbers>

#include "taut/catalog/builtin.hpp"

namespace taut::geom {
namespace {

TEST(Resample, ACircleStaysACircleAtEqualSpacing) {
  const Component c = regular_polygon(40);
  const Component r = resample(c, 97);
  ASSERT_EQ(r.vertex_count(), 97);
  EXPECT_TRUE(r.closed);
  double shortest = 1e9, longest = 0, radius_error = 0;
  for (int e = 0; e < r.edge_count(); ++e) {
    const double len = (r.vertex(r.edge_end(e)) - r.vertex(e)).norm();
    shortest = std::min(shortest, len);
    longest = std::max(longest, len);
    radius_error = std::max(radius_error, std::abs(r.vertex(e).norm() - 1));
  }
  EXPECT_LT(longest / shortest, 1.001);
  EXPECT_LT(radius_error, 1e-5);  // the periodic spline through a 40-gon is nearly the circle
  EXPECT_NEAR(component_length(r), 2 * 97 * std::sin(std::numbers::pi / 97), 1e-4);  // inscribed
}

TEST(Resample, OpenComponentsKeepTheirEnds) {
  Component c;
  c.closed = false;
  c.vertices.resize(5, 3);
  for (int i = 0; i < 5; ++i) c.vertices.row(i) << i, 0.1 * i * i, 0;
  const Component r = resample(c, 11);
  EXPECT_FALSE(r.closed);
  EXPECT_EQ(r.vertices.row(0), c.vertices.row(0));
  EXPECT_TRUE(r.vertices.row(10).isApprox(c.vertices.row(4), 1e-12));
  EXPECT_THROW(resample(c, 1), std::invalid_argument);
}

TEST(Resample, LinkRateAndHausdorffDistance) {
  const Link t = catalog::parametric_trefoil(120);
  const double length = t.length();
  const Link r = resample(t, 30 / length);
  EXPECT_EQ(r.vertex_count(), 30);
  const double moved = hausdorff_distance(t, r);
  EXPECT_GT(moved, 0.0);
  EXPECT_LT(moved, 0.2);  // a 30-gon cuts the corners of the curve a little
  EXPECT_EQ(hausdorff_distance(t, t), 0.0);
  EXPECT_THROW(resample(t, 0.0), std::invalid_argument);
}

}  // namespace
}  // namespace taut::geom
