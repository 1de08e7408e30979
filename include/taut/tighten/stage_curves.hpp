#pragma once
// The polygon each stage of a tightening pipeline starts from: every K-th vertex of the input
// (a coarse start), the curve resampled to a number of vertices per unit ropelength (refinement),
// or back to given vertex counts (the doublings after a coarse start). Each keeps the knot type:
// the coarse polygon is identified, a resampled one must stay well inside the old tube.

#include <optional>
#include <vector>

#include "taut/geom/link.hpp"
#include "taut/topology/identify.hpp"

namespace taut::tighten {

/// A resampled polygon must stay this many tube radii inside the old tube, so that it is the
/// same knot.
constexpr double kResampleTube = 0.25;
/// Refinement refuses to go beyond this many vertices.
constexpr int kMaxResampledVertices = 1'000'000;

/// Every K-th vertex of each component, checked to have the invariants of `type` (subsampling an
/// untight curve can change its knot type). Throws std::invalid_argument saying why not.
geom::Link coarsened(const geom::Link& link, int k, const std::optional<topology::Identification>& type);

/// Resampled to `rate` vertices per unit of its own ropelength at stiffness tau. Throws
/// std::invalid_argument when the curve intersects itself or the resampling leaves the tube.
geom::Link refined(const geom::Link& link, double rate, double tau);

/// Resampled to the given vertex count per component, with the tube check (a spline first; where it
/// bulges out of a coarse polygon's tube, points at equal arc length on the polygon itself; where
/// those cut its corners too deep and the counts grow, the edges subdivided). Throws as refined().
geom::Link resampled_within_tube(const geom::Link& link, const std::vector<int>& counts, double tau);

}  // namespace taut::tighten
