#include "taut/relax/flow.hpp"

#include <fmt/format.h>

#include <cmath>
#include <stdexcept>

#include "taut/relax/sobolev.hpp"
#include "taut/topology/isotopy.hpp"

namespace taut::relax {
namespace {

Eigen::VectorXd stacked(const geom::Link& link) {
  Eigen::VectorXd x(3 * link.vertex_count());
  long k = 0;
  for (const auto& c : link.components)
    for (int i = 0; i < c.vertex_count(); ++i)
      for (int d = 0; d < 3; ++d) x[k++] = c.vertices(i, d);
  return x;
}

void unstack(const Eigen::VectorXd& x, geom::Link& link) {
  long k = 0;
  for (auto& c : link.components)
    for (int i = 0; i < c.vertex_count(); ++i)
      for (int d = 0; d < 3; ++d) c.vertices(i, d) = x[k++];
}

// The gradient of the total length (each edge pulls its ends together).
Eigen::VectorXd length_gradient(const geom::Link& link) {
  Eigen::VectorXd g = Eigen::VectorXd::Zero(3 * link.vertex_count());
  long first = 0;
  for (const auto& c : link.components) {
    const int n = c.vertex_count();
    for (int e = 0; e < c.edge_count(); ++e) {
      const int a = e, b = c.edge_end(e);
      const geom::Vec3 t = (c.vertex(b) - c.vertex(a)).normalized();
      g.segment<3>(3 * (first + b)) += t;
      g.segment<3>(3 * (first + a)) -= t;
    }
    first += n;
  }
  return g;
}

// The L2 direction: minus the gradient without its mean (translation) and without its component
// along the length's gradient.
Eigen::VectorXd l2_descent(const Eigen::VectorXd& g, const geom::Link& link) {
  Eigen::VectorXd d = -g;
  const long n = d.size() / 3;
  for (int a = 0; a < 3; ++a) {
    double mean = 0;
    for (long i = 0; i < n; ++i) mean += d[3 * i + a];
    mean /= static_cast<double>(n);
    for (long i = 0; i < n; ++i) d[3 * i + a] -= mean;
  }
  const Eigen::VectorXd l = length_gradient(link);
  if (l.squaredNorm() > 0) d -= (d.dot(l) / l.squaredNorm()) * l;
  return d;
}

Eigen::VectorXd descent(const Eigen::VectorXd& g, const geom::Link& link, const FlowOptions& options) {
  if (options.metric == Metric::l2) return l2_descent(g, link);
  return -sobolev_gradient(sobolev_matrix(link, options.energy), g, length_gradient(link));
}

double largest_move(const Eigen::VectorXd& d) {
  double m = 0;
  for (long i = 0; i < d.size() / 3; ++i) m = std::max(m, d.segment<3>(3 * i).norm());
  return m;
}

}  // namespace

void FlowOptions::validate() const {
  energy.validate();
  if (max_steps < 0) throw std::invalid_argument("FlowOptions.max_steps must be >= 0");
  if (!(tolerance >= 0)) throw std::invalid_argument("FlowOptions.tolerance must be >= 0");
  if (!(first_move > 0) || !std::isfinite(first_move)) throw std::invalid_argument("FlowOptions.first_move must be > 0");
}

std::string FlowOptions::to_string() const {
  return fmt::format("{} metric={} max_steps={} tolerance={:g} first_move={:g}", energy.to_string(),
                     metric == Metric::sobolev ? "sobolev" : "l2", max_steps, tolerance, first_move);
}

const char* termination_name(FlowTermination t) {
  switch (t) {
    case FlowTermination::converged:
      return "converged";
    case FlowTermination::max_steps:
      return "max_steps";
    case FlowTermination::no_descent:
      return "no_descent";
    case FlowTermination::interrupted:
      return "interrupted";
  }
  return "?";
}

FlowSummary flow(geom::Link& link, const FlowOptions& options, const FlowCallback& callback) {
  options.validate();
  geom::validate_link(link);
  // The discrete energy samples edge ends only: strands crossing inside edges must be refused here.
  if (!(topology::clearance(link) > 0)) throw std::invalid_argument("the curve meets itself: nothing to relax");
  FlowSummary s;
  Eigen::VectorXd g;
  double energy = tangent_point_energy(link, g, options.energy);
  if (!std::isfinite(energy)) throw std::invalid_argument("the curve meets itself: its tangent-point energy is infinite");
  s.energy_initial = s.energy = energy;
  const double length = link.length();
  geom::Vec3 centre = geom::Vec3::Zero();
  for (const auto& c : link.components)
    for (int i = 0; i < c.vertex_count(); ++i) centre += c.vertex(i) / link.vertex_count();
  const double mean_edge = length / std::max(1, link.edge_count());
  double step = -1;  // the step length along the direction, carried from step to step
  while (s.steps < options.max_steps) {
    const Eigen::VectorXd d = descent(g, link, options);
    const double move = largest_move(d);
    if (!(move > 0)) {
      s.termination = FlowTermination::converged;
      break;
    }
    // The first trial moves a vertex by first_move mean edges; later ones start from twice the last
    // accepted step (the Sobolev direction takes large steps where L2 cannot).
    step = step < 0 ? options.first_move * mean_edge / move : 2 * step;
    const Eigen::VectorXd x = stacked(link);
    bool accepted = false;
    geom::Link trial = link;
    double trial_energy = energy;
    for (int halving = 0; halving < 40 && !accepted; ++halving, step *= 0.5) {
      unstack(x + step * d, trial);
      // Back to the length (the flow keeps it to first order), about the barycentre.
      const double scale = length / trial.length();
      for (auto& c : trial.components)
        for (int i = 0; i < c.vertex_count(); ++i)
          c.vertices.row(i) = (centre + scale * (c.vertex(i) - centre)).transpose();
      trial_energy = tangent_point_energy(trial, options.energy);
      const bool lower = trial_energy < energy - 1e-4 * step * d.squaredNorm();  // Armijo
      if (lower && topology::certify_isotopy(link, trial).certified) {
        accepted = true;
        break;
      }
      ++s.refused_trials;
    }
    if (!accepted) {
      s.termination = FlowTermination::no_descent;
      break;
    }
    const double fall = energy - trial_energy;
    link = trial;
    energy = tangent_point_energy(link, g, options.energy);
    ++s.steps;
    s.energy = energy;
    if (callback && !callback(s.steps, energy)) {
      s.termination = FlowTermination::interrupted;
      break;
    }
    if (fall <= options.tolerance * energy) {
      s.termination = FlowTermination::converged;
      break;
    }
  }
  return s;
}

}  // namespace taut::relax
