#include "taut/tighten/tighten.hpp"

#include <fmt/format.h>

#include <chrono>
#include <cmath>
#include <ctime>
#include <stdexcept>

#include "taut/thickness/thickness.hpp"
#include "taut/tighten/rigidity.hpp"

namespace taut::tighten {
namespace {

double cpu_now() { return static_cast<double>(std::clock()) / CLOCKS_PER_SEC; }

thickness::ThicknessOptions measure_options(const TightenOptions& o) {
  thickness::ThicknessOptions t;
  t.tau = o.tau;
  t.tolerance = o.active_tolerance;
  t.rho_g = false;
  return t;
}

// Ropelength of a trial polygon with the stiffness included: L / min(Thi_p, MinRad / tau).
double stiff_ropelength(const thickness::ThicknessReport& r, double tau) {
  const double t = std::min(r.thickness, r.minrad_min / tau);
  return t > 0 ? r.length / t : std::numeric_limits<double>::infinity();
}

void scale(geom::Link& link, double factor) {
  for (auto& c : link.components) c.vertices *= factor;
}

geom::Link moved(const geom::Link& link, const Eigen::VectorXd& direction, double alpha) {
  geom::Link out = link;
  unflatten(flatten(link) + alpha * direction, out);
  return out;
}

double largest_vertex_move(const Eigen::VectorXd& d) {
  return d.size() == 0 ? 0.0 : d.reshaped(3, d.size() / 3).colwise().norm().maxCoeff();
}

}  // namespace

void TightenOptions::validate() const {
  if (!(tau >= 1) || !std::isfinite(tau))
    throw std::invalid_argument("TightenOptions.tau must be >= 1");
  if (!(stop_residual >= 0))
    throw std::invalid_argument("TightenOptions.stop_residual must be >= 0");
  if (max_steps < 0) throw std::invalid_argument("TightenOptions.max_steps must be >= 0");
  if (!(time_limit >= 0)) throw std::invalid_argument("TightenOptions.time_limit must be >= 0");
  if (!(active_tolerance >= 0) || !(active_tolerance < 0.1))
    throw std::invalid_argument("TightenOptions.active_tolerance must be in [0, 0.1)");
  if (!(min_step > 0) || !(max_step >= min_step))
    throw std::invalid_argument("TightenOptions.min_step/max_step must satisfy 0 < min <= max");
  nnls.validate();
  isotopy.validate();
}

std::string TightenOptions::to_string() const {
  return fmt::format(
      "tau={} stop_residual={} max_steps={} time_limit={} active_tolerance={} max_step={} "
      "min_step={} nnls=({}) isotopy=({})",
      tau, stop_residual, max_steps, time_limit, active_tolerance, max_step, min_step,
      nnls.to_string(), isotopy.to_string());
}

TightenStart TightenProgress::checkpoint() const {
  TightenStart state;
  state.steps = step;
  state.certified_steps = certified_steps;
  state.rejected_trials = rejected_trials;
  state.failed_solves = failed_solves;
  state.step_size = step_size;
  state.cpu_seconds = cpu_seconds;
  state.wall_seconds = wall_seconds;
  state.ropelength_initial = ropelength_initial;
  return state;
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
  const auto topts = measure_options(options);
  auto trial_opts = topts;  // a trial step needs the ropelength only
  trial_opts.contact_sets = false;
  auto report = thickness::measure_thickness(link, topts);
  if (report.self_intersection || !(report.thickness > 0))
    throw std::invalid_argument("the curve intersects itself (thickness 0): nothing to tighten");

  const double cpu0 = cpu_now();
  const auto wall0 = std::chrono::steady_clock::now();
  TightenSummary s;
  s.vertices = link.vertex_count();
  s.ropelength_initial = start.ropelength_initial > 0 ? start.ropelength_initial
                                                      : stiff_ropelength(report, options.tau);
  s.steps = start.steps;
  s.certified_steps = start.certified_steps;
  s.rejected_trials = start.rejected_trials;
  s.failed_solves = start.failed_solves;
  // Step size: largest vertex move relative to thickness.
  double h = start.step_size > 0 ? start.step_size : options.max_step;
  TightenProgress p;
  while (true) {
    // Thickness back to 1 by rescaling (ropelength is unchanged), then the active constraints.
    const double t = std::min(report.thickness, report.minrad_min / options.tau);
    scale(link, 1 / t);
    report = thickness::measure_thickness(link, topts);
    const auto A = rigidity_matrix(link, report.struts, report.kinks);
    const auto cg = constrained_gradient(A, length_gradient(link), options.nnls);
    if (cg.nnls.method == NnlsMethod::active_set) ++s.failed_solves;
    const bool contacts = A.cols() > 0;
    s.residual = contacts ? cg.residual : 1.0;
    s.struts = static_cast<int>(report.struts.size());
    s.kinks = static_cast<int>(report.kinks.size());
    s.ropelength = stiff_ropelength(report, options.tau);
    s.thickness = report.thickness;
    s.final_struts = report.struts;
    s.final_kinks = report.kinks;
    s.multipliers = cg.multipliers;
    s.cpu_seconds = cpu_now() - cpu0;
    s.wall_seconds =
        std::chrono::duration<double>(std::chrono::steady_clock::now() - wall0).count();
    if (contacts && s.residual <= options.stop_residual) {
      s.termination = Termination::converged;
      break;
    }
    if (s.steps >= options.max_steps) {
      s.termination = Termination::max_steps;
      break;
    }
    if (options.time_limit > 0 && s.cpu_seconds >= options.time_limit) {
      s.termination = Termination::time_limit;
      break;
    }
    // Backtracking on ropelength, from twice the last accepted step.
    const double move = largest_vertex_move(cg.direction);
    if (!(move > 0)) {
      s.termination = Termination::stalled;
      break;
    }
    bool accepted = false;
    for (h = std::min(2 * h, options.max_step); h >= options.min_step; h /= 2) {
      const geom::Link trial = moved(link, cg.direction, h / move);
      const auto tr = thickness::measure_thickness(trial, trial_opts);
      if (tr.self_intersection || !(stiff_ropelength(tr, options.tau) < s.ropelength)) {
        ++s.rejected_trials;
        continue;
      }
      if (!topology::certify_isotopy(link, trial, options.isotopy).certified) {
        ++s.rejected_trials;
        continue;
      }
      link = trial;
      report = tr;
      accepted = true;
      break;
    }
    if (!accepted) {
      s.termination = Termination::stalled;
      break;
    }
    ++s.steps;
    ++s.certified_steps;
    if (callback) {
      p.link = &link;
      p.certified_steps = s.certified_steps;
      p.rejected_trials = s.rejected_trials;
      p.ropelength_initial = s.ropelength_initial;
      p.step = s.steps;
      p.cpu_seconds = s.cpu_seconds;
      p.wall_seconds = s.wall_seconds;
      p.length = report.length;
      p.thickness = report.thickness;
      p.ropelength = stiff_ropelength(report, options.tau);
      p.residual = s.residual;
      p.struts = s.struts;
      p.kinks = s.kinks;
      p.step_size = h;
      p.failed_solves = s.failed_solves;
      if (!callback(p)) {
        s.termination = Termination::interrupted;
        break;
      }
    }
  }
  // The curve is left at unit thickness, where the final struts and kinks were found (the
  // loop rescales before it measures, and the last iteration accepted no step).
  return s;
}

}  // namespace taut::tighten
