#include "taut/tighten/tighten.hpp"

#include "taut/tighten/vertex_constraints.hpp"

#include <fmt/format.h>

#include <algorithm>
#include <array>
#include <chrono>
#include <cmath>
#include <ctime>
#include <stdexcept>

#include "taut/thickness/thickness.hpp"
#include "taut/tighten/correction.hpp"
#include "taut/tighten/equilateral.hpp"
#include "taut/tighten/rigidity.hpp"

namespace taut::tighten {
namespace {

double cpu_now() { return static_cast<double>(std::clock()) / CLOCKS_PER_SEC; }

// The contact sets the engine works with: struts and kinks near thickness 1 (the curve is kept at
// unit thickness). newton_correction measures with the same options, so its report can be reused.
thickness::ThicknessOptions contact_options(const TightenOptions& o) {
  thickness::ThicknessOptions t;
  t.tau = o.tau;
  t.tolerance = o.active_tolerance;
  t.kink_tolerance = o.kink_tolerance;
  t.contact_radius = 1.0;
  t.rho_g = false;
  return t;
}

using thickness::stiff_thickness;

double stiff_ropelength(const thickness::ThicknessReport& r, double tau) {
  const double t = stiff_thickness(r, tau);
  return t > 0 ? r.length / t : std::numeric_limits<double>::infinity();
}

// Ropelength as the run sees it: with vertex constraints the scale is fixed, so a thickness
// above 1 does not count.
double run_ropelength(const thickness::ThicknessReport& r, double tau, bool constrained) {
  if (!constrained) return stiff_ropelength(r, tau);
  const double t = stiff_thickness(r, tau);
  return t > 0 ? r.length / std::min(t, 1.0) : std::numeric_limits<double>::infinity();
}

// What the line search lowers: (Len + Eq) / thickness, the ropelength when Eq is off.
double merit(const geom::Link& link, const thickness::ThicknessReport& r,
             const TightenOptions& o, bool constrained = false) {
  double t = stiff_thickness(r, o.tau);
  // Vertex constraints fix the scale: only length counts, with the thickness held at 1.
  if (constrained) t = std::min(t, 1.0);
  if (!(t > 0)) return std::numeric_limits<double>::infinity();
  const double eq = o.equilateral > 0 ? equilateral_energy(link, o.equilateral) : 0.0;
  return (r.length + eq) / t;
}

Eigen::VectorXd objective_gradient(const geom::Link& link, const TightenOptions& o) {
  Eigen::VectorXd g = length_gradient(link);
  if (o.equilateral > 0) g += equilateral_gradient(link, o.equilateral);
  return g;
}

void scale(geom::Link& link, double factor) {
  for (auto& c : link.components) c.vertices *= factor;
}

geom::Link moved(const geom::Link& link, const Eigen::VectorXd& direction, double alpha) {
  geom::Link out = link;
  unflatten(flatten(link) + alpha * direction, out);
  return out;
}

// Multiplies the direction at vertices whose rows of A are zero, and whose neighbours' rows are
// too, by `factor`. No constraint involves those coordinates, so the NNLS multipliers are the same
// as for the unscaled gradient: this only lengthens the step of the free segments.
void boost_free_segments(const geom::Link& link, const Eigen::SparseMatrix<double>& A,
                         double factor, Eigen::VectorXd& direction) {
  if (factor == 1) return;
  const int nv = static_cast<int>(direction.size() / 3);
  std::vector<char> loaded(nv, 0);
  for (int c = 0; c < A.outerSize(); ++c)
    for (Eigen::SparseMatrix<double>::InnerIterator it(A, c); it; ++it) loaded[it.row() / 3] = 1;
  const auto offsets = vertex_offsets(link);
  for (int k = 0; k < link.component_count(); ++k) {
    const auto& comp = link.components[k];
    const int n = comp.vertex_count();
    for (int i = 0; i < n; ++i) {
      auto near_load = [&](int j) {
        if (!comp.closed && (j < 0 || j >= n)) return false;
        return loaded[offsets[k] + (j + n) % n] != 0;
      };
      if (!near_load(i - 1) && !near_load(i) && !near_load(i + 1))
        direction.segment<3>(3 * (offsets[k] + i)) *= factor;
    }
  }
}

double largest_vertex_move(const Eigen::VectorXd& d) {
  return d.size() == 0 ? 0.0 : d.reshaped(3, d.size() / 3).colwise().norm().maxCoeff();
}

// A constraint by what it is attached to, so that one step's loaded set can warm-start the next.
using ConstraintKey = std::array<int, 5>;

std::vector<ConstraintKey> constraint_keys(const thickness::ThicknessReport& r) {
  std::vector<ConstraintKey> keys;
  keys.reserve(r.struts.size() + r.kinks.size());
  for (const auto& s : r.struts) keys.push_back({0, s.comp_a, s.edge_a, s.comp_b, s.edge_b});
  for (const auto& k : r.kinks) keys.push_back({1, k.component, k.vertex, k.side, 0});
  return keys;
}

// Free set to start the NNLS from: the constraints that were loaded last step, and new ones.
std::vector<char> warm_start(const std::vector<ConstraintKey>& keys,
                             const std::vector<ConstraintKey>& loaded,
                             const std::vector<ConstraintKey>& previous_keys) {
  if (previous_keys.empty()) return {};
  std::vector<char> free(keys.size());
  for (size_t i = 0; i < keys.size(); ++i) {
    const bool was_loaded = std::binary_search(loaded.begin(), loaded.end(), keys[i]);
    const bool is_new = !std::binary_search(previous_keys.begin(), previous_keys.end(), keys[i]);
    free[i] = was_loaded || is_new;
  }
  return free;
}

std::vector<ConstraintKey> loaded_keys(const std::vector<ConstraintKey>& keys,
                                       const Eigen::VectorXd& multipliers) {
  std::vector<ConstraintKey> out;
  for (size_t i = 0; i < keys.size(); ++i)
    if (multipliers[static_cast<long>(i)] > 0) out.push_back(keys[i]);
  std::sort(out.begin(), out.end());
  return out;
}

// Barzilai-Borwein step s.s / s.y along the constrained gradient, as a largest vertex move.
double spectral_step(const Eigen::VectorXd& x, const Eigen::VectorXd& d, const TightenStart& m,
                     double move, double fallback) {
  if (m.previous_positions.size() != static_cast<size_t>(x.size())) return fallback;
  const Eigen::Map<const Eigen::VectorXd> px(m.previous_positions.data(), x.size());
  const Eigen::Map<const Eigen::VectorXd> pd(m.previous_direction.data(), x.size());
  const Eigen::VectorXd sv = x - px;
  const double sy = sv.dot(pd - d);  // y = grad_{k+1} - grad_k with grad = -direction
  return sy > 0 ? sv.squaredNorm() / sy * move : fallback;
}

struct Trial {
  geom::Link link;
  thickness::ThicknessReport report;
  int corrections = 0;  ///< Newton iterations (chord and full) spent on it
};

// The polygon a step of largest vertex move h reaches, with its drift corrected: chord Newton steps
// on the loaded constraints, then full Newton steps if new contacts appeared (or rescaling only).
Trial make_trial(const geom::Link& link, const Eigen::VectorXd& direction, double alpha,
                 const StepSystem& system, const TightenOptions& options,
                 const std::vector<VertexConstraint>& cons, TightenSummary& s) {
  Trial t{moved(link, direction, alpha), {}};
  impose(cons, t.link);  // the direction respects them; this removes the rounding
  auto copts = contact_options(options);
  if (options.correction == Correction::rescale) {
    // The next step rescales and measures the contacts again: a trial needs its ropelength only.
    copts.contact_sets = false;
    t.report = thickness::measure_thickness(t.link, copts);
    return t;
  }
  t.corrections = chord_correction(t.link, system, options.tau, 1.0);
  t.report = thickness::measure_thickness(t.link, copts);
  if (t.report.self_intersection) return t;
  const double shortfall = 1 - stiff_thickness(t.report, options.tau);
  // A trial that fell this far below the thickness is too long a step: no correction can save it.
  constexpr double kHopeless = 1e-3;
  if (shortfall > options.correction_tolerance && shortfall < kHopeless) {
    CorrectionOptions co;
    co.contact_tolerance = options.active_tolerance;
    co.kink_tolerance = options.kink_tolerance;  // the report it returns is the next step's
    co.tolerance = options.correction_tolerance;
    auto c = newton_correction(t.link, options.tau, co, &t.report);
    if (!c.ok) ++s.failed_corrections;
    t.corrections += c.iterations;
    t.report = std::move(c.report);
    // The full correction moves every vertex it needs; put constrained ones back.
    if (impose(cons, t.link) > 0) t.report = thickness::measure_thickness(t.link, copts);
  }
  return t;
}

// The test that the curve is critical, once its residual is small: "" while it is not. The
// constrained gradient vanishing is critical outright; otherwise the ropelength must have stopped
// falling over the last plateau_window steps (a run too young for the window goes on).
std::string critical_test(const TightenOptions& o, const std::vector<double>& recent,
                          const TightenSummary& s, double move) {
  const std::string residual = fmt::format("residual {:.3g} <= {:g}", s.residual, o.stop_residual);
  if (!(move > 0)) return residual + " and the constrained gradient vanishes";
  if (o.plateau_window <= 0) return residual;
  if (static_cast<long>(recent.size()) < o.plateau_window) return "";
  const double fall = (recent.front() - s.ropelength) / s.ropelength;
  if (!(fall <= o.plateau_tolerance)) return "";
  return fmt::format("{} and the ropelength fell {:.3g} (relative) over the last {} steps (<= {:g})",
                     residual, fall, o.plateau_window, o.plateau_tolerance);
}

// The plateau test's memory: the ropelength before each of the last `window` accepted steps.
void remember_ropelength(std::vector<double>& recent, double ropelength, long window) {
  if (window <= 0) return;
  recent.push_back(ropelength);
  if (static_cast<long>(recent.size()) > window) recent.erase(recent.begin(), recent.end() - window);
}

// Unit thickness is kept by the correction; rescaling is needed after a rescale-mode step, when
// the correction fell short, or when the curve became thicker than 1 (no contacts near 1).
constexpr double kRescaleThreshold = 1e-9;

}  // namespace

void TightenOptions::validate() const {
  if (!(tau >= 1) || !std::isfinite(tau))
    throw std::invalid_argument("TightenOptions.tau must be >= 1");
  if (!(stop_residual >= 0))
    throw std::invalid_argument("TightenOptions.stop_residual must be >= 0");
  if (plateau_window < 0 || plateau_window > 100'000)
    throw std::invalid_argument("TightenOptions.plateau_window must be in [0, 100000]");
  if (!(plateau_tolerance >= 0) || !std::isfinite(plateau_tolerance))
    throw std::invalid_argument("TightenOptions.plateau_tolerance must be a finite number >= 0");
  if (max_steps < 0) throw std::invalid_argument("TightenOptions.max_steps must be >= 0");
  if (!(time_limit >= 0)) throw std::invalid_argument("TightenOptions.time_limit must be >= 0");
  if (!(active_tolerance >= 0) || !(active_tolerance < 0.1))
    throw std::invalid_argument("TightenOptions.active_tolerance must be in [0, 0.1)");
  if (!(kink_tolerance < 1) || std::isnan(kink_tolerance))
    throw std::invalid_argument("TightenOptions.kink_tolerance must be below 1 (negative: active_tolerance)");
  if (!(min_step > 0) || !(max_step >= min_step))
    throw std::invalid_argument("TightenOptions.min_step/max_step must satisfy 0 < min <= max");
  if (!(correction_tolerance > 0) || !(correction_tolerance < 1e-3))
    throw std::invalid_argument("TightenOptions.correction_tolerance must be in (0, 1e-3)");
  if (!(equilateral >= 0) || !std::isfinite(equilateral))
    throw std::invalid_argument("TightenOptions.equilateral must be a finite number >= 0");
  if (nonmonotone_memory < 1)
    throw std::invalid_argument("TightenOptions.nonmonotone_memory must be >= 1");
  if (!(free_boost >= 1) || !(free_boost <= 1e6))
    throw std::invalid_argument("TightenOptions.free_boost must be in [1, 1e6]");
  if (!(newton.damping >= 1e-8) || !(newton.damping <= 1e4))
    throw std::invalid_argument("TightenOptions.newton.damping must be in [1e-8, 1e4]");
  if (!(newton_inequality_ratio >= 0))
    throw std::invalid_argument("TightenOptions.newton_inequality_ratio must be >= 0");
  if (!(newton_inequality_switch_residual >= 0) || !(newton_switch_residual >= 0))
    throw std::invalid_argument("TightenOptions.newton_*switch_residual must be >= 0");
  if (!(newton_max_step > 0) || !std::isfinite(newton_max_step))
    throw std::invalid_argument("TightenOptions.newton_max_step must be positive");
  nnls.validate();
  isotopy.validate();
}

const char* correction_name(Correction c) { return c == Correction::newton ? "newton" : "rescale"; }

const char* method_name(Method m) { return m == Method::newton ? "newton" : "gradient"; }

std::string TightenOptions::to_string() const {
  return fmt::format(
      "tau={} stop_residual={} plateau_window={} plateau_tolerance={} max_steps={} time_limit={} active_tolerance={} kink_tolerance={} max_step={} "
      "min_step={} equilateral={} correction={} correction_tolerance={} spectral_steps={} "
      "nonmonotone_memory={} free_boost={} method={} newton_damping={} newton_max_step={} newton_switch_residual={} newton_inequality_ratio={} "
      "newton_inequality_switch_residual={} nnls=({}) isotopy=({})",
      tau, stop_residual, plateau_window, plateau_tolerance, max_steps, time_limit, active_tolerance, kink_tolerance, max_step, min_step, equilateral,
      correction_name(correction), correction_tolerance, spectral_steps, nonmonotone_memory,
      free_boost, method_name(method), newton.damping, newton_max_step, newton_switch_residual,
      newton_inequality_ratio, newton_inequality_switch_residual, nnls.to_string(), isotopy.to_string());
}

TightenStart TightenProgress::checkpoint() const { return memory ? *memory : TightenStart{}; }

void carry_counters(const TightenSummary& s, TightenStart& to) {
  to.steps = s.steps;
  to.certified_steps = s.certified_steps;
  to.isotopy_refusals = s.isotopy_refusals;
  to.rejected_trials = s.rejected_trials;
  to.failed_solves = s.failed_solves;
  to.failed_corrections = s.failed_corrections;
  to.newton_steps = s.newton_steps;
  to.cpu_seconds = s.cpu_seconds;
  to.wall_seconds = s.wall_seconds;
  to.ropelength_initial = s.ropelength_initial;
}

const char* termination_name(Termination t) {
  switch (t) {
    case Termination::converged:
      return "converged";
    case Termination::max_steps:
      return "max_steps";
    case Termination::time_limit:
      return "time_limit";
    case Termination::stalled:
      return "stalled";
    case Termination::interrupted:
      return "interrupted";
  }
  return "?";
}

TightenSummary tighten(geom::Link& link, const TightenOptions& options,
                       const TightenCallback& callback, const TightenStart& start) {
  options.validate();
  geom::validate_link(link);
  for (int k = 0; k < link.component_count(); ++k)
    if (!link.components[k].closed && link.components[k].vertex_count() < 3)
      throw std::invalid_argument(fmt::format(
          "component {} is a single edge (2 vertices): a straight segment has nothing to tighten (an open "
          "component needs at least 3 vertices)",
          k));
  std::vector<VertexConstraint> cons = parse_vertex_constraints(link);
  impose(cons, link);
  const auto copts = contact_options(options);
  auto report = thickness::measure_thickness(link, copts);
  if (report.self_intersection || !(report.thickness > 0))
    throw std::invalid_argument("the curve intersects itself (thickness 0): nothing to tighten");

  const double cpu0 = cpu_now() - start.cpu_seconds;
  const auto wall0 = std::chrono::steady_clock::now() -
                     std::chrono::duration_cast<std::chrono::steady_clock::duration>(
                         std::chrono::duration<double>(start.wall_seconds));
  TightenSummary s;
  s.vertices = link.vertex_count();
  s.ropelength_initial = start.ropelength_initial > 0 ? start.ropelength_initial
                                                      : stiff_ropelength(report, options.tau);
  s.steps = start.steps;
  s.certified_steps = start.certified_steps;
  s.isotopy_refusals = start.isotopy_refusals;
  s.rejected_trials = start.rejected_trials;
  s.failed_solves = start.failed_solves;
  s.failed_corrections = start.failed_corrections;
  s.newton_steps = start.newton_steps;
  TightenStart memory = start;
  double damping = start.newton_damping > 0 ? start.newton_damping : options.newton.damping;
  int newton_wait = start.newton_wait, newton_backoff = std::max(start.newton_backoff, 1);
  std::vector<ConstraintKey> previous_keys = start.previous_constraints;  // last step's, sorted
  // Step size: largest vertex move relative to thickness.
  double h = start.step_size > 0 ? start.step_size : options.max_step;
  TightenProgress p;
  bool first_iteration = true;
  bool retried = false;  // since the last accepted step
  while (true) {
    const double t = stiff_thickness(report, options.tau);
    bool rescale = options.correction == Correction::rescale || std::abs(t - 1) > kRescaleThreshold;
    if (!cons.empty()) {
      // Constraints fix the scale: once, at the start, the tube radius becomes the input's
      // thickness (the constraints scale with the curve); later only a curve that drifted below
      // thickness 1 is scaled up, and one thicker than 1 stays as it is.
      rescale = (first_iteration && start.steps == 0) ? rescale : t < 1 - kRescaleThreshold;
    }
    first_iteration = false;
    if (rescale) {
      scale(link, 1 / t);  // ropelength is scale-free
      if (!cons.empty()) {
        scale_constraints(cons, 1 / t);
        write_constraint_lines(cons, link);
        impose(cons, link);
      }
      report = thickness::measure_thickness(link, copts);
    }
    const auto keys = constraint_keys(report);
    // With vertex constraints both the gradient and the constraint gradients are projected onto
    // the motions the constrained vertices may make (Ashton et al. 4.8).
    auto A = rigidity_matrix(link, report.struts, report.kinks);
    if (!cons.empty()) A = project_rows(cons, link, A);
    Eigen::VectorXd gradient = objective_gradient(link, options);
    const double full_gradient_norm = gradient.norm();
    project_motion(cons, link, gradient);
    auto cg = constrained_gradient(
        A, gradient, options.nnls,
        warm_start(keys, memory.loaded_constraints, previous_keys));
    const double direction_norm = cg.direction.norm();  // the residual's, before any boost
    boost_free_segments(link, A, options.free_boost, cg.direction);
    if (!cg.nnls.fallback_reason.empty()) ++s.failed_solves;  // recovered: dense or last iterate
    memory.loaded_constraints = loaded_keys(keys, cg.multipliers);
    previous_keys = keys;
    std::sort(previous_keys.begin(), previous_keys.end());
    memory.previous_constraints = previous_keys;
    const bool contacts = A.cols() > 0;
    // With vertex constraints the supports take load too: the residual is what is left of the
    // whole gradient, so a straight rope between fixed ends has residual 0.
    s.residual = !cons.empty() ? direction_norm / std::max(full_gradient_norm, 1e-300)
                               : (contacts ? cg.residual : 1.0);
    s.struts = static_cast<int>(report.struts.size());
    s.kinks = static_cast<int>(report.kinks.size());
    s.ropelength = run_ropelength(report, options.tau, !cons.empty());
    s.thickness = report.thickness;
    s.final_struts = report.struts;
    s.final_kinks = report.kinks;
    s.multipliers = cg.multipliers;
    s.cpu_seconds = cpu_now() - cpu0;
    s.wall_seconds =
        std::chrono::duration<double>(std::chrono::steady_clock::now() - wall0).count();
    const double move = largest_vertex_move(cg.direction);
    if ((contacts || !cons.empty()) && s.residual <= options.stop_residual) {
      if (const std::string test = critical_test(options, memory.recent_ropelengths, s, move); !test.empty()) {
        s.termination = Termination::converged;
        s.stop_test = test;
        break;
      }
    }
    if (s.steps >= options.max_steps) {
      s.termination = Termination::max_steps;
      s.stop_test = fmt::format("{} steps (max_steps)", options.max_steps);
      break;
    }
    if (options.time_limit > 0 && s.cpu_seconds >= options.time_limit) {
      s.termination = Termination::time_limit;
      s.stop_test = fmt::format("{:g} CPU s (time_limit)", options.time_limit);
      break;
    }
    if (!(move > 0)) {
      s.termination = Termination::stalled;
      s.stop_test = "the constrained gradient vanished without contacts";
      break;
    }
    // Line search: from the spectral step (or twice the last one), halving until accepted.
    const Eigen::VectorXd x = flatten(link);
    const double first = options.spectral_steps
                             ? spectral_step(x, cg.direction, memory, move, options.max_step)
                             : 2 * h;
    memory.previous_positions.assign(x.data(), x.data() + x.size());
    memory.previous_direction.assign(cg.direction.data(), cg.direction.data() + x.size());
    memory.recent_merits.push_back(merit(link, report, options, !cons.empty()));
    while (static_cast<int>(memory.recent_merits.size()) > options.nonmonotone_memory)
      memory.recent_merits.erase(memory.recent_merits.begin());
    const double reference =
        *std::max_element(memory.recent_merits.begin(), memory.recent_merits.end());
    const StepSystem system{&A, &report.struts, &report.kinks, &cg.nnls};
    int corrections = 0;
    bool out_of_time = false;
    // Backtracking along `direction` (largest vertex move `dir_move`) from a largest move of
    // `from` down to `to`: the first trial that lowers the merit and is certified an isotopy.
    auto search = [&](const Eigen::VectorXd& direction, double dir_move, double from, double to) {
      for (h = from; h >= to; h /= 2) {
        if (options.time_limit > 0 && cpu_now() - cpu0 >= options.time_limit) {
          out_of_time = true;  // a long line search must not overrun the budget
          return false;
        }
        Trial trial = make_trial(link, direction, h / dir_move, system, options, cons, s);
        if (trial.report.self_intersection ||
            !(merit(trial.link, trial.report, options, !cons.empty()) < reference)) {
          ++s.rejected_trials;
          continue;
        }
        // The gate: only a motion certified an isotopy is taken, and the count of certificates is
        // kept here, where they are issued (steps are counted where they are accepted).
        if (!topology::certify_isotopy(link, trial.link, options.isotopy).certified) {
          ++s.rejected_trials;
          ++s.isotopy_refusals;
          continue;
        }
        ++s.certified_steps;
        link = std::move(trial.link);
        report = std::move(trial.report);
        corrections = trial.corrections;
        return true;
      }
      return false;
    };
    bool accepted = false;
    const bool inequalities = static_cast<double>(A.cols()) > options.newton_inequality_ratio * A.rows();
    const double switch_residual =
        inequalities ? options.newton_inequality_switch_residual : options.newton_switch_residual;
    const bool try_newton =
        options.method == Method::newton && contacts && cons.empty() && s.residual < switch_residual;
    if (try_newton && newton_wait > 0) {
      --newton_wait;
    } else if (try_newton) {
      // The SQP step: the full step, or up to three halvings of it; the damping follows.
      NewtonStepOptions no = options.newton;
      no.damping = damping;
      no.tau = options.tau;
      no.inequality = inequalities;
      const NewtonStep step = newton_step(link, report.struts, report.kinks, cg.multipliers, gradient, no);
      // No step (the KKT system could not be factorized) counts as a rejected one.
      const double newton_move = step.ok ? largest_vertex_move(step.direction) : 0.0;
      const double full = std::min(newton_move, options.newton_max_step);
      accepted = newton_move > 0 && search(step.direction, newton_move, full, full / 8);
      damping = std::clamp(accepted && h == full ? damping / 4 : damping * 4, 1e-8, 1e4);
      if (accepted) {
        ++s.newton_steps;
        newton_backoff = 1;
      } else {
        newton_wait = newton_backoff;
        newton_backoff = std::min(2 * newton_backoff, 64);
      }
    }
    if (!accepted && !out_of_time)
      accepted = search(cg.direction, move, std::min(first, options.max_step), options.min_step);
    if (!accepted && !out_of_time && !retried) {
      // A stall is often the method's memory (a damping driven up, a spectral step fitted to
      // another place, SQP steps backed off): forget it once and try again from here.
      retried = true;
      damping = options.newton.damping;
      newton_wait = 0;
      newton_backoff = 1;
      h = options.max_step;
      memory.previous_positions.clear();
      memory.previous_direction.clear();
      memory.recent_merits.clear();
      memory.loaded_constraints.clear();
      continue;
    }
    if (!accepted) {
      // With a residual already small, that no step at all lowers the ropelength says it is critical.
      const bool critical = (contacts || !cons.empty()) && s.residual <= options.stop_residual;
      s.termination = out_of_time ? Termination::time_limit
                      : critical  ? Termination::converged
                                  : Termination::stalled;
      s.stop_test = out_of_time ? fmt::format("{:g} CPU s (time_limit)", options.time_limit)
                    : fmt::format("{}no step lowered the ropelength, from the largest move down to min_step",
                                  critical ? fmt::format("residual {:.3g} <= {:g} and ", s.residual,
                                                         options.stop_residual)
                                           : "");
      break;
    }
    retried = false;
    ++s.steps;
    remember_ropelength(memory.recent_ropelengths, s.ropelength, options.plateau_window);
    if (callback) {
      carry_counters(s, memory);
      memory.step_size = h;
      memory.newton_damping = damping;
      memory.newton_wait = newton_wait;
      memory.newton_backoff = newton_backoff;
      p.link = &link;
      p.memory = &memory;
      p.certified_steps = s.certified_steps;
      p.rejected_trials = s.rejected_trials;
      p.ropelength_initial = s.ropelength_initial;
      p.step = s.steps;
      p.cpu_seconds = s.cpu_seconds;
      p.wall_seconds = s.wall_seconds;
      p.length = report.length;
      p.thickness = report.thickness;
      p.ropelength = run_ropelength(report, options.tau, !cons.empty());
      p.residual = s.residual;
      p.struts = s.struts;
      p.kinks = s.kinks;
      p.step_size = h;
      p.corrections = corrections;
      p.failed_solves = s.failed_solves;
      p.failed_corrections = s.failed_corrections;
      if (!callback(p)) {
        s.termination = Termination::interrupted;
        s.stop_test = "interrupted by the caller";
        break;
      }
    }
  }
  // The curve is left at (nearly) unit thickness, where the final struts and kinks were found.
  return s;
}

}  // namespace taut::tighten
