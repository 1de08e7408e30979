#pragma once
// The second-order step of `tighten --method newton` (issue 9; Ashton et al. §6 names it): an SQP
// step on the constraints that carry load. With the multipliers Λ of the constrained gradient,
// the Lagrangian is L = Len − Σ_k Λ_k (c_k − target_k) over the loaded struts (c = d(p,q)/2,
// target 1) and kinks (c = MinRad, target τ); the step d solves
//
//     [ ∇²L + μI    G  ] [ d ]   [ −∇Len          ]
//     [   Gᵀ      −δI  ] [ ν ] = [ max(target − c, 0) ]   G = [∇c_k],
//
// with μ a Levenberg–Marquardt damping (the Hessian is only semi-definite: rigid motions and
// slides along straight runs cost nothing) and δ a tiny dual regularization (tight knots have
// many nearly dependent struts). Each constraint's Hessian lives on its 4 or 3 vertices (at most
// 12×12); they are differences of the exact gradients (segment_distance, minrad), the length
// Hessian is exact.
//
// With `inequality` the step is instead the QP min ½ dᵀ(∇²L + μI)d + ∇Lenᵀd subject to
// c_k + ∇c_kᵀd ≥ target_k for every listed constraint (inequality_qp.hpp): on finely resolved
// tight curves the struts near contact outnumber the coordinates, and as equalities they would
// leave no motion.

#include <Eigen/Core>
#include <Eigen/SparseCore>
#include <vector>

#include "taut/geom/link.hpp"
#include "taut/thickness/thickness.hpp"

namespace taut::tighten {

/// ∇² |p − q| over (p0, p1, q0, q1) for the closest points of two segments (12×12), by central
/// differences of the exact gradient with step `h` (relative to the segments' size).
Eigen::Matrix<double, 12, 12> segment_distance_hessian(const geom::Vec3& p0, const geom::Vec3& p1,
                                                       const geom::Vec3& q0, const geom::Vec3& q1,
                                                       double h = 1e-6);

/// ∇² MinRad± over (prev, v, next) (9×9; side +1 for MinRad+, −1 for MinRad−), likewise.
Eigen::Matrix<double, 9, 9> minrad_hessian(const geom::Vec3& prev, const geom::Vec3& v, const geom::Vec3& next,
                                           int side, double h = 1e-6);

/// ∇² Len of the whole link (exact: each edge e contributes (I − t tᵀ)/|e| in ± blocks), flattened.
Eigen::SparseMatrix<double> length_hessian(const geom::Link& link);

struct NewtonStepOptions {
  /// μ: added to the Hessian's diagonal, relative to 1 / (mean edge length), the Hessian's scale.
  double damping = 1e-2;
  /// δ of the dual block, relative to the same scale.
  double dual_regularization = 1e-10;
  /// Constraints whose multiplier is below this fraction of the largest carry no load and are
  /// left out (the gradient step lets them separate).
  double load_threshold = 1e-8;
  /// Stiffness τ: the target of the kinks' MinRad (at unit thickness).
  double tau = 1.0;
  /// Active constraints without load that the linearized step takes more than this below their
  /// target join the step's equality set, and it is solved again, at most `rounds` times.
  double violation_tolerance = 1e-9;
  int rounds = 4;
  /// true: the step solves the QP with every listed constraint as an inequality
  /// (inequality_qp.hpp); false: the loaded ones as equalities, as above. tighten() sets it
  /// from TightenOptions::newton_inequality_ratio.
  bool inequality = false;
};

struct NewtonStep {
  bool ok = false;               ///< false: the system could not be factorized
  Eigen::VectorXd direction;     ///< d, flattened
  Eigen::VectorXd multipliers;   ///< −ν: the new multipliers of the loaded constraints
  int loaded = 0;                ///< constraints kept in the step
};

/// The SQP step at a curve of unit thickness with its active struts and kinks and their
/// multipliers from the constrained gradient; `gradient` is ∇Len (flattened).
NewtonStep newton_step(const geom::Link& link, const std::vector<thickness::CriticalPair>& struts,
                       const std::vector<thickness::Kink>& kinks, const Eigen::VectorXd& multipliers,
                       const Eigen::VectorXd& gradient, const NewtonStepOptions& options = {});

}  // namespace taut::tighten
