#pragma once
// Walker's SQP method for elastic, self-avoiding curves bound to a surface (Algorithms 1 and 2,
// system (66), the schedule of §4.6):
//  step (1) pre-adsorption: descent on J_b + η₁ J_p + η_φ J_φ (68) under local inextensibility,
//           with a backtracking line search on that energy (and, for open curves, optionally
//           the far end pulled toward Γ with unit speed, §5.1.1);
//  step (2) the merit-function SQP on J_b + η₂ J_p under local inextensibility and surface
//           attachment, merit θ = A + ζ (‖B‖₁ + ‖C‖₁) (57), ζ raised to the multipliers' size
//           and reset every `zeta_reset` iterations, first trial step twice the last (capped).
// Every trial step solves (66) with a sparse LU factorization (KLU, sqp/trial_lu.hpp). The inner product a(·,·)
// is the L² one, m(V, Y).

#include <atomic>
#include <functional>
#include <string>

#include "taut/fem/p2_curve.hpp"
#include "taut/surface/surface.hpp"

namespace taut::sqp {

struct AdsorbOptions {
  /// Tube radius d of the proximity penalty (Walker §5.1: 0.2).
  double thickness = 0.2;
  /// Proximity weight η in step (1) and step (2) (Table 1: 10 / 100).
  double eta_pre = 10.0;
  double eta = 100.0;
  /// Weight η_φ and regularization ε₀ of the attraction J_φ in step (1) (Table 1).
  double eta_phi = 1.0;
  double eps0 = 0.01;
  /// Armijo parameter ξ of the line searches (Table 1: 0.2).
  double xi = 0.2;
  /// Largest and smallest step size β (Table 1: 0.03 / 1e-6 … 1e-10).
  double beta_max = 0.03;
  double beta_min = 1e-6;
  /// β_max of step (1) alone (0: beta_max).
  double pre_beta_max = 0;
  /// Use Walker's sensitivity (43) of J_p as its gradient (true) instead of the exact derivative
  /// of the discrete J_p (false). The equilibria differ: (43) leaves out the terms through the
  /// inner integral's points, about half the force, so the penalty acts like a weaker one.
  bool walker_sensitivity = false;
  /// Use the exact gradient of the discrete bending energy in the explicit part of the forcing
  /// (true; taut's addition) instead of Walker's sensitivity (42) alone. (42) is the continuous
  /// shape derivative; on the nodes it differs from the derivative of the discrete J_b by about
  /// half the force near an equilibrium, so the line search, which evaluates the discrete energy,
  /// then accepts only tiny steps. The semi-implicit bending term of (66) is unchanged.
  bool exact_bending_gradient = true;
  /// Step bound: a trial step may move no node farther than this fraction of the tube radius d
  /// (larger trials are halved like rejected ones), so no strand can pass through another
  /// between two evaluations of the penalty, and the linearized constraints stay meaningful
  /// when η_φ or η make the velocity large.
  double max_displacement = 0.5;
  /// Linearized constraints of (66): true solves b(q, V) = −B/β, c(μ, V) = −C/β, so each step
  /// removes the whole constraint error to first order (a Newton correction); false is Walker's
  /// b(q, V) = −B, c(μ, V) = −C, which removes the fraction β per step.
  bool newton_constraints = true;
  /// Heavy-ball momentum (taut's addition), both steps, with hard self-contact only: the first
  /// trial of an iteration adds this fraction of the last accepted displacement; when that trial
  /// is refused, the same β is tried without it before β is halved. Gradient steps bounded by
  /// β_max crawl along the long valleys of the reconfiguring scenes (genus2: 1777 iterations
  /// without, 353 with). 0 disables it. With the penalty alone it is off: a carried displacement
  /// can push strands through the penalty's explicit barrier (the sphere coil overlapped).
  double momentum = 0.95;
  /// Step (1) ends once every node is within this distance of Γ.
  double pre_tolerance = 0.05;
  /// Step (2) is not started (termination not_near_surface) when after step (1) a node is farther
  /// than this from Γ: the linearized attachment constraint means nothing so far away.
  double max_start_distance = 1.0;
  /// Pull the far end of an open curve toward Γ during step (1) (§5.1.1).
  bool pull_far_end = false;
  /// Iteration limits of the two steps.
  int max_pre_iterations = 3000;
  int max_iterations = 3000;
  /// ζ is reset to 0 every this many iterations of step (2).
  int zeta_reset = 100;
  /// Step (2) also ends when, over the last `stall_window` iterations, the merit fell by less
  /// than this fraction of its value and the constraints are below `constraint_tolerance`
  /// (0 disables; Walker stops only on β < β_min).
  double stall_tolerance = 1e-6;
  /// The same for step (1) (Walker stops it "once the curve is sufficiently close to Γ, or the
  /// step-size is too small"). Stopping it early, farther from Γ, makes step (2)'s first Newton
  /// corrections large and poorly determined.
  double pre_stall_tolerance = 1e-6;
  int stall_window = 20;
  /// While the line search of step (2) accepts only steps at or below β_max / crawl_step_ratio,
  /// the stall rule looks at the last `crawl_window` iterations instead of `stall_window`
  /// (taut's addition; 0 disables). Near a minimum the velocity of (66) stops being a descent
  /// direction except at such tiny steps (its implicit bending operator is indefinite), and the
  /// crawl that follows changes the energy by about 1e-7 of itself over the whole stall window.
  int crawl_window = 3;
  double crawl_step_ratio = 1024;
  double constraint_tolerance = 1e-6;
  /// Overlap control (taut's addition). Walker's penalty is soft: with Table 1's η the tubes of
  /// the converged scenes overlap by 10-20 %, and raising η enough to stop that makes the
  /// (explicit) penalty force stiff. Instead, when step (2) has converged but the shortest
  /// doubly-critical chord is below (1 − max_overlap) · 2d, the penalty is applied to a slightly
  /// thicker tube, d_p = d + margin, the margin raised by the shortfall, and step (2) continues
  /// (at most max_margin · d of margin). 0 disables.
  double max_overlap = 0.03;
  double max_margin = 0.5;
  /// After step (2), Newton steps onto B = 0, C = 0 (minimum-norm corrections), so the reported
  /// constraint errors are those of the computed minimizer rather than of the last SQP iterate.
  bool final_projection = true;
  /// Hard self-contact (taut's addition; Walker §5.3.1 proposes it): every trial step of both
  /// steps also keeps the closest points of element pairs at least πd apart along the curve at
  /// least 2d apart (linearized, with contact forces found by an active-set method, and the
  /// violation in the merit), so strands cannot pass through each other or overlap, whatever
  /// the penalty's weight. The penalty stays (it acts where the tube bends back on itself).
  /// false: Walker's penalty alone (with the overlap control). Not used by relax().
  bool hard_contact = true;
  /// With hard_contact false: once step (2) with the penalty alone has ended, it continues from
  /// that curve with hard self-contact until it ends again (taut's addition; the sphere-coil
  /// scene). Where hard contacts from the start jam (a dense coil still being wound) the penalty
  /// winds it, overlapping, and the contacts then push the strands 2d apart.
  bool contact_after_penalty = false;
  /// With hard_contact false: hard contacts at this fraction of the tube radius (0 < f < 1) keep
  /// strands from passing through each other while the penalty alone spaces them (0: none).
  double guard_contact = 0;
  /// A trial step is accepted only when the motion of the P2 curve is certified free of strand
  /// passages: its polygon through `isotopy_samples` points per element, by
  /// topology::certify_isotopy with the margin of twice fem::chord_deviation_bound (every arc stays
  /// that close to its chord all along), so the knot type cannot change whatever the penalty's weight
  /// (0: no check; the default, as hard contacts already keep strands 2d apart). The penalty
  /// alone lets strands pass where bending gains more than it costs. Both steps and relax().
  int isotopy_samples = 0;

  /// Throws std::invalid_argument naming the first bad field.
  void validate() const;
  std::string to_string() const;
};

/// One accepted iteration, for progress lines and log.csv.
struct AdsorbIteration {
  int stage = 1;  ///< 1 or 2 (step of the schedule); 0 for relax()
  int iteration = 0;
  double bending = 0, proximity = 0, attraction = 0;
  double b_inf = 0, c_inf = 0;
  double step = 0, zeta = 0;
  const fem::P2Curve* curve = nullptr;  ///< the curve after this iteration
};

enum class AdsorbTermination {
  converged,         ///< the energy stalled with the constraints met (or step (1) got near Γ)
  step_too_small,    ///< Walker's stop: the line search needed β < β_min
  max_iterations,
  interrupted,       ///< the progress callback or the stop flag asked to stop
  solver_failed,     ///< a singular saddle-point system
  not_near_surface,  ///< after step (1) some node is farther than max_start_distance from Γ
};
const char* termination_name(AdsorbTermination t);

struct AdsorbSummary {
  AdsorbTermination termination = AdsorbTermination::max_iterations;
  AdsorbTermination pre_termination = AdsorbTermination::max_iterations;
  int iterations_step1 = 0, iterations_step2 = 0;
  int iterations_step2_hard = 0;  ///< of iterations_step2, those after the penalty (contact_after_penalty)
  double bending_energy = 0, proximity_energy = 0;
  double b_inf = 0, c_inf = 0;          ///< (74) at the end
  double b_inf_sqp = 0, c_inf_sqp = 0;  ///< at the last SQP iterate (before the projection)
  double pre_phi_max = 0;               ///< max node |φ| when step (1) ended
  double penalty_thickness = 0;         ///< d_p of the penalty at the end (d + margin)
  double min_self_distance = 0;         ///< shortest doubly-critical chord at the end
  long factorizations = 0;
};

/// The shortest doubly-critical chord of the curve (sampled finely as a polygon), or +inf when
/// it has none.
double min_self_distance(const fem::P2Curve& curve);

/// Called after every accepted iteration; return false to stop (Ctrl-C).
using AdsorbProgress = std::function<bool(const AdsorbIteration&)>;

/// Runs the schedule on `curve` (changed in place). The reference lengths of the local
/// inextensibility constraint are those of the curve as given. `stop` (set by a signal handler,
/// say) is read before every trial step, so that a long line search ends promptly too: the run
/// ends "interrupted" with the curve of the last accepted iteration.
AdsorbSummary adsorb(fem::P2Curve& curve, const surface::Surface& surface, const AdsorbOptions& options,
                     const AdsorbProgress& progress = {}, const std::atomic<bool>* stop = nullptr);

/// Walker's step-(1) descent without a surface (§4.6 step (1), §4.7): minimizes J_b + η J̃_p
/// (69), (71), with `weights` the nodal f of J̃_p (nullptr: f = 1), under the local length
/// constraint with the given reference lengths, until the energy stalls (options' stall rule),
/// the line search fails, or options.max_iterations. Uses options' thickness, steps and limits.
struct RelaxSummary {
  AdsorbTermination termination = AdsorbTermination::max_iterations;
  int iterations = 0;
  double energy = 0;
  double b_inf = 0;
  long factorizations = 0;
};
RelaxSummary relax(fem::P2Curve& curve, const Eigen::VectorXd& reference, const AdsorbOptions& options,
                   double eta, const Eigen::VectorXd* weights = nullptr, const AdsorbProgress& progress = {});

}  // namespace taut::sqp
