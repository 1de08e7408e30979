#include "taut/relax/flow.hpp"

#include <fmt/format.h>

#include <cmath>
#include <deque>
#include <functional>
#include <stdexcept>
#include <vector>

#include <Eigen/Dense>
#include <Eigen/SparseCholesky>
#include <Eigen/SparseCore>

#include "edges.hpp"
#include "taut/relax/sobolev.hpp"
#include "taut/tighten/rigidity.hpp"
#include "taut/topology/isotopy.hpp"

namespace taut::relax {
namespace {

constexpr size_t kSettleWindow = 10;

Eigen::VectorXd lengths_of(const std::vector<detail::Edge>& edges) {
  Eigen::VectorXd l(static_cast<long>(edges.size()));
  for (size_t k = 0; k < edges.size(); ++k) l[static_cast<long>(k)] = edges[k].length;
  return l;
}

Eigen::VectorXd edge_lengths_of(const geom::Link& link) { return lengths_of(detail::edges_of(link)); }

// The steepest descent in the metric M (L2, or A coordinate by coordinate) among the fields that
// keep the barycentre (M^-1 is mean-free) and, to first order, the edge lengths or the total length.
Eigen::VectorXd descent(const Eigen::VectorXd& g, const geom::Link& link, const FlowOptions& options) {
  const long n = link.vertex_count();
  const Eigen::VectorXd f = mean_free(-g);  // translation invariance makes it so, up to rounding
  const Eigen::MatrixXd inverse = options.metric == Metric::sobolev
                                      ? sobolev_inverse(sobolev_matrix(link, options.energy))
                                      : Eigen::MatrixXd::Identity(n, n);
  if (options.edge_lengths) return solve_keeping_edge_lengths(inverse, link, f);
  const auto solve = [&](const Eigen::VectorXd& v) { return apply_per_coordinate(inverse, v); };
  Eigen::VectorXd total = Eigen::VectorXd::Zero(3 * n);
  for (const auto& e : detail::edges_of(link)) total += e.length_gradient(3 * n);
  return constrained_solve(solve, f, {total});
}

// Newton on the edge lengths with minimum-norm corrections: back onto the constraint set. C C^t
// is sparse (edges meet only their neighbours).
bool restore_edge_lengths(geom::Link& link, const Eigen::VectorXd& wanted) {
  for (int iteration = 0; iteration < 10; ++iteration) {
    const auto edges = detail::edges_of(link);
    const Eigen::VectorXd r = lengths_of(edges) - wanted;
    if (r.cwiseAbs().maxCoeff() <= 1e-12 * wanted.maxCoeff()) return true;
    const long size = 3 * link.vertex_count(), m = static_cast<long>(edges.size());
    std::vector<Eigen::Triplet<double>> entries;
    entries.reserve(6 * edges.size());
    for (long i = 0; i < m; ++i) {
      const auto& e = edges[static_cast<size_t>(i)];
      for (int k = 0; k < 3; ++k) {
        entries.emplace_back(i, 3L * e.b + k, e.t[k]);
        entries.emplace_back(i, 3L * e.a + k, -e.t[k]);
      }
    }
    Eigen::SparseMatrix<double> c(m, size);
    c.setFromTriplets(entries.begin(), entries.end());
    const Eigen::SparseMatrix<double> cct = c * c.transpose();
    const Eigen::SimplicialLDLT<Eigen::SparseMatrix<double>> ldlt(cct);
    if (ldlt.info() != Eigen::Success) return false;
    const Eigen::VectorXd mu = ldlt.solve(r);
    if (!mu.allFinite()) return false;
    tighten::unflatten(tighten::flatten(link) - c.transpose() * mu, link);
  }
  return (edge_lengths_of(link) - wanted).cwiseAbs().maxCoeff() <= 1e-9 * wanted.maxCoeff();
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
  if (!(critical >= 0) || !std::isfinite(critical)) throw std::invalid_argument("FlowOptions.critical must be >= 0");
  if (!(clearance_floor >= 0) || !std::isfinite(clearance_floor))
    throw std::invalid_argument("FlowOptions.clearance_floor must be >= 0");
}

std::string FlowOptions::to_string() const {
  return fmt::format("{} metric={} max_steps={} tolerance={:g} first_move={:g} clearance_floor={:g}",
                     energy.to_string(), metric == Metric::sobolev ? "sobolev" : "l2", max_steps, tolerance,
                     first_move, clearance_floor);
}

const char* termination_name(FlowTermination t) {
  switch (t) {
    case FlowTermination::converged:
      return "converged";
    case FlowTermination::settled:
      return "settled";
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
  const Eigen::VectorXd lengths = edge_lengths_of(link);
  geom::Vec3 centre = geom::Vec3::Zero();
  for (const auto& c : link.components)
    for (int i = 0; i < c.vertex_count(); ++i) centre += c.vertex(i) / link.vertex_count();
  const double mean_edge = length / std::max(1, link.edge_count());
  // The energy samples edge ends: strands closer than about an edge are out of its sight and may
  // close in through edges' interiors, so the clearance may not fall far below its start there.
  const double clearance_floor = 0.5 * std::min(topology::clearance(link), options.clearance_floor * mean_edge);
  double step = -1;  // the step length along the direction, carried from step to step
  bool grow = false;  // whether the last step was taken at its first trial
  std::deque<double> recent{energy};
  while (s.steps < options.max_steps) {
    const Eigen::VectorXd d = descent(g, link, options);
    const double slope = -g.dot(d);  // the energy's fall per unit step, to first order
    const double move = largest_move(d);
    // Scale-free: the energy's first-order fall, as a fraction of it, for a move of one mean edge.
    s.criticality = move > 0 ? slope * (mean_edge / move) / energy : 0;
    if (!(s.criticality > options.critical)) {
      s.termination = FlowTermination::converged;
      break;
    }
    // The first trial moves a vertex by first_move mean edges; later ones start from the last
    // accepted step, doubled when that was taken at once (the Sobolev direction takes large steps
    // where L2 cannot; doubling after a refusal would cost a refused trial on most steps).
    step = step < 0 ? options.first_move * mean_edge / move : (grow ? 2 * step : step);
    grow = true;
    const Eigen::VectorXd x = tighten::flatten(link);
    bool accepted = false;
    geom::Link trial = link;
    double trial_energy = energy;
    Eigen::VectorXd trial_gradient;
    for (int halving = 0; halving < 40 && !accepted; ++halving, step *= 0.5, grow = false) {
      tighten::unflatten(x + step * d, trial);
      // Back onto the lengths (the direction keeps them to first order).
      if (options.edge_lengths) {
        if (!restore_edge_lengths(trial, lengths)) {
          ++s.refused_trials;
          continue;
        }
      } else {
        const double scale = length / trial.length();  // about the barycentre
        for (auto& c : trial.components)
          for (int i = 0; i < c.vertex_count(); ++i)
            c.vertices.row(i) = (centre + scale * (c.vertex(i) - centre)).transpose();
      }
      trial_energy = tangent_point_energy(trial, trial_gradient, options.energy);
      const bool lower = trial_energy < energy - 1e-4 * step * slope;  // Armijo
      if (lower && topology::clearance(trial) >= clearance_floor && topology::certify_isotopy(link, trial).certified) {
        accepted = true;
        break;
      }
      ++s.refused_trials;
    }
    if (!accepted) {
      s.termination = FlowTermination::no_descent;
      break;
    }
    link = trial;
    energy = trial_energy;
    g = trial_gradient;
    ++s.steps;
    s.energy = energy;
    if (callback && !callback(s.steps, energy)) {
      s.termination = FlowTermination::interrupted;
      break;
    }
    // Settled: the energy fell by less than `tolerance` of it per step over the last ten steps
    // (one short step - a line search held back by the certificate - is not yet a plateau).
    recent.push_back(energy);
    if (recent.size() > kSettleWindow) {
      recent.pop_front();
      if (recent.front() - energy <= options.tolerance * energy * kSettleWindow) {
        s.termination = FlowTermination::settled;
        break;
      }
    }
  }
  return s;
}

}  // namespace taut::relax
