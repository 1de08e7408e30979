#include "relax/power.hpp"

#include <gtest/gtest.h>

#include <cmath>

namespace taut::relax::detail {
namespace {

// The shortcuts (quarters by products and square roots) and the std::pow fall-back agree with
// std::pow to rounding, for the exponents of the energy, its metric and its gradient.
TEST(Power, EqualsStdPowForQuarterAndOtherExponents) {
  int compared = 0;
  for (const double e : {2.25, -2.25, -4.0, 1.0, 1.5, -1.25, 0.75, -3.25, 1.3333333, -0.4, 0.0})
    for (const double x : {1e-6, 0.37, 1.0, 2.5, 1e5}) {
      const double want = std::pow(x, e);
      EXPECT_NEAR(Power(e)(x), want, 1e-14 * want) << "x=" << x << " e=" << e;
      ++compared;
    }
  EXPECT_EQ(compared, 55);
  EXPECT_EQ(Power(1.5)(0.0), 0.0);
}

}  // namespace
}  // namespace taut::relax::detail
