#include "taut/tighten/pipeline.hpp"

#include <fmt/format.h>
#include <fmt/ranges.h>

#include <algorithm>
#include <cmath>
#include <ctime>
#include <stdexcept>

#include "taut/relax/relax.hpp"
#include "taut/tighten/stage_curves.hpp"
#include "taut/topology/type_check.hpp"

namespace taut::tighten {
namespace {

std::vector<int> vertex_counts(const geom::Link& link) {
  std::vector<int> counts;
  for (const auto& c : link.components) counts.push_back(c.vertex_count());
  return counts;
}

// The stages of a plan with coarse start K and refinement rates: the coarse start, then the
// refinement stages or, without them, doublings back to the input's resolution (each small
// enough for the tube check).
std::vector<Stage> stages_of(int coarsen, const std::vector<double>& refine, int attempt = 0) {
  std::vector<Stage> stages;
  auto add = [&](StageKind kind, double value) { stages.push_back({kind, value, attempt, coarsen}); };
  if (coarsen > 1) add(StageKind::coarsen, coarsen);
  for (const double rate : refine) add(StageKind::refine, rate);
  if (refine.empty() && coarsen <= 1) add(StageKind::plain, 0);
  if (refine.empty() && coarsen > 1)
    for (int j = 1; (1 << (j - 1)) < coarsen; ++j) add(StageKind::restore, j);
  return stages;
}

// A rough guess of the tight ropelength from the crossing number (the atlas: 32.7 at 3 crossings,
// 63.9 for 7_2, about 90 at 10), to cap the ropelength of a start drawn far from tight.
double tight_ropelength_guess(int crossings) { return 16 + 7.3 * crossings; }

int crossing_number(const std::optional<topology::Identification>& type) {
  if (!type) return 0;
  return type->candidates.empty() ? type->crossings : type->candidates.front().crossings;
}

// The residual and ropelength of the start as tighten() sees them (no step taken).
TightenSummary measure_start(const geom::Link& input, const TightenOptions& options) {
  geom::Link copy = input;
  TightenOptions o = options;
  o.max_steps = 0;
  o.time_limit = 0;
  return tighten(copy, o);
}

// The automatic coarse start: K aimed at kCoarseVerticesPerRopelength, lowered until every K-th
// vertex keeps the type; 1 when none does or the start is nearly critical.
int automatic_coarsening(const geom::Link& input, const TightenOptions& options,
                         const std::optional<topology::Identification>& type, std::string& why) {
  const TightenSummary start = measure_start(input, options);
  if (start.residual <= kNearlyCriticalResidual) {
    why = fmt::format("the start is nearly critical (residual {:.3g}): no coarse start", start.residual);
    return 1;
  }
  const int crossings = crossing_number(type);
  const double reference = crossings > 0 ? std::min(start.ropelength_initial, 1.5 * tight_ropelength_guess(crossings))
                                         : start.ropelength_initial;
  const double wanted = kCoarseVerticesPerRopelength * reference;
  const int k0 = static_cast<int>(std::lround(input.vertex_count() / std::max(wanted, 1.0)));
  for (int k = k0; k >= 2; --k) {
    try {
      coarsened(input, k, type);
      why = fmt::format("coarse start on every {}th vertex (aimed at {:.0f} vertices: {} per unit of the "
                        "start's Rop_p {:.4g}{})",
                        k, wanted, kCoarseVerticesPerRopelength, start.ropelength_initial,
                        reference < start.ropelength_initial ? fmt::format(", capped at {:.4g}", reference) : "");
      return k;
    } catch (const std::invalid_argument&) {
    }
  }
  why = k0 >= 2 ? "no coarse start keeps the knot type" : "the start is coarse already: no coarse start";
  return 1;
}

bool first_of_attempt(const PipelineState& st, int stage) {
  return stage == 0 || st.plan.stages[static_cast<size_t>(stage - 1)].attempt !=
                           st.plan.stages[static_cast<size_t>(stage)].attempt;
}

bool last_of_attempt(const PipelineState& st, int stage) {
  return stage + 1 == static_cast<int>(st.plan.stages.size()) ||
         st.plan.stages[static_cast<size_t>(stage + 1)].attempt != st.plan.stages[static_cast<size_t>(stage)].attempt;
}

// The options a stage runs with: its step and CPU budgets; only the last stage, whose end is the
// run's result, must pass the plateau test (an earlier one only has to be near critical).
// Whether the plan ends with a polish stage.
bool has_polish(const Plan& plan) { return !plan.stages.empty() && plan.stages.back().kind == StageKind::polish; }

// The CPU time by which the stage must end: the run's time limit, less the polish stage's share for
// the stages before it (0: none).
double stage_cpu_limit(const PipelineState& st) {
  const double limit = st.plan.tighten.time_limit;
  const bool polish = st.plan.stages[static_cast<size_t>(st.stage)].kind == StageKind::polish;
  return limit > 0 && has_polish(st.plan) && !polish ? (1 - kPolishShare) * limit : limit;
}

TightenOptions stage_options(const PipelineState& st) {
  TightenOptions o = st.plan.tighten;
  o.time_limit = stage_cpu_limit(st);
  o.max_steps = st.stage_first_step + st.plan.tighten.max_steps;  // max_steps is per stage
  if (st.plan.stage_time_limit > 0) {
    const double stage_end = st.stage_first_cpu + st.plan.stage_time_limit;
    o.time_limit = o.time_limit > 0 ? std::min(o.time_limit, stage_end) : stage_end;
  }
  if (!last_of_attempt(st, st.stage)) o.plateau_window = 0;
  return o;
}

// The curve stage `st.stage` starts from: a start begins from the input (every K-th vertex of it for a
// coarse start), a later stage from where the last one ended.
void prepare_stage(PipelineState& st, const std::optional<topology::Identification>& type) {
  const Stage& stage = st.plan.stages[static_cast<size_t>(st.stage)];
  const double tau = st.plan.tighten.tau;
  if (stage.kind == StageKind::polish) {
    if (st.best_attempt >= 0) st.link = st.best_link;
    st.link = refined(st.link, stage.value, tau);
  } else if (first_of_attempt(st, st.stage)) {
    st.link = st.input;
  }
  if (stage.kind == StageKind::coarsen) st.link = coarsened(st.input, static_cast<int>(stage.value), type);
  if (stage.kind == StageKind::refine && stage.value > 0) st.link = refined(st.link, stage.value, tau);
  if (stage.kind == StageKind::restore) {
    std::vector<int> counts = st.plan.input_counts;  // the coarse counts doubled j times, at most these
    const int k = stage.coarsen;
    for (int& n : counts) n = std::min(n, ((n + k - 1) / k) << static_cast<int>(stage.value));
    st.link = resampled_within_tube(st.link, counts, tau);
  }
  st.stage_first_step = st.start.steps;
  st.stage_first_cpu = st.start.cpu_seconds;
  st.stage_started = true;
}

// The state as it is after the step `p` reported (the checkpoint of that moment).
PipelineState snapshot(const PipelineState& st, const TightenProgress& p) {
  PipelineState out = st;
  out.link = *p.link;
  out.start = p.checkpoint();
  return out;
}

// The polish stage is skipped where the best start has the resolution already (5 % short of it
// counts: the restored counts are the input's).
bool skip_polish(const PipelineState& st) {
  const Stage& stage = st.plan.stages[static_cast<size_t>(st.stage)];
  if (stage.kind != StageKind::polish || st.attempts.empty()) return false;
  const auto& best = st.attempts[static_cast<size_t>(std::max(st.best_attempt, 0))];
  const geom::Link& link = st.best_attempt >= 0 ? st.best_link : st.link;
  // A result far too thin for the resolution (a mistyped --resolution, a curve that barely
  // tightened) keeps its own counts rather than failing after the run.
  return link.vertex_count() >= 0.95 * stage.value * best.ropelength ||
         !(stage.value * best.ropelength <= kMaxResampledVertices);
}

// A start tightened to its end: recorded, and kept if it is the best so far with the type kept.
void finish_attempt(PipelineState& st, const TightenSummary& s, const std::optional<topology::Identification>& type) {
  const Stage& stage = st.plan.stages[static_cast<size_t>(st.stage)];
  AttemptRecord a{stage.coarsen, s.ropelength, s.residual, s.steps, s.termination, std::nullopt};
  const auto final_type = type ? topology::identify_quietly(st.link) : std::nullopt;
  if (type && final_type) a.type_preserved = topology::same_type(*type, *final_type);
  const bool better = st.best_attempt < 0 || s.ropelength < st.attempts[static_cast<size_t>(st.best_attempt)].ropelength;
  if (a.type_preserved.value_or(true) && better) {
    st.best_attempt = static_cast<int>(st.attempts.size());
    st.best_link = st.link;
  }
  st.attempts.push_back(a);
}

// The run's result is the best start's curve: where that is not the last one run, its contact
// sets and figures are measured again (a run of no steps), the run's counters kept.
void keep_best(PipelineState& st, TightenSummary& s) {
  if (st.best_attempt < 0 || st.best_attempt + 1 == static_cast<int>(st.attempts.size())) return;
  st.link = st.best_link;
  TightenOptions o = st.plan.tighten;
  o.max_steps = 0;
  o.time_limit = 0;
  TightenSummary best = tighten(st.link, o);
  const AttemptRecord& a = st.attempts[static_cast<size_t>(st.best_attempt)];
  for (const auto& r : st.records)
    if (r.stage.attempt == st.best_attempt) best.stop_test = r.stop_test;
  best.termination = a.termination;
  best.steps = s.steps;
  best.certified_steps = s.certified_steps;
  best.isotopy_refusals = s.isotopy_refusals;
  best.rejected_trials = s.rejected_trials;
  best.failed_solves = s.failed_solves;
  best.failed_corrections = s.failed_corrections;
  best.newton_steps = s.newton_steps;
  best.cpu_seconds = s.cpu_seconds;
  best.wall_seconds = s.wall_seconds;
  best.ropelength_initial = s.ropelength_initial;
  s = std::move(best);
}

}  // namespace

const char* stage_kind_name(StageKind k) {
  switch (k) {
    case StageKind::coarsen: return "coarsen";
    case StageKind::refine: return "refine";
    case StageKind::restore: return "restore";
    case StageKind::polish: return "polish";
    case StageKind::plain: break;
  }
  return "plain";
}

void PipelineOptions::validate() const {
  tighten.validate();
  if (coarsen && (*coarsen < 1 || *coarsen > 1000))
    throw std::invalid_argument("PipelineOptions.coarsen must be in [1, 1000]");
  for (const double rate : refine)
    if (!(rate >= 0) || !std::isfinite(rate))
      throw std::invalid_argument("PipelineOptions.refine (--refine) expects vertex counts per unit ropelength >= 0");
  if (!(stage_time_limit >= 0)) throw std::invalid_argument("PipelineOptions.stage_time_limit must be >= 0");
  if (resolution && (!(*resolution >= 0) || !std::isfinite(*resolution)))
    throw std::invalid_argument("PipelineOptions.resolution (--resolution) must be a number >= 0");
}

std::string PipelineOptions::to_string() const {
  std::string rates;
  for (const double r : refine) {
    if (!rates.empty()) rates.push_back(',');
    rates.append(fmt::format("{:g}", r));
  }
  return fmt::format("method={} coarsen={} refine={} stage_time_limit={} resolution={} relax={} tighten=({})",
                     method ? method_name(*method) : "auto", coarsen ? std::to_string(*coarsen) : "auto",
                     rates, stage_time_limit, resolution ? fmt::format("{:g}", *resolution) : "auto",
                     relax ? (*relax ? "yes" : "no") : "auto", tighten.to_string());
}

std::vector<int> coarse_start_candidates(int k) { return {k, k + 1, k + 2, 2 * k + 2}; }

Plan make_plan(const geom::Link& input, const PipelineOptions& options,
               const std::optional<topology::Identification>& type) {
  options.validate();
  Plan plan;
  plan.tighten = options.tighten;
  plan.tighten.method = options.method.value_or(Method::newton);
  plan.input_counts = vertex_counts(input);
  plan.stage_time_limit = options.stage_time_limit;
  const bool constrained = !input.constraint_lines.empty();
  if (constrained && ((options.coarsen && *options.coarsen > 1) || !options.refine.empty() ||
                      options.resolution.value_or(0) > 0))
    throw std::invalid_argument(
        "--refine, --coarsen and --resolution renumber the vertices, which the curve's constraint lines name; not "
        "supported for constrained curves");
  std::string why;
  if (options.coarsen) {
    plan.coarsen = *options.coarsen;
    why = plan.coarsen > 1 ? fmt::format("coarse start on every {}th vertex (as given)", plan.coarsen)
                           : "no coarse start (as given)";
    if (plan.coarsen > 1) coarsened(input, plan.coarsen, type);  // refused here, before anything runs
  } else if (constrained) {
    why = "vertex constraints: the curve as it is";
  } else if (!options.refine.empty()) {
    why = "refinement stages given: no coarse start";
  } else {
    plan.coarsen = automatic_coarsening(input, plan.tighten, type, why);
  }
  plan.stages = stages_of(plan.coarsen, options.refine);
  const bool automatic = !options.coarsen && !constrained && options.refine.empty();
  if (automatic && plan.coarsen > 1 && crossing_number(type) >= kMultiStartCrossings) {
    std::vector<int> more;
    for (const int k : coarse_start_candidates(plan.coarsen)) {
      if (k == plan.coarsen) continue;
      try {
        coarsened(input, k, type);
        more.push_back(k);
      } catch (const std::invalid_argument&) {
      }
    }
    for (size_t a = 0; a < more.size(); ++a) {
      const auto extra = stages_of(more[a], {}, static_cast<int>(a + 1));
      plan.stages.insert(plan.stages.end(), extra.begin(), extra.end());
    }
    if (!more.empty())
      why += fmt::format("; {} crossings: also from every {}th vertex, the best kept", crossing_number(type),
                         fmt::join(more, "th and "));
  }
  const double resolution =
      options.resolution.value_or(options.refine.empty() && !constrained ? kMinimumResolution : 0.0);
  if (resolution > 0) plan.stages.push_back({StageKind::polish, resolution, kPolishAttempt, 1});
  plan.strategy = fmt::format("method {}{}; {}; {}{}{}", method_name(plan.tighten.method),
                              options.method ? " (as given)" : "", why,
                              options.refine.empty() ? "back to the input's vertex counts"
                                                     : "the given refinement stages",
                              resolution > 0 ? fmt::format("; at least {:g} vertices per unit ropelength", resolution)
                                             : "",
                              resolution > 0 && plan.tighten.time_limit > 0
                                  ? fmt::format(" (the starts within {:g} % of the time limit)", 100 * (1 - kPolishShare))
                                  : "");
  return plan;
}

const std::string& log_header() {
  static const std::string header =
      "step,wall_s,cpu_s,length,thickness,ropelength,residual,struts,kinks,step_size,corrections,"
      "failed_solves,stage\n";
  return header;
}

std::string log_row(const TightenProgress& p, int stage) {
  return fmt::format("{},{:.6f},{:.6f},{:.12g},{:.12g},{:.12g},{:.6g},{},{},{:.6g},{},{},{}\n", p.step,
                     p.wall_seconds, p.cpu_seconds, p.length, p.thickness, p.ropelength, p.residual, p.struts,
                     p.kinks, p.step_size, p.corrections, p.failed_solves, stage);
}

PipelineState start_pipeline(const geom::Link& input, Plan plan) {
  PipelineState st;
  st.input = input;
  st.link = input;
  st.log = log_header();
  // The run starts from the input, whatever polygon its first stage works on.
  st.start.ropelength_initial = measure_start(input, plan.tighten).ropelength_initial;
  st.plan = std::move(plan);
  return st;
}

PipelineState begin_pipeline(const geom::Link& input, const PipelineOptions& options,
                             const std::optional<topology::Identification>& type,
                             const relax::RelaxCallback& relax_progress) {
  options.validate();
  const double rop_input = measure_start(input, options.tighten).ropelength_initial;
  const int crossings = crossing_number(type);
  const bool constrained = !input.constraint_lines.empty();
  const bool rough = crossings > 0 && rop_input > kRoughStart * tight_ropelength_guess(crossings);
  geom::Link start = input;
  RelaxRecord record;
  if (!constrained && options.relax.value_or(rough)) {
    const double cpu0 = static_cast<double>(std::clock()) / CLOCKS_PER_SEC;
    const relax::RelaxSummary r = relax::relax_curve(start, {}, relax_progress);
    record = {true, r.steps, r.ropelength_initial, r.ropelength,
              static_cast<double>(std::clock()) / CLOCKS_PER_SEC - cpu0};
  }
  Plan plan = make_plan(start, options, type);
  if (record.done)
    plan.strategy = fmt::format("relaxed first{} (Rop_p {:.4g} -> {:.4g} in {} steps); {}",
                                options.relax ? " (as given)" : fmt::format(" (rough: Rop_p above {:g} x {:.3g})", kRoughStart, tight_ropelength_guess(crossings)),
                                record.ropelength_before, record.ropelength_after, record.steps, plan.strategy);
  plan.relax = record;
  PipelineState st = start_pipeline(start, std::move(plan));
  st.start.ropelength_initial = rop_input;  // the run starts from the input
  st.start.cpu_seconds = record.cpu_seconds;
  return st;
}

PipelineResult run_pipeline(PipelineState& st, const PipelineCallback& progress,
                            const CheckpointSink& checkpoints) {
  PipelineResult result;
  result.type_initial = topology::identify_quietly(st.input);
  result.open = std::any_of(st.input.components.begin(), st.input.components.end(),
                            [](const geom::Component& c) { return !c.closed; });
  TightenSummary& s = result.summary;
  for (; st.stage < static_cast<int>(st.plan.stages.size()); ++st.stage) {
    if (!st.stage_started && skip_polish(st)) continue;
    if (!st.stage_started) prepare_stage(st, result.type_initial);
    auto on_step = [&](const TightenProgress& p) {
      st.log += log_row(p, st.stage);
      const bool go_on = !progress || progress(p, st.stage);
      const bool due = checkpoints.every > 0 && p.step % checkpoints.every == 0;
      if (checkpoints.write && (due || !go_on)) checkpoints.write(snapshot(st, p));
      return go_on;
    };
    s = tighten(st.link, stage_options(st), on_step, st.start);
    if (s.termination == Termination::interrupted) {
      result.interrupted = true;
      return result;
    }
    const Stage& stage = st.plan.stages[static_cast<size_t>(st.stage)];
    st.records.push_back({stage, s.vertices, s.ropelength, s.residual, s.steps, s.termination, s.stop_test});
    st.start = {};  // counters and clocks carry on; the method's memory does not
    carry_counters(s, st.start);
    st.stage_started = false;
    // A stage's own budget ends the stage; the run's time limit ends the starts (the polish stage
    // then has its share) and, in the polish stage, the run.
    const double limit = stage_cpu_limit(st);
    const bool out_of_time = s.termination == Termination::time_limit && limit > 0 && s.cpu_seconds >= limit;
    const bool polish = stage.kind == StageKind::polish;
    if (!polish && (last_of_attempt(st, st.stage) || out_of_time)) finish_attempt(st, s, result.type_initial);
    if (out_of_time && (polish || !has_polish(st.plan))) break;
    if (out_of_time) st.stage = static_cast<int>(st.plan.stages.size()) - 2;  // on to the polish stage
  }
  // The polish stage's result is the run's; without it, the best start's.
  if (st.records.empty() || st.records.back().stage.kind != StageKind::polish) keep_best(st, result.summary);
  st.finished = true;
  result.type_final = topology::identify_quietly(st.link);
  return result;
}

}  // namespace taut::tighten
