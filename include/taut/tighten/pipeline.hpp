#pragma once
// The tightening pipeline: the strategy that turns a start curve into a tight one, shared by the
// CLI, the atlas and any other caller. A Plan is a list of stages (a coarse start on every K-th
// vertex, refinement to a resolution, doublings back to the input's vertex counts), each a run of
// tighten() from where the last one ended; make_plan() chooses it from the curve unless the
// caller fixes it. The whole state of a run is a PipelineState, which run directories store as
// their checkpoint (run_directory.hpp), so that a resumed run repeats the uninterrupted one.

#include <functional>
#include <optional>
#include <string>
#include <vector>

#include "taut/geom/link.hpp"
#include "taut/relax/relax.hpp"
#include "taut/tighten/tighten.hpp"
#include "taut/topology/identify.hpp"

namespace taut::tighten {

/// polish: after the starts, the best one's curve resampled to at least `value` vertices per unit
/// ropelength (skipped where it has them already) and tightened once more.
enum class StageKind { plain, coarsen, refine, restore, polish };
const char* stage_kind_name(StageKind k);

struct Stage {
  StageKind kind = StageKind::plain;
  /// coarsen: K; refine: vertices per unit ropelength (0: the curve as it is); restore: the
  /// coarse vertex counts are doubled this many times (at most the input's).
  double value = 0;
  /// The start this stage belongs to (a plan may tighten several starts and keep the best) and
  /// that start's coarse K (1: none).
  int attempt = 0;
  int coarsen = 1;
};

/// What the caller fixes; everything left unset is chosen by make_plan() from the curve.
struct PipelineOptions {
  /// The options of every stage's tighten() (max_steps per stage, time_limit for the whole run).
  /// Its method is replaced by `method` or the automatic choice.
  TightenOptions tighten;
  /// The step direction; unset: Method::newton (SQP steps near critical, gradient steps before).
  std::optional<Method> method;
  /// A coarse start on every K-th vertex (1: none); unset: automatic (see make_plan).
  std::optional<int> coarsen;
  /// Refinement stages, vertices per unit ropelength (0: the curve as it is); empty: after a
  /// coarse start, doublings back to the input's vertex counts.
  std::vector<double> refine;
  /// CPU seconds of each stage (0: none; tighten.time_limit still ends the run).
  double stage_time_limit = 0;
  /// The result has at least this many vertices per unit ropelength (a polish stage refines the
  /// best start where it has fewer; 0: the input's counts). Unset: kMinimumResolution, unless
  /// refinement stages are given.
  std::optional<double> resolution;
  /// Relax the start first (relax/relax.hpp: the tangent-point flow, at the input's resolution);
  /// unset: where the start is rough (kRoughStart).
  std::optional<bool> relax;

  void validate() const;
  std::string to_string() const;
};

/// The relaxation a run began with (begin_pipeline).
struct RelaxRecord {
  bool done = false;
  int steps = 0;
  double ropelength_before = 0, ropelength_after = 0;  ///< Rop_p of the input and of the relaxed curve
  double cpu_seconds = 0;
};

/// The stages of a run and the options they run with: everything a resumed run needs to carry on
/// as the uninterrupted one would (it is stored in the checkpoint).
struct Plan {
  /// The stages of every start, one start after the other.
  std::vector<Stage> stages;
  TightenOptions tighten;  ///< with the chosen method
  int coarsen = 1;  ///< of the first start
  std::vector<int> input_counts;  ///< vertices per component of the input
  double stage_time_limit = 0;
  /// Why this plan, in words (summary.json's "strategy").
  std::string strategy;
  RelaxRecord relax;  ///< the relaxation the stages start from (none: done = false)
};

/// Below this residual a start counts as nearly critical: it is tightened as it is, since a
/// coarse start would throw away its shape.
constexpr double kNearlyCriticalResidual = 0.05;
/// The automatic coarse start aims at this many vertices per unit of the start's ropelength
/// (about one per unit of the tight ropelength: trefoil150 on every 5th vertex, fig8_180 on every 4th).
constexpr double kCoarseVerticesPerRopelength = 0.6;

/// From this many crossings on, the automatic plan tightens several coarse starts and keeps the
/// best: different coarse polygons settle in different critical configurations (7_2 from its DT
/// code: 65.01 from every 2nd, 3rd, 4th or 6th vertex, 64.10 from every 5th; 6_1: 57.69 from every
/// 2nd to 7th, 56.78 from every 8th), while the trefoil and figure-eight land in one.
constexpr int kMultiStartCrossings = 5;
/// The coarse starts then: K, its two coarser neighbours and one much coarser, 2K + 2.
std::vector<int> coarse_start_candidates(int k);

/// The automatic resolution of the result, vertices per unit ropelength: a drawing from a diagram
/// code (2.6 per unit for 7_2 from its DT code) is refined to it, the starts of ridgerunner's
/// examples (4.2-4.6 per unit) are not. Ropelengths of coarser polygons are not comparable: 7_2's
/// best start is 64.097 at 2.6 per unit and 63.914 at 8 (the atlas' resolution; table 63.8684).
constexpr double kMinimumResolution = 4;
/// The attempt index of the polish stage.
constexpr int kPolishAttempt = -1;
/// The share of a run's time limit (TightenOptions::time_limit) kept for the polish stage: the
/// starts stop at the rest, so that a run out of time still ends at the resolution it promises
/// (without it, 11 of the atlas's first 33 rows ended at 2.6 vertices per unit, their polish never
/// reached).
constexpr double kPolishShare = 0.25;

/// The plan for `input` (validated options). Automatic choices: Method::newton; a coarse start
/// where the start is far from critical (residual above kNearlyCriticalResidual) and every K-th
/// vertex keeps the knot type, K aimed at kCoarseVerticesPerRopelength of the start's Rop_p (at
/// most 1.5 times a tight ropelength estimated from the crossing number) — none when refinement
/// stages are given; the coarse_start_candidates from kMultiStartCrossings crossings on; curves with
/// vertex constraints run as they are; then a polish stage to kMinimumResolution. Throws
/// std::invalid_argument for a refused --coarsen.
Plan make_plan(const geom::Link& input, const PipelineOptions& options,
               const std::optional<topology::Identification>& type);

/// One finished stage.
struct StageRecord {
  Stage stage;
  int vertices = 0;
  double ropelength = 0, residual = 1;
  long steps = 0;  ///< the run's step count at the stage's end
  Termination termination = Termination::max_steps;
  std::string stop_test;
};

/// One start of a plan, tightened to its last stage.
struct AttemptRecord {
  int coarsen = 1;
  double ropelength = 0, residual = 1;
  long steps = 0;  ///< the run's step count at its end
  Termination termination = Termination::max_steps;
  std::optional<bool> type_preserved;  ///< unknown when either type is
};

/// Where a run is: its plan, the input, the curve and stage now, the method's memory and the log.
struct PipelineState {
  Plan plan;
  geom::Link input;  ///< as given (its type and vertex counts)
  geom::Link link;   ///< the curve now (at the current stage's resolution once it started)
  int stage = 0;
  bool stage_started = false;  ///< the current stage's curve is prepared and its counters set
  long stage_first_step = 0;
  double stage_first_cpu = 0;
  std::vector<StageRecord> records;
  TightenStart start;  ///< counters and method memory where the run carries on
  std::string log;     ///< log.csv so far, header included
  bool finished = false;
  std::string input_name;  ///< what the input was called (summary.json's "input")
  long checkpoint_every = 0;  ///< the run directory's checkpoint cadence, kept by a resume
  /// The starts finished so far, and the best of them (lowest Rop_p with the type kept).
  std::vector<AttemptRecord> attempts;
  int best_attempt = -1;
  geom::Link best_link;
};

/// A start is rough, and relaxed by default, when its Rop_p is above this many times the tight
/// ropelength estimated from its crossing number (16 + 7.3 c). Relaxed curves come to 1.2-1.6
/// times the tables' values, but a fair drawing needs no relaxing: 7_2's DT drawing (2.8x) tightens
/// to 63.977 as drawn and to 64.888 relaxed, 7_4's (2.7x) to 64.349 both ways (42 s against 69 s),
/// 4_1's (2.7x) to 42.146 both ways (3.7 s against 5.8 s). The catalog's curves and tightened
/// curves are not rough.
constexpr double kRoughStart = 4.0;

/// A fresh run's state: the input relaxed first where options.relax says so (unset: where it is
/// rough and free of vertex constraints), the plan made for the curve the stages start from
/// (make_plan) and the pipeline started (start_pipeline). The state's input is then the relaxed
/// curve (same type, same vertex counts), the plan records the relaxation, the run's initial
/// Rop_p is the input's.
/// `relax_progress` sees every step of the relaxation (frames for the report's player).
PipelineState begin_pipeline(const geom::Link& input, const PipelineOptions& options,
                             const std::optional<topology::Identification>& type,
                             const relax::RelaxCallback& relax_progress = {});

/// The header of log.csv, and its row for one step of stage `stage`.
const std::string& log_header();
std::string log_row(const TightenProgress& p, int stage);

/// A fresh run of `input` with plan `plan` (make_plan's, which checked its coarse starts): the log
/// begun (each start's coarse polygon is made when its first stage begins).
PipelineState start_pipeline(const geom::Link& input, Plan plan);

struct PipelineResult {
  TightenSummary summary;  ///< the last stage's (counters of the whole run)
  bool interrupted = false;
  std::optional<topology::Identification> type_initial, type_final;
  bool open = false;  ///< some component is open (its type is that of its direct closure)
};

/// Called after every accepted step with the stage index; false stops the run (interrupted).
using PipelineCallback = std::function<bool(const TightenProgress&, int stage)>;
/// Given the state to store: every `every` steps and when the run is interrupted.
struct CheckpointSink {
  long every = 0;
  std::function<void(const PipelineState&)> write;
};

/// Runs (or continues) the stages of `state` in place: state.link ends as the best start's tight
/// curve at unit thickness, state.finished unless interrupted; the summary's figures and contact
/// sets are that curve's, its counters the whole run's. Throws std::invalid_argument for a stage whose
/// resampling is refused or a curve tighten() refuses.
PipelineResult run_pipeline(PipelineState& state, const PipelineCallback& progress = {},
                            const CheckpointSink& checkpoints = {});

}  // namespace taut::tighten
