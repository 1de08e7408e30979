#pragma once
// A convex quadratic programme with inequality constraints,
//
//     min ½ dᵀH d + gᵀd   subject to   Gᵀd ≥ r,
//
// by a primal-dual interior-point method (Mehrotra's predictor-corrector). It is the subproblem
// of the SQP step of `tighten --method newton` on finely resolved tight curves, where the struts
// near contact outnumber the coordinates: holding all of them as equalities leaves no motion,
// while as inequalities the ones that should separate do. Each iteration factorizes
// H + G W Gᵀ (W diagonal, positive), a matrix of the coordinates whose pattern is analysed once.

#include <Eigen/Core>
#include <Eigen/SparseCore>

namespace taut::tighten {

struct InequalityQpOptions {
  /// Stop when the mean complementarity λ·s/m and the residuals are below this, relative to
  /// |g|∞ · max(|r|∞, |d|∞) and to |g|∞, |r|∞ respectively.
  double tolerance = 1e-10;
  int max_iterations = 80;
};

enum class QpStatus { converged, not_positive_definite, not_converged };

struct InequalityQpResult {
  bool ok = false;            ///< status == converged
  QpStatus status = QpStatus::not_converged;
  Eigen::VectorXd d;          ///< the step
  Eigen::VectorXd lambda;     ///< multipliers (≥ 0), one per column of G
  int iterations = 0;
};

/// H symmetric positive definite (n×n, either triangle or both stored), G n×m.
InequalityQpResult solve_inequality_qp(const Eigen::SparseMatrix<double>& H, const Eigen::VectorXd& g,
                                       const Eigen::SparseMatrix<double>& G, const Eigen::VectorXd& r,
                                       const InequalityQpOptions& options = {});

}  // namespace taut::tighten
