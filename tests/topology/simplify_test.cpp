#include "taut/topology/simplify.hpp"

#include <gtest/gtest.h>

#include "taut/topology/pd_code.hpp"

namespace taut::topology {
namespace {

TEST(Simplify, KinkIsRemoved) {
  Diagram d;  // one component with a single kink
  d.components = {{{0, true}, {0, false}}};
  d.signs = {1};
  SimplifyStats st;
  const Diagram s = simplify(d, &st);
  EXPECT_EQ(s.crossing_count(), 0);
  EXPECT_EQ(s.component_count(), 1);
  EXPECT_EQ(st.reidemeister_1, 1);
}

TEST(Simplify, BigonOfOppositeSignsIsRemovedAndAClaspIsNot) {
  Diagram d;  // strand 0 over crossings 0, 1; strand 1 under both: an unlinked pair lying across
  d.components = {{{0, true}, {1, true}}, {{1, false}, {0, false}}};
  d.signs = {1, -1};
  SimplifyStats st;
  EXPECT_EQ(simplify(d, &st).crossing_count(), 0);
  EXPECT_EQ(st.reidemeister_2, 1);
  Diagram hopf;
  hopf.components = {{{0, true}, {1, false}}, {{0, false}, {1, true}}};
  hopf.signs = {1, 1};
  EXPECT_EQ(simplify(hopf).crossing_count(), 2);
}

TEST(Simplify, ReducedDiagramsStay) {
  const Diagram trefoil = diagram_from_pd(parse_pd_code("pd:[[1,5,2,4],[3,1,4,6],[5,3,6,2]]", "t"), "t");
  EXPECT_EQ(simplify(trefoil), trefoil);
}

}  // namespace
}  // namespace taut::topology
