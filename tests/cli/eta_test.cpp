// The terminal ETA of `taut tighten` against its three stop rules.

#include "eta.hpp"

#include <gtest/gtest.h>

#include <cmath>

namespace taut::cli {
namespace {

TEST(StopRuleEta, StepRuleFromTheStepRate) {
  StopRuleEta eta(0, 1000, 0);  // no residual rule, no time limit
  EXPECT_NEAR(eta.update(100, 10.0, 10.0, 0.5), 90.0, 1e-9);  // 900 steps at 0.1 s each
}

TEST(StopRuleEta, TimeLimitWinsWhenSooner) {
  StopRuleEta eta(0, 1000000, 30);
  EXPECT_NEAR(eta.update(100, 10.0, 12.0, 0.5), 18.0, 1e-9);
}

TEST(StopRuleEta, ResidualRuleExtrapolatesTheDecay) {
  StopRuleEta eta(1e-3, 100000000, 0);
  // The residual falls tenfold every 10 s: from 1e-1 at t = 0 to 1e-2 at t = 10, so 1e-3 is
  // expected 10 s later.
  eta.update(1, 0.0, 0.0, 1e-1);
  const double left = eta.update(2, 10.0, 10.0, 1e-2);
  EXPECT_NEAR(left, 10.0, 1e-9);
  // A residual that does not fall gives no residual estimate; the step rule remains.
  StopRuleEta flat(1e-3, 0, 0);
  flat.update(1, 1.0, 1.0, 0.1);
  EXPECT_EQ(flat.update(2, 2.0, 2.0, 0.2), 0.0);  // max_steps already reached
}

TEST(StopRuleEta, Formatting) {
  EXPECT_EQ(StopRuleEta::format(std::numeric_limits<double>::infinity()), "?");
  EXPECT_EQ(StopRuleEta::format(42.4), "42s");
  EXPECT_EQ(StopRuleEta::format(600), "10min");
  EXPECT_EQ(StopRuleEta::format(7200), "2.0h");
}

}  // namespace
}  // namespace taut::cli
