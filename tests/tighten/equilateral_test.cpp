#include "taut/tighten/equilateral.hpp"

#include <gtest/gtest.h>

#include "support/finite_difference.hpp"
#include "taut/catalog/builtin.hpp"
#include "taut/tighten/rigidity.hpp"

namespace taut::tighten {
namespace {

TEST(Equilateral, ZeroForEquilateralPolygonsAndLinearInScale) {
  geom::Link link;
  link.components.push_back(geom::regular_polygon(17));
  EXPECT_NEAR(equilateral_energy(link, 3.0), 0.0, 1e-15);
  EXPECT_LT(equilateral_gradient(link, 3.0).norm(), 1e-13);
  geom::Link uneven = catalog::parametric_trefoil(50);
  const double e = equilateral_energy(uneven, 2.0);
  EXPECT_GT(e, 0.0);
  uneven.components[0].vertices *= 3.0;
  EXPECT_NEAR(equilateral_energy(uneven, 2.0), 3 * e, 1e-12 * e);
}

TEST(Equilateral, GradientMatchesFiniteDifferencesOnEveryComponent) {
  geom::Link link = catalog::parametric_trefoil(30);
  link.components.push_back(geom::regular_polygon(7));
  link.components[1].vertices(3, 2) += 0.3;  // make the second component uneven too
  link.components[1].closed = false;
  const Eigen::VectorXd x = flatten(link);
  auto f = [&](const Eigen::VectorXd& y) {
    geom::Link l = link;
    unflatten(y, l);
    return equilateral_energy(l, 1.7);
  };
  const auto fd = test::check_gradient(f, x, equilateral_gradient(link, 1.7));
  EXPECT_EQ(fd.compared, 3 * 37);
  EXPECT_LT(fd.max_error, 1e-7);
}

}  // namespace
}  // namespace taut::tighten
