#include "sqp/saddle_system.hpp"

#include <gtest/gtest.h>

#include <cmath>

#include "taut/fem/constraints.hpp"
#include "taut/surface/surface.hpp"

namespace taut::sqp {
namespace {

// A wavy closed curve just inside the sphere of radius 1.3, its element lengths 1 % short of the
// reference: both constraint residuals B and C are non-zero.
struct WavyCurveOnSphere {
  fem::P2Curve curve = fem::interpolate([](double t) {
    const double u = 2 * M_PI * t;
    return fem::Vec3(1.25 * std::cos(u), 1.25 * std::sin(u), 0.2 * std::sin(3 * u));
  }, 30, true);
  surface::Sphere sphere{fem::Vec3::Zero(), 1.3};
  Eigen::VectorXd length_residual = fem::element_lengths(curve) * (1 - 1 / 1.01);
  fem::ElementConstraint surface_rows = fem::surface_constraint(curve, sphere, true);
  SystemAssembly assembly;
  Forcing forcing;
  WavyCurveOnSphere() {
    forcing.bending_operator = &assembly.bending.assemble(curve);
    forcing.explicit_part = Eigen::VectorXd::LinSpaced(curve.x.size(), -1, 1).array().sin();
  }
};

double max_abs(const Eigen::VectorXd& v) { return v.lpNorm<Eigen::Infinity>(); }

TEST(SaddleSystem, EachPartMeetsItsConstraintRows) {
  WavyCurveOnSphere s;
  ASSERT_GT(max_abs(s.length_residual), 1e-4);
  ASSERT_GT(max_abs(s.surface_rows.values), 1e-3);
  const fem::SparseMatrix lengths = fem::length_jacobian(s.curve);
  const Linearization L = linearize(s.curve, s.forcing, lengths, s.length_residual, &s.surface_rows.jacobian,
                                    &s.surface_rows.values, Dirichlet{}, s.assembly);
  EXPECT_EQ(L.size(), 6 * s.curve.node_count() + 2 * s.curve.element_count());
  TrialLU lu;
  TrialSolver solver(L, lu);
  long factorizations = 0;
  const std::optional<Solution> sol = solver.solve(0.02, factorizations);
  ASSERT_TRUE(sol.has_value());
  EXPECT_EQ(factorizations, 1);
  // The correction part removes the linearized residuals; the energy part keeps them as they are.
  EXPECT_LT(max_abs(lengths * sol->correction_velocity + s.length_residual), 1e-10);
  EXPECT_LT(max_abs(s.surface_rows.jacobian * sol->correction_velocity + s.surface_rows.values), 1e-10);
  EXPECT_LT(max_abs(lengths * sol->energy_velocity), 1e-10);
  EXPECT_LT(max_abs(s.surface_rows.jacobian * sol->energy_velocity), 1e-10);
  EXPECT_GT(max_abs(sol->energy_velocity), 1e-3);  // the forcing moves the curve
  // A second-order correction for the same residuals is the correction part again.
  const Eigen::VectorXd again = solver.correction(s.length_residual, &s.surface_rows.values);
  EXPECT_LT(max_abs(again - sol->correction_velocity), 1e-12 * (1 + max_abs(again)));
}

TEST(SaddleSystem, PrescribedNodeMovesAsPrescribedAndNotByResponses) {
  WavyCurveOnSphere s;
  const fem::SparseMatrix lengths = fem::length_jacobian(s.curve);
  const Dirichlet pulled{0, fem::Vec3(0.1, -0.2, 0.3)};
  const Linearization L = linearize(s.curve, s.forcing, lengths, s.length_residual, nullptr, nullptr, pulled, s.assembly);
  EXPECT_EQ(L.size(), 6 * s.curve.node_count() + s.curve.element_count());
  TrialLU lu;
  TrialSolver solver(L, lu);
  EXPECT_EQ(solver.fixed_node(), 0);
  long factorizations = 0;
  const std::optional<Solution> sol = solver.solve(0.05, factorizations);
  ASSERT_TRUE(sol.has_value());
  EXPECT_LT((sol->energy_velocity.head<3>() - pulled.velocity).norm(), 1e-12);
  EXPECT_LT(sol->correction_velocity.head<3>().norm(), 1e-12);
  // The length rows hold for the free nodes, with node 0's velocity given.
  EXPECT_LT(max_abs(lengths * sol->correction_velocity + s.length_residual), 1e-10);
  const Eigen::MatrixXd force = Eigen::MatrixXd::Ones(3 * s.curve.node_count(), 2);
  const Eigen::MatrixXd response = solver.velocity_response(force);
  ASSERT_EQ(response.rows(), force.rows());
  EXPECT_LT(response.topRows(3).norm(), 1e-12);
  EXPECT_GT(response.bottomRows(response.rows() - 3).norm(), 1e-6);
}

}  // namespace
}  // namespace taut::sqp
