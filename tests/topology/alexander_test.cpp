#include "taut/topology/alexander.hpp"

#include <gtest/gtest.h>

#include "taut/topology/homfly.hpp"
#include "taut/topology/invariant_table.hpp"
#include "taut/topology/pd_code.hpp"

namespace taut::topology {
namespace {

Diagram from_pd(const std::string& code) { return diagram_from_pd(parse_pd_code(code, "test"), "test"); }

TEST(Alexander, HandCheckedKnotsAndLinks) {
  const Diagram right = from_pd("pd:[[1,5,2,4],[3,1,4,6],[5,3,6,2]]");
  EXPECT_EQ(alexander_polynomial(right).to_string("t"), "t^-1 - 1 + t");
  EXPECT_EQ(alexander_polynomial(mirror(right)).to_string("t"), "t^-1 - 1 + t");
  EXPECT_EQ(knot_determinant(alexander_polynomial(right)), 3);
  const Diagram fig8 = from_pd("PD[X[4, 2, 5, 1], X[8, 6, 1, 5], X[6, 3, 7, 4], X[2, 7, 3, 8]]");
  EXPECT_EQ(alexander_polynomial(fig8).to_string("t"), "-t^-1 + 3 - t");
  EXPECT_EQ(knot_determinant(alexander_polynomial(fig8)), 5);
  const Diagram hopf = from_pd("PD[X[4, 1, 3, 2], X[2, 3, 1, 4]]");
  EXPECT_EQ(alexander_polynomial(hopf).to_string("t"), "1 - t");
  EXPECT_EQ(alexander_polynomial(mirror(hopf)).to_string("t"), "1 - t");
  Diagram unlink;
  unlink.components.resize(2);
  EXPECT_TRUE(alexander_polynomial(unlink).is_zero());
  Diagram unknot;
  unknot.components.resize(1);
  EXPECT_EQ(alexander_polynomial(unknot).to_string("t"), "1");
}

// Delta(t) = Conway(t^(1/2) - t^(-1/2)): our elimination against libhomfly, for every knot of
// the table.
TEST(Alexander, AgreesWithTheConwayPolynomialOfEveryTableKnot) {
  int compared = 0;
  for (const TableEntry& e : InvariantTable::builtin().entries) {
    if (e.components != 1) continue;
    const Laurent conway = conway_from_homfly(e.homfly);
    Laurent delta;  // in doubled exponents: z = s - 1/s with s = t^(1/2)
    const Laurent z = Laurent::monomial(1, 1) - Laurent::monomial(1, -1);
    for (const auto& [power, c] : conway.terms()) {
      Laurent term = Laurent::monomial(c, 0);
      for (int k = 0; k < power; ++k) term = term * z;
      delta += term;
    }
    Laurent ours;
    for (const auto& [power, c] : e.alexander.terms()) ours.add(2 * power, c);
    EXPECT_EQ(ours, delta) << e.name;
    ++compared;
  }
  EXPECT_EQ(compared, 250);
}

}  // namespace
}  // namespace taut::topology
