#include "taut/topology/isotopy.hpp"

#include <gtest/gtest.h>

#include <random>

#include "support/random_curves.hpp"
#include "taut/catalog/builtin.hpp"

namespace taut::topology {
namespace {

geom::Link square(double z, double shift) {
  geom::Component c;
  c.vertices.resize(4, 3);
  c.vertices << 0, 0, z, 1, 0, z, 1, 1, z, 0, 1, z;
  c.vertices.col(0).array() += shift;
  geom::Link l;
  l.components.push_back(c);
  return l;
}

TEST(Isotopy, SmallPerturbationIsCertifiedByTheCheapTest) {
  const geom::Link a = catalog::parametric_trefoil(100);
  geom::Link b = a;
  std::mt19937 rng(1);
  std::uniform_real_distribution<double> u(-1e-3, 1e-3);
  for (int i = 0; i < 100; ++i)
    for (int d = 0; d < 3; ++d) b.components[0].vertices(i, d) += u(rng);
  const auto cert = certify_isotopy(a, b);
  EXPECT_TRUE(cert.certified);
  EXPECT_EQ(cert.depth, 0);
  EXPECT_GT(cert.clearance, 2 * cert.max_displacement);
}

TEST(Isotopy, LargeRigidMotionIsCertifiedBySubdivision) {
  const geom::Link a = catalog::parametric_trefoil(60);
  geom::Link b = a;
  b.components[0].vertices.col(2).array() += 5.0;
  const auto cert = certify_isotopy(a, b);
  EXPECT_TRUE(cert.certified);
  EXPECT_GT(cert.depth, 0);
  EXPECT_GT(cert.substeps, 1);
}

TEST(Isotopy, StrandPassageIsNotCertified) {
  // A square ring slides down through a second, crossed one: edges pass through each other.
  geom::Link a = square(0, 0);
  geom::Component upright;
  upright.vertices.resize(4, 3);
  upright.vertices << 0.5, 0.5, 0.5, 0.5, -1, 0.5, 0.5, -1, 2, 0.5, 0.5, 2;
  a.components.push_back(upright);
  geom::Link b = a;
  b.components[1].vertices.col(2).array() -= 1.0;  // its bottom edge moves from z=0.5 to z=-0.5
  const auto cert = certify_isotopy(a, b);
  EXPECT_FALSE(cert.certified);
}

TEST(Isotopy, FoldingAnEdgeBackIsNotCertified) {
  geom::Component open;
  open.closed = false;
  open.vertices.resize(3, 3);
  open.vertices << 0, 0, 0, 1, 0, 0, 2, 0.1, 0;
  geom::Link a;
  a.components.push_back(open);
  geom::Link b = a;
  b.components[0].vertices.row(2) << 0.5, 0, 0;  // turning angle passes pi: c lands on ab
  EXPECT_FALSE(certify_isotopy(a, b).certified);
}

TEST(Isotopy, CertifiedRandomMotionsKeepPositiveClearanceAlongTheWay) {
  std::mt19937 rng(3);
  int certified = 0;
  for (int trial = 0; trial < 200; ++trial) {
    const geom::Link a = test::random_link(rng, 1 + trial % 2, false);
    geom::Link b = a;
    std::normal_distribution<double> step(0.0, 0.02 + 0.1 * (trial % 3));
    for (auto& c : b.components)
      for (int i = 0; i < c.vertex_count(); ++i)
        for (int d = 0; d < 3; ++d) c.vertices(i, d) += step(rng);
    IsotopyOptions o;
    o.max_depth = 8;
    if (!certify_isotopy(a, b, o).certified) continue;
    ++certified;
    for (int s = 1; s < 64; ++s) {
      geom::Link m = a;
      for (int k = 0; k < a.component_count(); ++k)
        m.components[k].vertices =
            (1 - s / 64.0) * a.components[k].vertices + (s / 64.0) * b.components[k].vertices;
      EXPECT_GT(clearance(m), 0.0) << "trial " << trial << " at t = " << s / 64.0;
    }
  }
  EXPECT_GT(certified, 20);
}

TEST(Isotopy, ClearanceOfSquareAndMismatchedLinks) {
  EXPECT_NEAR(clearance(square(0, 0)), 1.0, 1e-15);  // opposite sides; far ends of adjacent ones
  geom::Link a = square(0, 0), b = square(0, 0);
  b.components[0].vertices.conservativeResize(3, 3);
  EXPECT_THROW(certify_isotopy(a, b), std::invalid_argument);
}

}  // namespace
}  // namespace taut::topology

namespace taut::topology {
namespace {

IsotopyOptions exact_only() {
  IsotopyOptions o;
  o.max_depth = 0;  // the cheap test, then straight to the exact check
  return o;
}

TEST(IsotopyExact, StrandPassageIsACollision) {
  geom::Link a = square(0, 0);
  geom::Component upright;
  upright.vertices.resize(4, 3);
  upright.vertices << 0.5, 0.5, 0.5, 0.5, -1, 0.5, 0.5, -1, 2, 0.5, 0.5, 2;
  a.components.push_back(upright);
  geom::Link b = a;
  b.components[1].vertices.col(2).array() -= 1.0;
  const auto cert = certify_isotopy(a, b, exact_only());
  EXPECT_TRUE(cert.exact);
  EXPECT_TRUE(cert.collision);
  EXPECT_FALSE(cert.certified);
  // Stopping short of the other ring (its bottom edge ends 0.1 above z = 0) is safe.
  geom::Link c = a;
  c.components[1].vertices.col(2).array() -= 0.4;
  const auto safe = certify_isotopy(a, c, exact_only());
  EXPECT_TRUE(safe.certified);
  EXPECT_FALSE(safe.collision);
}

TEST(IsotopyExact, LargeSafeMotionIsCertifiedWithoutSubdivision) {
  const geom::Link a = catalog::parametric_trefoil(60);
  geom::Link b = a;
  b.components[0].vertices.col(2).array() += 5.0;
  const auto cert = certify_isotopy(a, b, exact_only());
  EXPECT_TRUE(cert.exact);
  EXPECT_TRUE(cert.certified);
}

TEST(IsotopyExact, FoldIsACollision) {
  geom::Component open;
  open.closed = false;
  open.vertices.resize(3, 3);
  open.vertices << 0, 0, 0, 1, 0, 0, 2, 0.1, 0;
  geom::Link a;
  a.components.push_back(open);
  geom::Link b = a;
  b.components[0].vertices.row(2) << 0.5, 0, 0;
  EXPECT_FALSE(motion_is_intersection_free(a, b));
  b.components[0].vertices.row(2) << 1.5, 1, 0;  // turns further away from the fold: safe
  EXPECT_TRUE(motion_is_intersection_free(a, b));
}

TEST(IsotopyExact, CoplanarMotionsAreDecided) {
  // Two unit squares in the plane z = 0; the second slides left in the plane.
  geom::Link a = square(0, 0);
  a.components.push_back(square(0, 3).components[0]);
  geom::Link through = a;
  through.components[1].vertices.col(0).array() -= 2.5;  // its left edge ends inside the first
  EXPECT_FALSE(motion_is_intersection_free(a, through));
  geom::Link short_of = a;
  short_of.components[1].vertices.col(0).array() -= 1.5;  // stops 0.5 away
  EXPECT_TRUE(motion_is_intersection_free(a, short_of));
}

TEST(IsotopyExact, NearMissIsSafe) {
  geom::Component p, q;
  p.closed = q.closed = false;
  p.vertices.resize(2, 3);
  q.vertices.resize(2, 3);
  p.vertices << -1, 0, 0, 1, 0, 0;
  q.vertices << 0, -1, 1, 0, 1, 1;
  geom::Link a;
  a.components = {p, q};
  geom::Link b = a;
  b.components[1].vertices.col(2).array() = 1e-3;  // comes down to 1e-3 above, never touches
  EXPECT_TRUE(motion_is_intersection_free(a, b));
  b.components[1].vertices.col(2).array() = -1e-3;  // goes through
  EXPECT_FALSE(motion_is_intersection_free(a, b));
}

// Tolerances come from each pair's own size, not the link's: random pairs of short edges that pass
// through each other stay caught when a still triangle far away makes the link 1e4 wide.
TEST(IsotopyExact, PassagesOfTinyEdgesAreCaughtWhateverElseTheLinkHolds) {
  std::mt19937 rng(7);
  std::uniform_real_distribution<double> u(-1, 1);
  geom::Component far;
  far.vertices.resize(3, 3);
  far.vertices << 1e4, 0, 0, 1e4 + 1, 0, 0, 1e4, 1, 0;
  int caught_alone = 0, caught_with_far = 0, tried = 0;
  for (int k = 0; k < 200; ++k) {
    // Edge p through the origin, edge q moving straight through it along a random direction.
    const geom::Vec3 dp = geom::Vec3(u(rng), u(rng), u(rng)).normalized();
    const geom::Vec3 dq = dp.cross(geom::Vec3(u(rng), u(rng), u(rng))).normalized();
    const geom::Vec3 n = dp.cross(dq).normalized();
    const double len = 1e-3, gap = 2e-4 * (0.5 + 0.5 * std::abs(u(rng)));
    geom::Component p, q;
    p.closed = q.closed = false;
    p.vertices.resize(2, 3);
    q.vertices.resize(2, 3);
    p.vertices.row(0) = (-len * dp).transpose();
    p.vertices.row(1) = (len * dp).transpose();
    q.vertices.row(0) = (-len * dq + gap * n).transpose();
    q.vertices.row(1) = (len * dq + gap * n).transpose();
    geom::Link a;
    a.components = {p, q};
    geom::Link b = a;
    // To the other side, through p at a time other than 1/2.
    const double through = gap * (1.3 + 1.5 * std::abs(u(rng)));
    b.components[1].vertices.rowwise() -= (through * n).transpose();
    ++tried;
    caught_alone += !certify_isotopy(a, b).certified;
    a.components.push_back(far);
    b.components.push_back(far);
    caught_with_far += !certify_isotopy(a, b).certified;
  }
  EXPECT_EQ(tried, 200);
  EXPECT_EQ(caught_alone, 200);
  EXPECT_EQ(caught_with_far, 200);
}

}  // namespace
}  // namespace taut::topology
