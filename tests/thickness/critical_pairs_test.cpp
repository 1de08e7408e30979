#include "taut/thickness/critical_pairs.hpp"

#include <gtest/gtest.h>

#include <cmath>
#include <limits>
#include <random>

#include <Eigen/Geometry>

#include "support/finite_difference.hpp"
#include "support/random_curves.hpp"
#include "taut/geom/segment_distance.hpp"
#include "taut/thickness/thickness.hpp"

namespace taut::thickness {
namespace {

bool same_pairs(const std::vector<CriticalPair>& a, const std::vector<CriticalPair>& b) {
  if (a.size() != b.size()) return false;
  for (size_t i = 0; i < a.size(); ++i) {
    if (a[i].comp_a != b[i].comp_a || a[i].edge_a != b[i].edge_a || a[i].comp_b != b[i].comp_b ||
        a[i].edge_b != b[i].edge_b || a[i].kind != b[i].kind ||
        std::abs(a[i].distance - b[i].distance) > 1e-12)
      return false;
  }
  return true;
}

TEST(CriticalPairs, TreeAndBruteForceAgreeOnRandomPolygonsAndLinks) {
  std::mt19937 rng(2026);
  int curves = 0, pairs = 0;
  for (int trial = 0; trial < 1200; ++trial) {
    const bool lattice = trial % 3 == 0;
    const geom::Link link = test::random_link(rng, 1 + trial % 3, lattice);
    const geom::EdgeTree tree(link, 1 + trial % 5);
    const ArcData arcs(link);
    const double radius = lattice ? 1.5 : 0.8;
    const int gap = trial % 2 == 0 ? 0 : 3;
    const auto fast = critical_pairs_within(link, tree, arcs, radius, gap);
    const auto slow = critical_pairs_within_brute_force(link, radius, gap);
    EXPECT_TRUE(same_pairs(fast, slow))
        << "trial " << trial << ": tree " << fast.size() << " vs brute force " << slow.size();
    ++curves;
    pairs += static_cast<int>(slow.size());
  }
  EXPECT_GE(curves, 1000);
  EXPECT_GT(pairs, 1000);
}

// Smooth, finely sampled curves (where the tangent cones prune most node pairs): torus knots and
// open arcs cut from them, turned at random.
geom::Link smooth_link(std::mt19937& rng, int trial) {
  const int p = 2 + trial % 2, q = 3 + 2 * (trial % 3), n = 150 + 37 * (trial % 5);
  std::uniform_real_distribution<double> angle(0, 2 * M_PI);
  const Eigen::Matrix3d turn = (Eigen::AngleAxisd(angle(rng), Vec3::UnitZ()) *
                                Eigen::AngleAxisd(angle(rng), Vec3::UnitX())).toRotationMatrix();
  const bool closed = trial % 4 != 3;
  const int count = closed ? n : n / 2 + 3;
  geom::Component c;
  c.closed = closed;
  c.vertices.resize(count, 3);
  for (int i = 0; i < count; ++i) {
    const double t = 2 * M_PI * i / n;
    const double r = 2 + 0.8 * std::cos(q * t);
    const Vec3 x(r * std::cos(p * t), r * std::sin(p * t), 0.8 * std::sin(q * t));
    c.vertices.row(i) = (turn * x).transpose();
  }
  geom::Link link;
  link.components.push_back(c);
  return link;
}

TEST(CriticalPairs, ShortestChordIsTheShortestOfAllCriticalChords) {
  std::mt19937 rng(7);
  int compared = 0;
  for (int trial = 0; trial < 640; ++trial) {
    const bool smooth = trial % 16 == 0;
    const geom::Link link = smooth ? smooth_link(rng, trial / 16) : test::random_link(rng, 1 + trial % 3, trial % 3 == 0);
    const geom::EdgeTree tree(link, 1 + trial % 8);
    const auto best = shortest_critical_pair(link, tree, ArcData(link));
    const auto all = critical_pairs_within_brute_force(link, std::numeric_limits<double>::infinity(), 0);
    ASSERT_EQ(best.has_value(), !all.empty()) << "trial " << trial;
    if (all.empty()) continue;
    double shortest = std::numeric_limits<double>::infinity();
    for (const auto& cp : all) shortest = std::min(shortest, cp.distance);
    EXPECT_NEAR(best->distance, shortest, 1e-14 * shortest) << "trial " << trial;
    ++compared;
  }
  EXPECT_GT(compared, 500);
}

TEST(CriticalPairs, TreeAndBruteForceAgreeOnSmoothCurves) {
  std::mt19937 rng(11);
  int pairs = 0;
  for (int trial = 0; trial < 20; ++trial) {
    const geom::Link link = smooth_link(rng, trial);
    const geom::EdgeTree tree(link, 1 + trial % 8);
    const auto fast = critical_pairs_within(link, tree, ArcData(link), 2.0, trial % 2 == 0 ? 0 : 3);
    const auto slow = critical_pairs_within_brute_force(link, 2.0, trial % 2 == 0 ? 0 : 3);
    EXPECT_TRUE(same_pairs(fast, slow)) << "trial " << trial << ": tree " << fast.size() << " vs brute force " << slow.size();
    pairs += static_cast<int>(slow.size());
  }
  EXPECT_GT(pairs, 100);
}

TEST(CriticalPairs, ParallelEdgesGiveTheEndChordsOfTheFamily) {
  // A 4 x 1 rectangle: the long sides are a parallel family at distance 1.
  geom::Link link;
  geom::Component c;
  c.vertices.resize(4, 3);
  c.vertices << 0, 0, 0, 4, 0, 0, 4, 1, 0, 0, 1, 0;
  link.components.push_back(c);
  const auto pairs = critical_pairs_within_brute_force(link, 1.0 + 1e-12, 0);
  ASSERT_EQ(pairs.size(), 2u);
  for (const auto& p : pairs) {
    EXPECT_EQ(p.kind, PairKind::vertex_vertex);
    EXPECT_NEAR(p.distance, 1.0, 1e-15);
  }
}

TEST(CriticalPairs, ShortestChordOfSquareIsItsSide) {
  geom::Link link;
  link.components.push_back(geom::regular_polygon(4));
  const geom::EdgeTree tree(link);
  const ArcData arcs(link);
  const auto best = shortest_critical_pair(link, tree, arcs);
  ASSERT_TRUE(best.has_value());
  EXPECT_NEAR(best->distance, std::sqrt(2.0), 1e-14);
}

TEST(CriticalPairs, StrutGradientMatchesFiniteDifferences) {
  std::mt19937 rng(99);
  int compared = 0;
  for (int trial = 0; trial < 40; ++trial) {
    const geom::Link link = test::random_link(rng, 2, false);
    const auto pairs = critical_pairs_within_brute_force(link, 10.0, 0);
    for (const auto& p : pairs) {
      if (p.kind != PairKind::edge_edge || p.comp_a == p.comp_b) continue;
      const auto& A = link.components[p.comp_a];
      const auto& B = link.components[p.comp_b];
      Eigen::VectorXd x(12);
      x << A.vertex(p.edge_a), A.vertex(A.edge_end(p.edge_a)), B.vertex(p.edge_b),
          B.vertex(B.edge_end(p.edge_b));
      // Half the true shortest distance of the two edges: at an interior closest pair its
      // gradient is Prop. 3.3's (s and t move, but only to second order).
      auto f = [&](const Eigen::VectorXd& y) {
        return geom::closest_points(y.segment<3>(0), y.segment<3>(3), y.segment<3>(6),
                                    y.segment<3>(9))
                   .distance /
               2;
      };
      const Eigen::Matrix<double, 4, 3> g = strut_gradient(p);
      Eigen::VectorXd gx(12);
      for (int r = 0; r < 4; ++r) gx.segment<3>(3 * r) = g.row(r).transpose();
      const auto fd = test::check_gradient(f, x, gx);
      EXPECT_LT(fd.max_error, 1e-7);
      compared += fd.compared;
    }
  }
  EXPECT_GT(compared, 100);
}

}  // namespace
}  // namespace taut::thickness
