#pragma once
// Ropelength minimisation by constrained gradient descent (Ashton et al. Algorithm 1): steps
// along the constrained gradient of length (the part of -grad Len that the struts and kinks
// allow), step size chosen by backtracking on the polygonal ropelength, thickness restored by
// rescaling (ropelength is scale-free), every accepted step certified an isotopy.
//
// Drift below the thickness is undone by Newton correction (§4.7) or rescaling; the first trial of
// each line search is a spectral (Barzilai-Borwein) step; f = Len + Eq with the optional
// equilateral term. Stages (coarse starts, refinement) are the pipeline's (pipeline.hpp).
// Not yet: open-curve end constraints, tau in the VB set (see issue 3).

#include <array>
#include <functional>
#include <string>

#include "taut/geom/link.hpp"
#include "taut/thickness/thickness.hpp"
#include "taut/tighten/newton.hpp"
#include "taut/tighten/nnls.hpp"
#include "taut/topology/isotopy.hpp"

namespace taut::tighten {

/// How a step's drift below the thickness is undone: a Newton step on the active struts and kinks
/// (Ashton et al. §4.7), or rescaling the whole curve (as in SONO).
enum class Correction { newton, rescale };
const char* correction_name(Correction c);

/// The step direction: the constrained gradient (Ashton et al.'s first-order method), or the
/// SQP step of newton.hpp on the loaded constraints, falling back on the gradient step when its
/// line search fails (issue 9).
enum class Method { gradient, newton };
const char* method_name(Method m);

struct TightenOptions {
  /// Stiffness tau >= 1: MinRad >= tau x thickness.
  double tau = 1.0;
  /// Converged: the residual |(-grad f)_I| / |grad f| is at most this (with contacts present) and,
  /// with plateau_window > 0, the ropelength fell by at most plateau_tolerance (relative) over
  /// the last plateau_window accepted steps. The residual alone flickers: a curve still falling
  /// by 2 % can show a residual below 1e-3 at one step (the (2,5) torus knot at 48.26).
  double stop_residual = 1e-3;
  long plateau_window = 100;
  double plateau_tolerance = 1e-5;
  /// Stop after this many accepted steps.
  long max_steps = 1'000'000;
  /// Stop after this much CPU time in seconds (0: no limit).
  double time_limit = 0;
  /// Struts and kinks within this relative distance of the thickness are active constraints.
  double active_tolerance = 1e-4;
  /// Vertices whose MinRad is within this relative distance of tau x thickness are kinks
  /// (constraints of the step); negative: active_tolerance. On finely sampled curves MinRad is
  /// stiff (its gradient grows like 1 / edge^2): with a few per cent here a 2700-vertex trefoil
  /// tightens where with 1e-4 every step collapses a nearly active vertex's MinRad and stalls.
  double kink_tolerance = -1.0;
  /// Largest and smallest vertex displacement of a step, relative to the thickness.
  double max_step = 1e-2;
  double min_step = 1e-7;
  /// Weight w of the equilateral penalty Eq (equilateral.hpp): the method minimises Len + Eq, which
  /// keeps the edges nearly equal so that CThi stays equal to Thi_p (0: off).
  double equilateral = 0.0;
  /// Undoing the drift of a step below the thickness (see Correction).
  Correction correction = Correction::newton;
  /// Newton correction stops when the thickness is within this relative distance of 1.
  double correction_tolerance = 1e-12;
  /// First trial step of each line search: the Barzilai-Borwein (spectral) step from the last two
  /// iterates and constrained gradients (true), or twice the last accepted step (false).
  bool spectral_steps = true;
  /// A trial is accepted when its merit (Len + Eq) / thickness is below the largest of the last
  /// this-many accepted merits (1: every step lowers the ropelength; more: a non-monotone search).
  int nonmonotone_memory = 1;
  /// Strut-free speed-up (Ashton et al. 4.8): the step direction at vertices that no strut or
  /// kink touches (rows of the rigidity matrix that are zero, with their neighbours) is
  /// multiplied by this factor, so that nearly straight free segments finish straightening at
  /// the pace of the loaded regions. 1: off. The residual is that of the unscaled direction.
  double free_boost = 1.0;
  /// Method::newton: the SQP step (its damping μ adapts from newton.damping: divided by 4 after
  /// a full step, multiplied by 4 after a shortened or failed one, within [1e-8, 1e4]), tried
  /// once the residual is below newton_switch_residual, whose
  /// full step may move a vertex by at most newton_max_step thicknesses. Curves with vertex
  /// constraints always take gradient steps.
  Method method = Method::gradient;
  NewtonStepOptions newton;
  double newton_max_step = 0.1;
  /// SQP steps are tried once the residual is below this (far from critical the Hessian of a
  /// few contacts says little, and the first-order steps are the better globalization).
  double newton_switch_residual = 0.01;
  /// Finely resolved tight curves have more struts and kinks near contact than coordinates; held
  /// as equalities they leave the step no motion. Once the listed constraints outnumber this
  /// times the coordinates, the SQP step takes all of them as inequalities (it sets
  /// newton.inequality: an interior-point QP) and is tried from residual newton_inequality_switch_residual on
  /// (their residual stays higher: many nearly dependent struts). 0: always; large: never.
  double newton_inequality_ratio = 0.6;
  double newton_inequality_switch_residual = 0.05;
  NnlsOptions nnls;
  topology::IsotopyOptions isotopy;

  void validate() const;
  std::string to_string() const;
};

enum class Termination { converged, max_steps, time_limit, stalled, interrupted };
const char* termination_name(Termination t);

/// Where a resumed run starts: the counters and the step size saved with a checkpoint. The curve
/// itself is the `link` passed to tighten(). Continuing from a checkpoint repeats exactly what the
/// uninterrupted run would have done (single-threaded runs are deterministic).
struct TightenStart {
  long steps = 0, certified_steps = 0, rejected_trials = 0, failed_solves = 0;
  long isotopy_refusals = 0;
  long failed_corrections = 0;
  double step_size = 0;  ///< 0: options.max_step
  double newton_damping = 0;  ///< μ of Method::newton; 0: options.newton.damping
  long newton_steps = 0;      ///< accepted steps that were SQP steps
  /// After a failed SQP step the next `newton_wait` steps are gradient steps; the wait doubles
  /// with each failure in a row (`newton_backoff`) up to 64 and resets after a success.
  int newton_wait = 0, newton_backoff = 1;
  double cpu_seconds = 0, wall_seconds = 0;
  double ropelength_initial = 0;  ///< 0: the ropelength of `link`
  /// The method's memory: positions and constrained gradient of the previous iterate (spectral
  /// step), the last accepted merits (Len + Eq) / thickness (non-monotone rule) and the constraints that carried
  /// load (NNLS warm start), as (kind, component, index, component, index) with kind 0 for a
  /// strut (edge pair) and 1 for a kink (vertex, side in the last field).
  std::vector<double> previous_positions, previous_direction, recent_merits;
  std::vector<std::array<int, 5>> loaded_constraints;
  /// Every constraint of the previous step, sorted (the warm start treats the others as new):
  /// part of the state, so that a resumed run solves exactly what the uninterrupted one did.
  std::vector<std::array<int, 5>> previous_constraints;
  /// The ropelength before each of the last plateau_window accepted steps (the plateau test).
  std::vector<double> recent_ropelengths;
};

struct TightenProgress {
  /// The curve after this step (not rescaled): what a checkpoint must save.
  const geom::Link* link = nullptr;
  /// Everything a resumed run needs besides *link: counters, step size and the method's memory
  /// after this step (see TightenStart). Set by tighten().
  const TightenStart* memory = nullptr;
  long step = 0;
  long certified_steps = 0, rejected_trials = 0;
  double ropelength_initial = 0;
  double cpu_seconds = 0, wall_seconds = 0;
  double length = 0, thickness = 0, ropelength = 0, residual = 1;
  int struts = 0, kinks = 0;
  double step_size = 0;  ///< largest vertex displacement of the step, relative to thickness
  int corrections = 0;    ///< Newton correction iterations this step took
  long failed_solves = 0, failed_corrections = 0;

  /// What a checkpoint must save, besides *link, to resume the run from here (*memory).
  TightenStart checkpoint() const;
};

struct TightenSummary {
  Termination termination = Termination::max_steps;
  /// Which test ended the run, in words (e.g. the residual and the fall over the window).
  std::string stop_test;
  /// certified_steps counts the isotopy certificates of accepted trials where they are issued (it
  /// equals steps unless the gate is broken); isotopy_refusals the trials the gate refused.
  long steps = 0, certified_steps = 0, rejected_trials = 0, failed_solves = 0;
  long isotopy_refusals = 0;
  long failed_corrections = 0;  ///< Newton corrections that failed (the step fell back on rescaling)
  long newton_steps = 0;        ///< accepted SQP steps (Method::newton)
  double ropelength_initial = 0, ropelength = 0, thickness = 0, residual = 1;
  int struts = 0, kinks = 0, vertices = 0;
  double cpu_seconds = 0, wall_seconds = 0;
  /// The final active constraints (at unit thickness) and their multipliers: strut
  /// compressions, then kink multipliers, in the order of the two lists.
  std::vector<thickness::CriticalPair> final_struts;
  std::vector<thickness::Kink> final_kinks;
  Eigen::VectorXd multipliers;
};

/// Copies the counters, clocks and initial ropelength of `s` into `to`, leaving its step size and
/// method memory alone: a run (or a refinement stage) that carries on from `s`.
void carry_counters(const TightenSummary& s, TightenStart& to);

/// Called after every accepted step; return false to stop (termination "interrupted").
using TightenCallback = std::function<bool(const TightenProgress&)>;

/// Tightens `link` in place. Throws std::invalid_argument for an invalid or self-intersecting
/// link or bad options; numerical trouble is reported in the summary, never thrown.
TightenSummary tighten(geom::Link& link, const TightenOptions& options,
                       const TightenCallback& callback = {}, const TightenStart& start = {});

}  // namespace taut::tighten
