#pragma once
// Walker's proximity penalty (§2.3, §4.5). For points x, y of the curve with a = x − y and τ the
// unit tangent at y, the normal distance ratio is N² = 1 − (a·τ)²/|a|² (20), the modified
// point-tangent radius R̃ = |a| / (2 N²) (22), the self-contact function S_c = 2 R̃ − 2d (26),
// the cut-off ψ(t) = t²/2 for t < 0 (27), and Q_p(x) = ∫ ψ(S_c(x, y)) ds(y) (28). Q_p is
// computed at every node by Gauss quadrature over the elements within 2d of it (67), found with
// the bounding-volume tree, and J_p = ∫ f Q_p,h ds (39), (69) with Q_p,h its P2 interpolant and f
// an optional nodal weight (1 by default).
//
// The gradient is the exact derivative of this discrete J_p with respect to the nodes. Walker's
// sensitivity (43) keeps the terms through x and through ds(x); the exact one also has the terms
// through y, τ(y) and ds(y) of the inner integral, so the line search and the gradient agree
// (docs/adsorb.md).

#include "taut/fem/p2_curve.hpp"

namespace taut::fem {

/// S_c(x, y) + 2d = |a|³ / (|a|² − (a·τ)²), and its derivatives with respect to a and τ.
struct ContactValue {
  double radius_sum;  ///< |a| / N² (infinite when a is parallel to τ)
  Vec3 d_a;           ///< derivative with respect to a = x − y
  Vec3 d_tau;         ///< derivative with respect to τ (unprojected)
};
ContactValue contact_value(const Vec3& a, const Vec3& tau);

struct ProximityResult {
  double energy = 0;              ///< J_p
  Eigen::VectorXd node_penalty;   ///< Q_p at each node
  Eigen::VectorXd gradient;       ///< dJ_p / dX (3n; empty unless asked for)
  long active_pairs = 0;          ///< (node, quadrature point) pairs with S_c < 0
};

/// Which derivative `gradient` holds: the exact one of the discrete J_p, or Walker's sensitivity
/// (43), which keeps only the terms through x and ds(x) (Q_p(x) differentiated in x alone).
enum class ProximityGradient { exact, walker };

/// J_p for tube radius d. weights (optional, one per node) is the f of (69).
ProximityResult proximity(const P2Curve& curve, double thickness, bool with_gradient,
                          const Eigen::VectorXd* weights = nullptr,
                          ProximityGradient kind = ProximityGradient::exact);

}  // namespace taut::fem
