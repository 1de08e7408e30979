#include "taut/relax/tangent_point.hpp"

#include <gtest/gtest.h>

#include <cmath>
#include <random>

#include "support/finite_difference.hpp"
#include "taut/catalog/builtin.hpp"
#include "taut/tighten/rigidity.hpp"

namespace taut::relax {
namespace {

// A trefoil, its vertices jittered so that no symmetry hides a wrong term.
geom::Link jittered(geom::Link link, double amount, unsigned seed) {
  std::mt19937 rng(seed);
  std::uniform_real_distribution<double> u(-amount, amount);
  for (auto& c : link.components)
    for (int i = 0; i < c.vertex_count(); ++i)
      for (int d = 0; d < 3; ++d) c.vertices(i, d) += u(rng);
  return link;
}

void expect_exact_gradient(const geom::Link& link, const TangentPointOptions& o) {
  Eigen::VectorXd g;
  const double e = tangent_point_energy(link, g, o);
  EXPECT_NEAR(e, tangent_point_energy(link, o), 1e-12 * e);
  const auto f = [&](const Eigen::VectorXd& x) {
    geom::Link moved = link;
    tighten::unflatten(x, moved);
    return tangent_point_energy(moved, o);
  };
  const auto r = test::check_gradient(f, tighten::flatten(link), g, 1e-6);
  EXPECT_EQ(r.compared, 3 * link.vertex_count());
  EXPECT_LT(r.max_error, 1e-6) << o.to_string();
}

TEST(TangentPoint, GradientIsExact) {
  const geom::Link trefoil = jittered(catalog::builtin_curve("trefoil:24"), 0.05, 1);
  expect_exact_gradient(trefoil, {});
  expect_exact_gradient(trefoil, {3.0, 6.0});  // other exponents
  expect_exact_gradient(jittered(catalog::builtin_curve("hopf:10"), 0.02, 2), {});  // across components
  geom::Link open = trefoil;
  open.components[0].closed = false;
  expect_exact_gradient(open, {});
}

TEST(TangentPoint, ScalesAsLambdaToTwoPlusAlphaMinusBetaAndIgnoresRigidMotions) {
  const geom::Link trefoil = jittered(catalog::builtin_curve("trefoil:30"), 0.05, 3);
  const double e = tangent_point_energy(trefoil);
  ASSERT_GT(e, 0);
  geom::Link big = trefoil;
  for (auto& c : big.components) c.vertices *= 3.0;
  EXPECT_NEAR(tangent_point_energy(big), std::pow(3.0, 2 + 2 - 4.5) * e, 1e-10 * e);
  geom::Link moved = trefoil;
  const Eigen::Matrix3d r = Eigen::AngleAxisd(0.7, Eigen::Vector3d(1, 2, 3).normalized()).toRotationMatrix();
  for (auto& c : moved.components)
    for (int i = 0; i < c.vertex_count(); ++i)
      c.vertices.row(i) = (r * c.vertex(i) + geom::Vec3(5, -1, 2)).transpose();
  EXPECT_NEAR(tangent_point_energy(moved), e, 1e-10 * e);
}

TEST(TangentPoint, RepelsStrandsThatApproach) {
  // Two unit squares, one above the other: the energy grows without bound as they close in.
  auto squares = [](double gap) {
    geom::Link l;
    for (const double z : {0.0, gap}) {
      geom::Component c;
      c.closed = true;
      c.vertices.resize(4, 3);
      c.vertices << 0, 0, z, 1, 0, z, 1, 1, z, 0, 1, z;
      l.components.push_back(c);
    }
    return l;
  };
  double last = 0;
  for (const double gap : {1.0, 0.3, 0.1, 0.03}) {
    const double e = tangent_point_energy(squares(gap));
    EXPECT_GT(e, last) << gap;
    last = e;
  }
  EXPECT_GT(last, 100 * tangent_point_energy(squares(1.0)));
  EXPECT_THROW(tangent_point_energy(squares(1.0), {2.0, 2.5}), std::invalid_argument);
}

}  // namespace
}  // namespace taut::relax
