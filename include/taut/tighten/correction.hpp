#pragma once
// Error correction (Ashton et al. §4.7): after a step along the constrained gradient the struts
// and kinks have drifted below the thickness by O(step^2). A Newton step moves the vertices by
// the minimum-norm W with A^T W = C, where C is the wanted change of each constraint (d/2 and
// MinRad^{+-}/tau back to the target) and A the rigidity matrix: W = A (A^T A + mu I)^{-1} C,
// factorised with CHOLMOD. Unlike rescaling, it pulls every active strut to the target, so the
// strut set stays put and the ropelength pays only for the struts that actually drifted.

#include <Eigen/SparseCore>
#include <string>
#include <vector>

#include "taut/geom/link.hpp"
#include "taut/thickness/thickness.hpp"
#include "taut/tighten/nnls.hpp"

namespace taut::tighten {

struct CorrectionOptions {
  /// Thickness to restore: every strut half-length d/2 and every MinRad^{+-}/tau below it is
  /// pushed back to it.
  double target = 1.0;
  /// Constraints within this relative distance above the target are held where they are (to first
  /// order), so that pushing one strut out does not pull its neighbours in.
  double contact_tolerance = 1e-4;
  /// The kink set's tolerance of the measurements (negative: contact_tolerance), as in
  /// ThicknessOptions::kink_tolerance; the tightener passes its own, since it reuses the report.
  double kink_tolerance = -1.0;
  /// Newton iterations at most; each re-measures the polygon (so new contacts join in).
  int max_iterations = 4;
  /// Done when the thickness is within this relative distance below the target.
  double tolerance = 1e-10;
  /// Tikhonov weight on A^T A with unit columns: keeps it positive definite when the constraints
  /// are dependent (more struts than the vertices can satisfy independently).
  double regularization = 1e-10;

  void validate() const;
};

struct CorrectionResult {
  /// False when no iteration reduced the error (the link is then unchanged).
  bool ok = false;
  int iterations = 0;
  /// Relative shortfall of min(Thi_p, MinRad / tau) below the target, before and after.
  double error_before = 0, error_after = 0;
  /// The measurement of the returned polygon (contact sets relative to the target).
  thickness::ThicknessReport report;
  std::string failure;
};

/// Newton correction of `link` in place towards thickness options.target at stiffness tau.
/// `measured`, if given, is the measurement of `link` with contact sets at options.target (it saves
/// the first measurement). Throws std::invalid_argument for bad options only.
CorrectionResult newton_correction(geom::Link& link, double tau,
                                   const CorrectionOptions& options = {},
                                   const thickness::ThicknessReport* measured = nullptr);

/// The constraints and the factorised normal matrix of the constrained gradient's NNLS at the start
/// of a step: A (unscaled columns: struts, then kinks), the column scale D and the factor of
/// (A_F D)^T (A_F D) + mu I on the loaded (free) columns F.
struct StepSystem {
  const Eigen::SparseMatrix<double>* A = nullptr;
  const std::vector<thickness::CriticalPair>* struts = nullptr;
  const std::vector<thickness::Kink>* kinks = nullptr;
  const NnlsResult* nnls = nullptr;
};

/// Chord Newton steps after a step along the constrained gradient: the loaded struts and kinks are
/// exactly the constraints the step kept tangent, so they drift by O(step^2); the minimum-norm
/// W = A_F D ((A_F D)^T (A_F D) + mu I)^{-1} D c corrects for their drift with the factorisation the NNLS already has (no
/// new factorisation). Returns the number of iterations taken (0 when there is no factor).
int chord_correction(geom::Link& link, const StepSystem& system, double tau, double target,
                     int max_iterations = 2, double tolerance = 1e-12);

}  // namespace taut::tighten
