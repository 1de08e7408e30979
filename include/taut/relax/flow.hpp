#pragma once
// A descent of the tangent-point energy (tangent_point.hpp) with the total length and the
// barycentre fixed, every step certified an isotopy: along the fractional Sobolev gradient
// (sobolev.hpp) by default, or the plain L2 gradient it is measured against.

#include <functional>
#include <string>

#include "taut/geom/link.hpp"
#include "taut/relax/tangent_point.hpp"

namespace taut::relax {

enum class Metric { sobolev, l2 };

struct FlowOptions {
  TangentPointOptions energy;
  /// The inner product the gradient is taken in.
  Metric metric = Metric::sobolev;
  /// Hold every edge's length (the default: the vertices cannot bunch up, as the energy alone
  /// lets them), or only the total length.
  bool edge_lengths = true;
  int max_steps = 200;
  /// Stop (settled) when a step lowers the energy by less than this fraction of it.
  double tolerance = 1e-6;
  /// Stop (converged) when the curve is critical: when moving it one mean edge along the descent
  /// would lower the energy, to first order, by at most this fraction of it.
  double critical = 1e-4;
  /// The first trial step: the largest vertex move, as a fraction of the mean edge length.
  double first_move = 0.1;
  /// No step may bring the polygon's clearance (topology::clearance) below the smaller of its
  /// value and this many mean edge lengths: the discrete energy samples edge ends, so strands
  /// closer than about an edge can pass close through edges' interiors unseen (a 100-vertex 10_25
  /// ended with two edges 1e-8 apart without it).
  double clearance_floor = 0.5;
  void validate() const;
  std::string to_string() const;
};

/// converged: the curve is critical (criticality at most FlowOptions::critical); settled: a step
/// lowered the energy by less than FlowOptions::tolerance of it (progress slowed, which is not
/// criticality); max_steps; no_descent: the line search found no lower, certified step.
enum class FlowTermination { converged, settled, max_steps, no_descent, interrupted };
const char* termination_name(FlowTermination t);

struct FlowSummary {
  FlowTermination termination = FlowTermination::max_steps;
  int steps = 0;
  long refused_trials = 0;  ///< trial steps the energy or the isotopy certificate refused
  double energy_initial = 0, energy = 0;
  /// At the last direction computed: the energy's first-order fall, as a fraction of it, for a
  /// move of one mean edge along it (0 at a critical curve; scale-free).
  double criticality = 0;
};

/// Called after every accepted step with the step number and the energy; false stops the flow.
using FlowCallback = std::function<bool(int step, double energy)>;

/// Moves `link` down the energy (in place): the gradient in the chosen metric with the
/// barycentre and (to first order) the edge lengths or the total length held, a backtracking
/// line search on the energy, the lengths restored after each step (Newton on the edge lengths,
/// or a rescaling about the barycentre), every accepted step certified free of strand passages. Throws std::invalid_argument for a curve that meets
/// itself or bad options.
FlowSummary flow(geom::Link& link, const FlowOptions& options = {}, const FlowCallback& callback = {});

}  // namespace taut::relax
