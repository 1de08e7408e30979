#pragma once
// The global radius of curvature of a P2 curve at its nodes (Walker Remark 8, eq. (73)):
//   ρ_G(x_i) = min( min_{j ≠ i} R_pt(x_i − x_j, τ_h(x_j)), 1 / |κ_h(x_i)| ),
// with R_pt the point-tangent radius (7), τ_h the tangent of the P2 curve at node j (the mean of
// the two one-sided tangents at an element end) and κ_h the weak curvature (bending.hpp).

#include "taut/fem/p2_curve.hpp"

namespace taut::fem {

/// Unit tangent of the curve at every node.
std::vector<Vec3> node_tangents(const P2Curve& curve);

/// ρ_G at every node. A tree over the nodes with bounding cones of their tangents cuts the
/// search for each node: R_pt(x − y, τ(y)) = |x − y| / (2 sin θ) is bounded below for a whole
/// subtree by its distance and the angles its chords can make with its tangents.
Eigen::VectorXd global_radius_of_curvature(const P2Curve& curve);

/// The smallest ρ_G over the nodes (the same value as the minimum of the above, faster: each
/// node's search stops at the smallest value found so far).
double min_global_radius_of_curvature(const P2Curve& curve);

/// The same by comparing every node with every other (quadratic); for tests.
Eigen::VectorXd global_radius_of_curvature_brute_force(const P2Curve& curve);

}  // namespace taut::fem
