#include "taut/geom/chain_tree.hpp"

#include <gtest/gtest.h>

#include <random>
#include <set>

#include "support/random_curves.hpp"
#include "taut/geom/segment_distance.hpp"

namespace taut::geom {
namespace {

TEST(ChainTree, VisitsEveryPairOnceWhenNothingIsPruned) {
  std::mt19937 rng(1);
  const Link link = test::random_link(rng, 3, false);
  const EdgeTree tree(link, 3);
  std::set<std::pair<int, int>> seen;
  int visits = 0;
  tree.tree().for_each_pair([](const ChainNode&, const ChainNode&, double) { return true; },
                            [&](int i, int j) {
                              EXPECT_LT(i, j);
                              seen.insert({i, j});
                              ++visits;
                            });
  const int n = link.edge_count();
  EXPECT_EQ(visits, n * (n - 1) / 2);
  EXPECT_EQ(static_cast<int>(seen.size()), visits);
}

TEST(ChainTree, NodesNeverMixComponentsBelowTheTop) {
  std::mt19937 rng(2);
  const Link link = test::random_link(rng, 4, true);
  const EdgeTree tree(link, 4);
  for (const auto& node : tree.tree().nodes()) {
    if (node.leaf()) EXPECT_GE(node.component, 0);
  }
}

TEST(ChainTree, DistancePruningFindsTheSamePairsAsBruteForce) {
  std::mt19937 rng(5);
  int compared = 0;
  for (int trial = 0; trial < 50; ++trial) {
    const Link link = test::random_link(rng, 1 + trial % 3, trial % 2 == 0);
    const EdgeTree tree(link, 2);
    const double r = 0.3;
    auto dist = [&](int i, int j) {
      const auto [ca, ea] = tree.edge_of(i);
      const auto [cb, eb] = tree.edge_of(j);
      const auto& A = link.components[ca];
      const auto& B = link.components[cb];
      return closest_points(A.vertex(ea), A.vertex(A.edge_end(ea)), B.vertex(eb),
                            B.vertex(B.edge_end(eb)))
          .distance;
    };
    const auto listed = tree.pairs_within(link, r);
    const std::set<std::pair<int, int>> fast(listed.begin(), listed.end());
    std::set<std::pair<int, int>> slow;
    for (int i = 0; i < link.edge_count(); ++i)
      for (int j = i + 1; j < link.edge_count(); ++j)
        if (dist(i, j) <= r) slow.insert({i, j});
    EXPECT_EQ(fast, slow);
    EXPECT_EQ(listed.size(), fast.size());
    compared += static_cast<int>(slow.size());
  }
  EXPECT_GT(compared, 100);
}

TEST(EdgeTree, MapsGlobalEdgesToComponents) {
  Link link;
  link.components.push_back(regular_polygon(5));
  link.components.push_back(regular_polygon(7));
  const EdgeTree tree(link);
  EXPECT_EQ(tree.edge_of(0), std::make_pair(0, 0));
  EXPECT_EQ(tree.edge_of(4), std::make_pair(0, 4));
  EXPECT_EQ(tree.edge_of(5), std::make_pair(1, 0));
  EXPECT_EQ(tree.edge_of(11), std::make_pair(1, 6));
}

}  // namespace
}  // namespace taut::geom
