#include "taut/topology/homfly.hpp"

#include <gtest/gtest.h>

#include "taut/topology/pd_code.hpp"

namespace taut::topology {
namespace {

Diagram from_pd(const std::string& code) { return diagram_from_pd(parse_pd_code(code, "test"), "test"); }

TEST(Homfly, TrefoilsOfBothHands) {
  const Diagram right = from_pd("pd:[[1,5,2,4],[3,1,4,6],[5,3,6,2]]");  // positive crossings
  EXPECT_EQ(homfly_polynomial(right).to_string(), "2*v^2 - v^4 + v^2*z^2");
  EXPECT_EQ(jones_from_homfly(homfly_polynomial(right)).to_string("t", 2), "t + t^3 - t^4");
  EXPECT_EQ(homfly_polynomial(mirror(right)).to_string(), "-v^-4 + 2*v^-2 + v^-2*z^2");
  EXPECT_EQ(homfly_mirror(homfly_polynomial(right)), homfly_polynomial(mirror(right)));
  EXPECT_EQ(jones_from_homfly(homfly_polynomial(mirror(right))).to_string("t", 2), "-t^-4 + t^-3 + t^-1");
}

// Two or more pieces with crossings crashed libhomfly (SIGSEGV): the pieces are computed apart and
// multiplied, with (v^-1 - v) / z for each split.
TEST(Homfly, SplitDiagramsAreTheProductOfTheirPieces) {
  const Diagram hopf = from_pd("pd:[[1,3,2,4],[4,2,3,1]]");
  const Diagram trefoil = from_pd("pd:[[1,5,2,4],[3,1,4,6],[5,3,6,2]]");
  Diagram unlink;
  unlink.components.resize(2);
  const Laurent2 split = homfly_polynomial(unlink);  // (v^-1 - v) / z
  const Diagram two_hopf = from_pd("pd:[[1,3,2,4],[4,2,3,1],[5,7,6,8],[8,6,7,5]]");
  EXPECT_EQ(two_hopf.component_count(), 4);
  const Laurent2 p = homfly_polynomial(two_hopf);
  EXPECT_EQ(p, homfly_polynomial(hopf) * homfly_polynomial(hopf) * split);
  // A trefoil beside a Hopf link, and beside both and a circle.
  const Diagram beside = from_pd("pd:[[1,5,2,4],[3,1,4,6],[5,3,6,2],[7,9,8,10],[10,8,9,7]]");
  EXPECT_EQ(homfly_polynomial(beside), homfly_polynomial(trefoil) * homfly_polynomial(hopf) * split);
  Diagram more = beside;
  more.components.emplace_back();
  EXPECT_EQ(homfly_polynomial(more), homfly_polynomial(beside) * split);
  // Jones follows: V(L1 u L2) = V(L1) V(L2) (-t^(1/2) - t^(-1/2)).
  EXPECT_EQ(jones_from_homfly(p), jones_from_homfly(homfly_polynomial(hopf)) *
                                      jones_from_homfly(homfly_polynomial(hopf)) * jones_from_homfly(split));
}

TEST(Homfly, FigureEightIsAmphichiral) {
  const Diagram fig8 = from_pd("PD[X[4, 2, 5, 1], X[8, 6, 1, 5], X[6, 3, 7, 4], X[2, 7, 3, 8]]");
  const Laurent2 p = homfly_polynomial(fig8);
  EXPECT_EQ(p.to_string(), "v^-2 - 1 + v^2 - z^2");
  EXPECT_EQ(homfly_mirror(p), p);
  EXPECT_EQ(jones_from_homfly(p).to_string("t", 2), "t^-2 - t^-1 + 1 - t + t^2");
}

TEST(Homfly, HopfLinksAndUnlinks) {
  const Diagram negative = from_pd("PD[X[4, 1, 3, 2], X[2, 3, 1, 4]]");  // L2a1 as in the Atlas
  EXPECT_EQ(homfly_polynomial(negative).to_string(), "v^-3*z^-1 - v^-1*z^-1 - v^-1*z");
  EXPECT_EQ(jones_from_homfly(homfly_polynomial(negative)).to_string("t", 2), "-t^(-5/2) - t^(-1/2)");
  EXPECT_EQ(jones_from_homfly(homfly_polynomial(mirror(negative))).to_string("t", 2), "-t^(1/2) - t^(5/2)");
  Diagram unlink;
  unlink.components.resize(2);
  EXPECT_EQ(homfly_polynomial(unlink).to_string(), "v^-1*z^-1 - v*z^-1");
  Diagram split = negative;  // Hopf link plus a far-away circle: one more factor (1/v - v)/z
  split.components.emplace_back();
  EXPECT_EQ(homfly_polynomial(split), homfly_polynomial(negative) * homfly_polynomial(unlink));
  EXPECT_EQ(conway_from_homfly(homfly_polynomial(mirror(negative))).to_string("z"), "z");
}

TEST(Homfly, ChildProcessGivesTheSameAnswerAndLimitsAreKept) {
  const Diagram fig8 = from_pd("PD[X[4, 2, 5, 1], X[8, 6, 1, 5], X[6, 3, 7, 4], X[2, 7, 3, 8]]");
  HomflyLimits limits;
  limits.in_process_crossings = 0;  // force the child process
  std::string error;
  const auto p = homfly_polynomial_limited(fig8, limits, &error);
  ASSERT_TRUE(p.has_value()) << error;
  EXPECT_EQ(*p, homfly_polynomial(fig8));
  limits.cpu_seconds = 0;
  EXPECT_THROW(homfly_polynomial_limited(fig8, limits), std::invalid_argument);
}

}  // namespace
}  // namespace taut::topology
