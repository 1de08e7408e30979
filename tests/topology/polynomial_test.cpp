#include "taut/topology/polynomial.hpp"

#include <gtest/gtest.h>

namespace taut::topology {
namespace {

TEST(Laurent, ArithmeticAndPrinting) {
  const Laurent t = Laurent::monomial(1, 1), one = Laurent::monomial(1, 0);
  const Laurent p = (t - one) * (t - one);  // 1 - 2t + t^2
  EXPECT_EQ(p.to_string("t"), "1 - 2*t + t^2");
  EXPECT_EQ(p.inverted().to_string("t"), "t^-2 - 2*t^-1 + 1");
  EXPECT_EQ(p.evaluate(3), 4);
  EXPECT_EQ((p - p).to_string("t"), "0");
  EXPECT_TRUE((p - p).is_zero());
  EXPECT_EQ(p.shifted(-1).min_exponent(), -1);
}

TEST(Laurent, HalfExponentsRoundTrip) {
  Laurent p;
  p.add(-5, -1);
  p.add(-1, -1);
  p.add(4, 3);
  const std::string text = p.to_string("q", 2);
  EXPECT_EQ(text, "-q^(-5/2) - q^(-1/2) + 3*q^2");
  EXPECT_EQ(parse_laurent(text, "q", 2), p);
}

TEST(Laurent2, RoundTripAndOrder) {
  Laurent2 p;
  p.add(2, 0, 2);
  p.add(4, 0, -1);
  p.add(2, 2, 1);
  EXPECT_EQ(p.to_string(), "2*v^2 - v^4 + v^2*z^2");
  EXPECT_EQ(parse_laurent2(p.to_string()), p);
  Laurent2 q;
  q.add(-3, -1, 1);
  q.add(-1, 1, -1);
  EXPECT_EQ(parse_laurent2(q.to_string()), q);
  EXPECT_EQ((p * q).terms().size(), 6u);
}

TEST(Laurent, MalformedTextIsRejected) {
  EXPECT_THROW(parse_laurent("1 + + t", "t"), std::invalid_argument);
  EXPECT_THROW(parse_laurent("t^(1/3)", "t", 2), std::invalid_argument);
  EXPECT_THROW(parse_laurent2("2*v^", "v", "z"), std::invalid_argument);
}

}  // namespace
}  // namespace taut::topology
