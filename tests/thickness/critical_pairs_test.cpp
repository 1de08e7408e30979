#include "taut/thickness/critical_pairs.hpp"

#include <gtest/gtest.h>

#include <random>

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
