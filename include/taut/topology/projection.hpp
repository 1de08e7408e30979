#pragma once
// Projection of a space polygon to a link diagram: the curve is seen along a direction drawn at
// random (reproducibly, from a seed); crossings of the projected edges are found with the
// bounding-volume tree; each gets its over/under strands and its sign. A direction under which
// the diagram is not generic (a vertex projects onto an edge, edges overlap, three strands meet,
// a crossing's strands are at nearly the same height) is redrawn.
//
// Open components are closed by the straight segment between their ends (the "direct closure").

#include <cstdint>
#include <string>

#include "taut/geom/link.hpp"
#include "taut/topology/diagram.hpp"

namespace taut::topology {

struct ProjectionOptions {
  /// Seed of the sequence of view directions (the same seed gives the same diagram).
  std::uint64_t seed = 20261213;
  /// Directions tried before giving up on a generic one.
  int max_attempts = 64;
  /// Relative tolerance (of the curve's bounding-box diagonal) below which a projected distance
  /// or height difference counts as degenerate.
  double tolerance = 1e-9;
  void validate() const;
  std::string to_string() const;
};

struct Projection {
  Diagram diagram;
  geom::Vec3 direction = geom::Vec3::UnitZ();  ///< towards the viewer
  int attempts = 0;                            ///< directions drawn
};

/// Throws std::invalid_argument when the strands of the curve intersect or touch (closer than
/// the tolerance), and std::runtime_error when no generic direction was found.
Projection project(const geom::Link& link, const ProjectionOptions& options = {});

/// The link with every open component closed by the segment between its ends.
geom::Link direct_closure(const geom::Link& link);

}  // namespace taut::topology
