#pragma once
// The relaxation of a start curve: the one entry point behind `taut relax`, `taut make --relax`,
// the tightening pipeline's relax stage and the atlas's starts (issue 31).
//
// Two phases of the flow (flow.hpp): the discrete energy samples edge ends, so where strands pass
// closer than about an edge (the crossings of a diagram drawing) it cannot see them and the flow
// may press them together. The first phase therefore runs at the input's resolution, until the
// clearance reaches `gap` mean edges of the relaxed resolution (at most `gap_steps` steps); then
// the curve is resampled to `vertices` and flowed until the energy settles. Measured on the 249
// knot drawings of ../shared/data/knotinfo_subset (12 vertices per crossing passage, relaxed at
// 6): all types kept, Rop_p 1.27x the tables' median (1.6x the worst), against 4.5x drawn;
// relaxing at 6 per passage without the first phase pressed 12 of them to 10-34x.

#include <functional>
#include <string>

#include "taut/geom/link.hpp"
#include "taut/relax/flow.hpp"

namespace taut::relax {

struct RelaxOptions {
  /// The flow of both phases. Its energy defaults to (alpha, beta) = (4, 8): sharper than the
  /// paper's (2, 4.5), it is closer to thickness (median Rop_p over the table 1.24x against 2.4x
  /// for (2, 4.5), (3, 6.5) 1.36x; on the 249 drawings) and its powers are products and roots.
  FlowOptions flow = default_flow();
  /// The relaxed curve's vertices, over all components (each gets its share of the length); 0:
  /// as many as the input has.
  int vertices = 0;
  /// The first phase ends when the clearance is this many mean edges of the relaxed curve.
  double gap = 0.5;
  int gap_steps = 40;

  static FlowOptions default_flow();
  void validate() const;
  std::string to_string() const;
};

struct RelaxSummary {
  FlowSummary gap_phase, flow;  ///< the two phases (the first has no steps when it was not needed)
  int steps = 0;                ///< both phases
  int vertices_initial = 0, vertices = 0;
  double ropelength_initial = 0, ropelength = 0;  ///< Rop_p before and after
  double energy_initial = 0, energy = 0;          ///< at the input's and at the relaxed resolution
  bool interrupted = false;
};

/// Called after every step with the phase (0 or 1), the step within it, the energy and the curve
/// now; false stops the relaxation (the curve is left where it is, summary.interrupted).
using RelaxCallback = std::function<bool(int phase, int step, double energy, const geom::Link& curve)>;

/// Relaxes `link` in place (see above). Every step is certified an isotopy; the resampling
/// between the phases is checked to keep the curve's invariants (std::invalid_argument when it
/// would not: more `vertices` are needed). Throws std::invalid_argument for bad options or a
/// curve that meets itself.
RelaxSummary relax_curve(geom::Link& link, const RelaxOptions& options = {}, const RelaxCallback& callback = {});

}  // namespace taut::relax
