#include "taut/geom/resample.hpp"

#include <gtest/gtest.h>

#include <algorithm>
#include <cmath>
#include <filesystem>
#include <numbers>

#include "support/shared_data.hpp"
#include "taut/catalog/builtin.hpp"
#include "taut/io/curve_file.hpp"
#include "taut/topology/identify.hpp"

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
  EXPECT_EQ(resample_counts(t, 30 / length), std::vector<int>{30});
  EXPECT_EQ(resample_counts(t, 1 / length), std::vector<int>{12});  // the minimum
  const double moved = hausdorff_distance(t, r);
  EXPECT_GT(moved, 0.0);
  EXPECT_LT(moved, 0.2);  // a 30-gon cuts the corners of the curve a little
  EXPECT_EQ(hausdorff_distance(t, t), 0.0);
  EXPECT_THROW(resample(t, 0.0), std::invalid_argument);
}

TEST(Resample, PolygonResamplingKeepsTheVerticesOnThePolygon) {
  const Link coarse = catalog::parametric_trefoil(20);
  for (const bool closed : {true, false}) {
    Component c = coarse.components[0];
    c.closed = closed;
    const Component r = resample_polygon(c, 57);
    ASSERT_EQ(r.vertex_count(), 57);
    EXPECT_EQ(r.closed, closed);
    Link a, b;
    a.components = {c};
    b.components = {r};
    // Every new vertex lies on the old polygon (the distance back is the corners cut).
    double worst = 0;
    for (int i = 0; i < r.vertex_count(); ++i) {
      double best = 1e300;
      for (int e = 0; e < c.edge_count(); ++e) {
        const Vec3 q0 = c.vertex(e), q1 = c.vertex(c.edge_end(e)), x = r.vertex(i);
        const double t = std::clamp((x - q0).dot(q1 - q0) / (q1 - q0).squaredNorm(), 0.0, 1.0);
        best = std::min(best, (q0 + t * (q1 - q0) - x).norm());
      }
      worst = std::max(worst, best);
    }
    EXPECT_LT(worst, 1e-12);
    EXPECT_GT(hausdorff_distance(a, b), 0.0);
    // Equal spacing along the old polygon: the new edges are chords of equal arc length, so
    // none is longer than that arc.
    const double arc = component_length(c) / (closed ? 57 : 56);
    for (int e = 0; e < r.edge_count(); ++e)
      EXPECT_LE((r.vertex(r.edge_end(e)) - r.vertex(e)).norm(), arc * (1 + 1e-9));
    if (!closed) {
      EXPECT_EQ(r.vertex(0), c.vertex(0));
      EXPECT_LT((r.vertex(56) - c.vertex(19)).norm(), 1e-12);
    }
  }
}

}  // namespace
}  // namespace taut::geom

namespace taut::geom {
namespace {

TEST(Resample, SubdivisionKeepsEveryVertexAndMovesNothing) {
  const Link coarse = catalog::parametric_trefoil(20);
  for (const bool closed : {true, false}) {
    Component c = coarse.components[0];
    c.closed = closed;
    const Component r = subdivide(c, 57);
    ASSERT_EQ(r.vertex_count(), 57);
    EXPECT_EQ(r.closed, closed);
    // The old vertices appear in order, the same polygon.
    int found = 0;
    for (int i = 0, j = 0; i < r.vertex_count() && j < c.vertex_count(); ++i)
      if ((r.vertex(i) - c.vertex(j)).norm() == 0) ++found, ++j;
    EXPECT_EQ(found, c.vertex_count());
    Link a, b;
    a.components = {c};
    b.components = {r};
    EXPECT_LT(hausdorff_distance(a, b), 1e-12);
    EXPECT_NEAR(component_length(r), component_length(c), 1e-12 * component_length(c));
    // Longer edges get more of the new points: the edges are nearly equal afterwards.
    double shortest = 1e300, longest = 0;
    for (int e = 0; e < r.edge_count(); ++e) {
      const double l = (r.vertex(r.edge_end(e)) - r.vertex(e)).norm();
      shortest = std::min(shortest, l), longest = std::max(longest, l);
    }
    EXPECT_LT(longest / shortest, 2.5);
  }
  EXPECT_THROW(subdivide(coarse.components[0], 19), std::invalid_argument);
}

TEST(RoundCorners, KeepsTheTypeOfEveryMinimalStickKnot) {
  const std::filesystem::path dir = std::filesystem::path(test::shared_dir()) / "data/stick_knots_mit/mseq_knots_le10";
  if (!std::filesystem::exists(dir)) GTEST_SKIP() << dir << " is absent (set TAUT_SHARED to the shared folder)";
  int checked = 0;
  for (const auto& entry : std::filesystem::directory_iterator(dir)) {
    if (entry.path().extension() != ".txt") continue;
    const Link stick = io::read_curve_file(entry.path().string());
    Link rounded = stick;
    rounded.components[0] = round_corners(stick.components[0], 0.4, 3, false);
    EXPECT_EQ(rounded.components[0].vertex_count(), 3 * stick.components[0].vertex_count());
    // Every new vertex within the cut distance of the old polygon, and the knot type kept.
    EXPECT_LT(hausdorff_distance(stick, rounded), 0.5);
    EXPECT_TRUE(topology::same_type(topology::identify(stick), topology::identify(rounded))) << entry.path();
    ++checked;
  }
  EXPECT_EQ(checked, 249);
}

TEST(RoundCorners, FilledStraightPartsLieOnTheOldEdges) {
  Component square;
  square.vertices.resize(4, 3);
  square.vertices << 0, 0, 0, 1, 0, 0, 1, 1, 0, 0, 1, 0;
  const Component r = round_corners(square, 0.4, 5, true);
  // The gap of a unit square (non-adjacent edges are opposite sides) is 1: the cut is
  // min(0.4, 1/3). The arcs stay within the cut of the corners, the filled parts on the edges.
  EXPECT_GT(r.vertex_count(), 4 * 5);
  Link a, b;
  a.components = {square};
  b.components = {r};
  EXPECT_LT(hausdorff_distance(a, b), 1.0 / 3);
  int on_edges = 0;
  for (int i = 0; i < r.vertex_count(); ++i) {
    const Vec3 v = r.vertex(i);
    on_edges += std::min({std::abs(v.x()), std::abs(v.y()), std::abs(1 - v.x()), std::abs(1 - v.y())}) < 1e-12;
  }
  EXPECT_GT(on_edges, 8);
  Component open = square;
  open.closed = false;
  EXPECT_THROW(round_corners(open), std::invalid_argument);
}

}  // namespace
}  // namespace taut::geom
