#include "taut/fem/constraints.hpp"

#include <gtest/gtest.h>

#include <cmath>
#include <random>

#include "support/finite_difference.hpp"

namespace taut::fem {
namespace {

P2Curve wavy_curve(bool closed) {
  P2Curve c = interpolate([](double t) {
    const double u = 2 * M_PI * t;
    return Vec3(1.2 * std::cos(u), 1.1 * std::sin(u), 0.5 * std::sin(3 * u));
  }, 12, closed);
  std::mt19937 rng(7);
  std::normal_distribution<double> n(0, 0.02);
  for (int i = 0; i < c.x.size(); ++i) c.x[i] += n(rng);
  return c;
}

// Each row of a Jacobian against central differences of the element values.
test::FdResult check_rows(const P2Curve& c, const SparseMatrix& jac,
                          const std::function<Eigen::VectorXd(const P2Curve&)>& values) {
  test::FdResult total;
  const Eigen::MatrixXd dense(jac);
  for (int j = 0; j < c.element_count(); ++j) {
    auto f = [&](const Eigen::VectorXd& x) {
      P2Curve d = c;
      d.x = x;
      return values(d)[j];
    };
    const test::FdResult r = test::check_gradient(f, c.x, dense.row(j).transpose());
    total.compared += r.compared;
    total.max_error = std::max(total.max_error, r.max_error);
  }
  return total;
}

TEST(Constraints, LengthJacobian) {
  for (bool closed : {false, true}) {
    const P2Curve c = wavy_curve(closed);
    const auto r = check_rows(c, length_jacobian(c), [](const P2Curve& d) { return element_lengths(d); });
    EXPECT_EQ(r.compared, c.element_count() * c.x.size());
    EXPECT_LT(r.max_error, 1e-8);
  }
}

TEST(Constraints, SurfaceConstraintJacobian) {
  const surface::Sphere sphere(Vec3::Zero(), 1.3);
  const auto cube = surface::rounded_cube();
  for (const surface::Surface* s : std::vector<const surface::Surface*>{&sphere, cube.get()}) {
    const P2Curve c = wavy_curve(true);
    const ElementConstraint ec = surface_constraint(c, *s, true);
    const auto r = check_rows(c, ec.jacobian, [s](const P2Curve& d) { return surface_constraint(d, *s, false).values; });
    EXPECT_EQ(r.compared, c.element_count() * c.x.size());
    EXPECT_LT(r.max_error, 1e-6) << s->name();
  }
}

TEST(Constraints, SurfaceConstraintVanishesOnTheSurface) {
  const surface::Sphere sphere(Vec3::Zero(), 2.0);
  const P2Curve c = interpolate([](double t) {
    const double u = 2 * M_PI * t;
    const Vec3 p(std::cos(u), std::sin(u), 0.6 * std::sin(2 * u));
    return Vec3(2.0 * p.normalized());
  }, 50, true);
  // Nodes on the sphere; between nodes the quadratic pieces leave it by O(h³).
  EXPECT_LT(linf_norm(surface_constraint(c, sphere, false).values), 1e-5);
}

TEST(Constraints, AttractionGradient) {
  const surface::Sphere sphere(Vec3(0.1, 0, 0), 1.0);
  const P2Curve c = wavy_curve(false);
  Eigen::VectorXd g = Eigen::VectorXd::Zero(c.x.size());
  surface_attraction(c, sphere, 0.05, &g);
  const auto r = test::check_gradient([&](const Eigen::VectorXd& x) {
    P2Curve d = c;
    d.x = x;
    return surface_attraction(d, sphere, 0.05, nullptr);
  }, c.x, g);
  EXPECT_EQ(r.compared, c.x.size());
  EXPECT_LT(r.max_error, 1e-7);
}

}  // namespace
}  // namespace taut::fem
