#include "taut/relax/relax.hpp"

#include <fmt/format.h>

#include <algorithm>
#include <cmath>
#include <stdexcept>
#include <vector>

#include "taut/tighten/stage_curves.hpp"
#include "taut/thickness/thickness.hpp"
#include "taut/topology/isotopy.hpp"

namespace taut::relax {
namespace {

// Each component's share of `total` vertices by its length (at least 3, or 2 when open).
std::vector<int> shares(const geom::Link& link, int total) {
  std::vector<int> counts;
  const double length = link.length();
  for (const auto& c : link.components) {
    const int least = c.closed ? 3 : 2;
    counts.push_back(std::max(least, static_cast<int>(std::lround(total * geom::component_length(c) / length))));
  }
  return counts;
}

}  // namespace

FlowOptions RelaxOptions::default_flow() {
  FlowOptions f;
  f.energy.alpha = 4;
  f.energy.beta = 8;
  f.max_steps = 200;
  f.tolerance = 1e-5;
  return f;
}

void RelaxOptions::validate() const {
  flow.validate();
  if (vertices < 0) throw std::invalid_argument("RelaxOptions.vertices must be >= 0 (0: the input's count)");
  if (!(gap >= 0) || !std::isfinite(gap)) throw std::invalid_argument("RelaxOptions.gap must be >= 0");
  if (gap_steps < 0) throw std::invalid_argument("RelaxOptions.gap_steps must be >= 0");
}

std::string RelaxOptions::to_string() const {
  return fmt::format("{} vertices={} gap={:g} gap_steps={}", flow.to_string(), vertices, gap, gap_steps);
}

RelaxSummary relax_curve(geom::Link& link, const RelaxOptions& options, const RelaxCallback& callback) {
  options.validate();
  geom::validate_link(link);
  RelaxSummary s;
  s.vertices_initial = link.vertex_count();
  s.ropelength_initial = thickness::measure_thickness(link).ropelength;
  const int target = options.vertices > 0 ? options.vertices : link.vertex_count();
  const double gap = options.gap * link.length() / target;
  auto phase = [&](int index) -> FlowCallback {
    return [&callback, &link, index, gap](int step, double energy) {
      if (callback && !callback(index, step, energy, link)) return false;
      return index == 1 || topology::clearance(link) < gap;
    };
  };
  if (options.gap_steps > 0 && topology::clearance(link) < gap) {
    FlowOptions first = options.flow;
    first.max_steps = options.gap_steps;
    s.gap_phase = flow(link, first, phase(0));
    s.energy_initial = s.gap_phase.energy_initial;
    // The phase's own stop (the gap reached) reports as interrupted: only the caller's counts.
    s.interrupted = callback && s.gap_phase.termination == FlowTermination::interrupted &&
                    topology::clearance(link) < gap;
    if (s.interrupted) {
      s.steps = s.gap_phase.steps;
      s.vertices = link.vertex_count();
      s.energy = s.gap_phase.energy;
      s.ropelength = thickness::measure_thickness(link).ropelength;
      return s;
    }
  }
  if (options.vertices > 0 && options.vertices != link.vertex_count()) {
    try {
      link = tighten::resampled_within_tube(link, shares(link, options.vertices), 1.0);
    } catch (const std::invalid_argument& e) {
      throw std::invalid_argument(fmt::format("cannot resample to {} vertices keeping the curve's type ({}): "
                                              "ask for more vertices",
                                              options.vertices, e.what()));
    }
  }
  s.flow = flow(link, options.flow, phase(1));
  if (s.gap_phase.steps == 0) s.energy_initial = s.flow.energy_initial;
  s.interrupted = s.flow.termination == FlowTermination::interrupted;
  s.steps = s.gap_phase.steps + s.flow.steps;
  s.vertices = link.vertex_count();
  s.energy = s.flow.energy;
  s.ropelength = thickness::measure_thickness(link).ropelength;
  return s;
}

}  // namespace taut::relax
