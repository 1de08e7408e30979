#include "taut/geom/tube.hpp"

#include <gtest/gtest.h>

#include <cmath>
#include <map>

#include "../support/mesh_checks.hpp"
#include "taut/catalog/builtin.hpp"

namespace taut::geom {
namespace {

using taut::testing::check_closed_manifold;

double polygon_area_factor(int sides) { return sides / (2 * M_PI) * std::sin(2 * M_PI / sides); }

TEST(Tube, ClosedTubeIsWatertightAndHoldsPiR2L) {
  const Link circle = catalog::builtin_curve("circle:300");
  TubeOptions o;
  o.radius = 0.05;
  o.sides = 24;
  const TriangleMesh m = tube_mesh(circle, o);
  EXPECT_EQ(m.vertices.size(), 300u * 24u);
  EXPECT_EQ(check_closed_manifold(m), 3 * static_cast<int>(m.triangles.size()));
  const double expected = M_PI * o.radius * o.radius * circle.length() * polygon_area_factor(o.sides);
  EXPECT_NEAR(enclosed_volume(m), expected, 2e-3 * expected);
}

TEST(Tube, KnotsLinksAndOpenCurves) {
  TubeOptions o;
  o.radius = 0.3;
  for (const std::string name : {"trefoil:200", "hopf:80", "borromean:60"}) {
    const Link l = catalog::builtin_curve(name);
    const TriangleMesh m = tube_mesh(l, o);
    EXPECT_GT(check_closed_manifold(m), 0) << name;
    const double expected = M_PI * o.radius * o.radius * l.length() * polygon_area_factor(o.sides);
    EXPECT_NEAR(enclosed_volume(m), expected, 0.03 * expected) << name;
  }
  Link open = catalog::builtin_curve("trefoil:200");
  open.components[0].closed = false;
  const TriangleMesh m = tube_mesh(open, o);
  EXPECT_EQ(m.vertices.size(), 200u * 16u + 2u);  // the two cap centres
  EXPECT_GT(check_closed_manifold(m), 0);
  EXPECT_GT(enclosed_volume(m), 0);
  o.sides = 2;
  EXPECT_THROW(tube_mesh(open, o), std::invalid_argument);
}

}  // namespace
}  // namespace taut::geom
