#pragma once
// Walker's constraints with piecewise-constant multipliers, one value per element:
//  - local inextensibility (44), (58): B_j = |E_j| − |E_j^0|, with b(q, V) its derivative (45);
//  - surface attachment (47), (59): C_j = ∫_{E_j} φ ds, with c(λ, V) its derivative (48);
// and the regularized attraction J_φ = ∫ sqrt(ε0² + φ²) ds of the pre-adsorption step (68).

#include "taut/fem/assembly.hpp"
#include "taut/surface/surface.hpp"

namespace taut::fem {

/// Rows of the element lengths' derivatives: (N x 3n), row j = d|E_j| / dX.
SparseMatrix length_jacobian(const P2Curve& curve);

struct ElementConstraint {
  Eigen::VectorXd values;   ///< one per element
  SparseMatrix jacobian;    ///< N x 3n (empty unless asked for)
};

/// C_j = ∫_{E_j} φ ds with φ the signed distance to the closest point (Surface::signed_distance)
/// and, when asked, its derivative.
ElementConstraint surface_constraint(const P2Curve& curve, const surface::Surface& surface,
                                     bool with_jacobian);

/// J_φ = ∫ sqrt(ε0² + φ²) ds; adds its gradient to *gradient when given.
double surface_attraction(const P2Curve& curve, const surface::Surface& surface, double eps0,
                          Eigen::VectorXd* gradient);

/// ‖v‖_1 and ‖v‖_∞ of a residual vector (58), (59), (74).
inline double l1_norm(const Eigen::VectorXd& v) { return v.lpNorm<1>(); }
inline double linf_norm(const Eigen::VectorXd& v) { return v.size() ? v.lpNorm<Eigen::Infinity>() : 0.0; }

}  // namespace taut::fem
