#include "taut/topology/diagram.hpp"

#include <gtest/gtest.h>

#include "taut/topology/homfly.hpp"
#include "taut/topology/pd_code.hpp"

namespace taut::topology {
namespace {

Diagram from_pd(const std::string& code) { return diagram_from_pd(parse_pd_code(code, "test"), "test"); }

// Two components, each passing the other once over and once under; both crossings of sign s.
Diagram hopf(int s) {
  Diagram d;
  d.components = {{{0, true}, {1, false}}, {{0, false}, {1, true}}};
  d.signs = {s, s};
  return d;
}

TEST(Diagram, ValidateRejectsBadCodes) {
  Diagram d = hopf(1);
  EXPECT_NO_THROW(validate_diagram(d));
  d.components[0][0].over = false;
  EXPECT_THROW(validate_diagram(d), std::invalid_argument);
  d = hopf(1);
  d.signs[1] = 0;
  EXPECT_THROW(validate_diagram(d), std::invalid_argument);
}

TEST(Diagram, LinkingNumbersMirrorAndReversal) {
  const Diagram d = hopf(1);
  EXPECT_EQ(linking_numbers(d), std::vector<int>{1});
  EXPECT_EQ(writhe(d), 2);
  EXPECT_EQ(linking_numbers(mirror(d)), std::vector<int>{-1});
  EXPECT_EQ(linking_numbers(reverse_component(d, 1)), std::vector<int>{-1});
  // Reversing a knot's only component keeps its self-crossing signs.
  const Diagram trefoil = from_pd("pd:[[1,5,2,4],[3,1,4,6],[5,3,6,2]]");
  EXPECT_EQ(reverse_component(trefoil, 0).signs, trefoil.signs);
}

TEST(Diagram, PdStringRoundTripKeepsTheDiagram) {
  for (const std::string code :
       {"pd:[[1,5,2,4],[3,1,4,6],[5,3,6,2]]", "PD[X[4, 2, 5, 1], X[8, 6, 1, 5], X[6, 3, 7, 4], X[2, 7, 3, 8]]",
        "PD[X[6, 1, 7, 2], X[12, 8, 9, 7], X[4, 12, 1, 11], X[10, 5, 11, 6], X[8, 4, 5, 3], X[2, 9, 3, 10]]"}) {
    const Diagram d = from_pd(code);
    const Diagram again = from_pd("pd:" + to_pd_string(d));
    EXPECT_EQ(again.signs.size(), d.signs.size()) << code;
    EXPECT_EQ(homfly_polynomial(again), homfly_polynomial(d)) << code;
    EXPECT_EQ(linking_numbers(again), linking_numbers(d)) << code;
  }
}

}  // namespace
}  // namespace taut::topology
