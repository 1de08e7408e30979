#pragma once
// The fractional Sobolev inner product that preconditions the tangent-point energy's gradient
// (Yu, Schumacher, Crane 2021, §5): for the energy's order s = (beta - 1) / alpha and
// sigma = s - 1, on scalar vertex values u,
//
//   <u, u>_A = sum over edges I, J sharing no vertex of
//                w_IJ |D_I u - D_J u|^2  +  w_IJ k(x_I, x_J, T_I) |u_I - u_J|^2,
//   w_IJ = l_I l_J / |x_I - x_J|^(2 sigma + 1),   k = |T_I x (x_I - x_J)|^2 / |x_I - x_J|^4,
//
// with D_I u the derivative of u along edge I, u_I its mean on I and x_I the edge's midpoint:
// the W^(sigma,2) seminorm of the derivative (the high-order term) and a low-order term that
// makes A definite on everything but the constants. A vector field is preconditioned coordinate
// by coordinate with the same A. Dense: O(E^2) to assemble, O(V^3) to factor.

#include <Eigen/Core>
#include <functional>
#include <vector>

#include "taut/geom/link.hpp"
#include "taut/relax/tangent_point.hpp"

namespace taut::relax {

/// A (V x V, vertices stacked component after component), symmetric positive semidefinite with
/// the constants as its kernel.
Eigen::MatrixXd sobolev_matrix(const geom::Link& link, const TangentPointOptions& options = {});

/// A V x V matrix applied to each coordinate of a field stacked as (x0, y0, z0, x1, ...) (3V).
Eigen::VectorXd apply_per_coordinate(const Eigen::MatrixXd& m, const Eigen::VectorXd& field);

/// The field with each coordinate's mean removed (the barycentre's motion).
Eigen::VectorXd mean_free(Eigen::VectorXd field);

/// M^-1 f made tangent to the constraints whose gradients are `rows` (C d = 0), M-orthogonally:
/// d = M^-1 f - Y lambda with Y = M^-1 C^t and (C Y) lambda = C M^-1 f (least squares where the
/// rows are dependent). `solve` applies M^-1.
Eigen::VectorXd constrained_solve(const std::function<Eigen::VectorXd(const Eigen::VectorXd&)>& solve,
                                  const Eigen::VectorXd& f, const std::vector<Eigen::VectorXd>& rows);

/// The inverse G of A on mean-free fields (V x V): G f is the mean-free u with A u = f, for
/// every mean-free f. One Cholesky factorization of A + c 1 1^t (definite: A's kernel is the
/// constants) and its inverse; O(V^3).
Eigen::MatrixXd sobolev_inverse(const Eigen::MatrixXd& a);

/// constrained_solve for the rows of every edge's length, with M^-1 a dense V x V matrix G applied
/// coordinate by coordinate (sobolev_inverse, or the identity for L2 on mean-free fields):
/// the rows' Schur complement C G C^t is (Delta G Delta^t) o (t_I . t_J), Delta the edges'
/// incidence matrix, so it costs O(E^2) lookups in G and one O(E^3) factorization, not E solves.
/// `f` must be mean-free in each coordinate.
Eigen::VectorXd solve_keeping_edge_lengths(const Eigen::MatrixXd& inverse, const geom::Link& link,
                                           const Eigen::VectorXd& f);

/// The Sobolev gradient: the field g (3V, stacked as the energy's gradient) with
/// <g, v>_A = <differential, v> for every v that keeps the barycentre and, to first order, the
/// total length, and that itself keeps them. `length_gradient` is the total length's gradient.
/// Through sobolev_inverse, as the flow computes it.
Eigen::VectorXd sobolev_gradient(const Eigen::MatrixXd& a, const Eigen::VectorXd& differential,
                                 const Eigen::VectorXd& length_gradient);

}  // namespace taut::relax
