#include "taut/topology/projection.hpp"

#include <gtest/gtest.h>

#include <cmath>
#include <random>

#include "taut/catalog/builtin.hpp"

namespace taut::topology {
namespace {

using geom::Vec3;

geom::Component circle(int n, const Vec3& centre, const Vec3& a, const Vec3& b, double r) {
  geom::Component c;
  c.vertices.resize(n, 3);
  for (int i = 0; i < n; ++i) {
    const double t = 2 * M_PI * i / n;
    c.vertices.row(i) = (centre + r * (std::cos(t) * a + std::sin(t) * b)).transpose();
  }
  return c;
}

// The Gauss linking integral by midpoint quadrature: the sign convention's independent referee.
double gauss_linking(const geom::Component& A, const geom::Component& B) {
  double sum = 0;
  for (int i = 0; i < A.edge_count(); ++i)
    for (int j = 0; j < B.edge_count(); ++j) {
      const Vec3 da = A.vertex(A.edge_end(i)) - A.vertex(i), db = B.vertex(B.edge_end(j)) - B.vertex(j);
      const Vec3 r = 0.5 * (A.vertex(i) + A.vertex(A.edge_end(i))) - 0.5 * (B.vertex(j) + B.vertex(B.edge_end(j)));
      sum += r.dot(da.cross(db)) / std::pow(r.norm(), 3);
    }
  return sum / (4 * M_PI);
}

TEST(Projection, CrossingSignsAgreeWithTheGaussLinkingIntegral) {
  for (int flip = 0; flip < 2; ++flip) {
    geom::Link link;
    link.components.push_back(circle(40, Vec3::Zero(), Vec3::UnitX(), Vec3::UnitY(), 1));
    const Vec3 b = flip ? Vec3(0, 0, -1) : Vec3::UnitZ();
    link.components.push_back(circle(40, Vec3(1, 0, 0), Vec3::UnitX(), b, 1));
    const double lk = gauss_linking(link.components[0], link.components[1]);
    ASSERT_NEAR(std::abs(lk), 1.0, 0.05);
    const Projection p = project(link);
    ASSERT_EQ(linking_numbers(p.diagram).size(), 1u);
    EXPECT_EQ(linking_numbers(p.diagram)[0], static_cast<int>(std::lround(lk))) << "flip " << flip;
    EXPECT_EQ(p.diagram.crossing_count() % 2, 0);
  }
}

TEST(Projection, SameSeedSameDiagramAndEveryDirectionGeneric) {
  const geom::Link trefoil = catalog::builtin_curve("trefoil:60");
  EXPECT_EQ(project(trefoil).diagram, project(trefoil).diagram);
  ProjectionOptions o;
  for (o.seed = 1; o.seed <= 20; ++o.seed) {
    const Projection p = project(trefoil, o);
    EXPECT_GE(p.diagram.crossing_count(), 3);
    EXPECT_NO_THROW(validate_diagram(p.diagram));
  }
}

TEST(Projection, IntersectingStrandsAreRefused) {
  geom::Link link;
  link.components.push_back(circle(16, Vec3::Zero(), Vec3::UnitX(), Vec3::UnitY(), 1));
  link.components.push_back(circle(16, Vec3(2, 0, 0), Vec3::UnitX(), Vec3::UnitY(), 1));  // touch at (1,0,0)
  try {
    project(link);
    FAIL() << "no error";
  } catch (const std::invalid_argument& e) {
    EXPECT_NE(std::string(e.what()).find("intersect"), std::string::npos);
  }
}

TEST(Projection, OpenComponentsAreClosedDirectly) {
  geom::Link link = catalog::builtin_curve("trefoil:60");
  link.components[0].closed = false;
  EXPECT_TRUE(direct_closure(link).components[0].closed);
  EXPECT_GE(project(link).diagram.crossing_count(), 3);
}

// A single edge closes to a thin triangle that the rest of the link misses: an arc threaded
// through a ring is unlinked from it, and alone it is an unknot (not "strands that touch").
TEST(Projection, AnOpenSingleEdgeClosesToAThinTriangle) {
  geom::Link link = catalog::builtin_curve("circle:40");
  geom::Component arc;
  arc.closed = false;
  arc.vertices.resize(2, 3);
  arc.vertices << 0.01, 0.02, -2, -0.01, 0.0, 2;
  link.components.push_back(arc);
  const geom::Link closed = direct_closure(link);
  ASSERT_EQ(closed.components[1].vertex_count(), 3);
  EXPECT_TRUE(closed.components[1].closed);
  const Projection p = project(link);
  EXPECT_EQ(p.diagram.component_count(), 2);
  geom::Link alone;
  alone.components.push_back(arc);
  EXPECT_NO_THROW(project(alone));
}

}  // namespace
}  // namespace taut::topology
