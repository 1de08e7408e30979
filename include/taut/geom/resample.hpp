#pragma once
// Resampling a polygon to another number of vertices (refinement stages of the tightener): a cubic
// spline through the vertices (periodic for closed components, natural for open ones) with chord
// length parameters, sampled at equal arc length. The spline has continuous curvature, so the
// new polygon's turning angles follow the curvature of the old one instead of repeating its
// corners (this is what keeps MinRad in step with the vertex spacing); open components keep their
// end points.

#include <vector>

#include "taut/geom/link.hpp"

namespace taut::geom {

/// The component resampled to `vertices` vertices (>= 3 closed, >= 2 open). Colours are dropped
/// unless there is one for the whole component. Throws std::invalid_argument.
Component resample(const Component& c, int vertices);

/// The component resampled to `vertices` points at equal arc length along the polygon itself
/// (linear interpolation): the new vertices lie on the old polygon, so the curve moves only by
/// the corners the new edges cut. The fall-back when the spline moves a coarse polygon too far.
Component resample_polygon(const Component& c, int vertices);

/// The component with `vertices` >= its own count: every old vertex kept and the new ones placed
/// evenly on the edges, each edge getting a share of them by its length (the largest remainders
/// first). The polygon is the same point set, so it is the same knot at any thickness: the exact
/// fall-back when both resamplings above cut a coarse polygon's corners too deep.
Component subdivide(const Component& c, int vertices);

/// A coarse polygon (a stick knot) with each corner replaced by a quadratic Bezier arc from the
/// point at distance c before the corner to the point at distance c after it (`points_per_corner`
/// points): c = `gap_fraction` x the smallest distance between non-adjacent edges, and at most a
/// third of the shorter edge. Each arc lies in its corner's triangle, which no other edge meets
/// (it is inside the ball of radius c < gap around the corner), so the curve keeps its knot type,
/// and it moves by less than c. A spline through the corners of a stick knot does not: it
/// overshoots across neighbouring strands and changes the type of most of the 249 minimal stick
/// knots. With `fill_straight_parts` the straight parts between the arcs get points at about the
/// arcs' spacing (many, for a thin stick knot); without, they stay single edges. Closed
/// components only; throws std::invalid_argument otherwise.
Component round_corners(const Component& c, double gap_fraction = 0.4, int points_per_corner = 5,
                        bool fill_straight_parts = true);

/// The vertex count of each component at `per_unit_length` vertices per unit of its length (at
/// least `minimum`): the counts resample(link, per_unit_length, minimum) gives.
std::vector<int> resample_counts(const Link& link, double per_unit_length, int minimum = 12);

/// Every component resampled so that it has about `per_unit_length` vertices per unit of its
/// length (at least `minimum`). Constraint lines are dropped (they name vertices by index).
Link resample(const Link& link, double per_unit_length, int minimum = 12);

/// Largest distance from a vertex of `b` to the polygon `a` and back: how far resampling moved the
/// curve (the new curve lies in the tube of that radius around the old one).
double hausdorff_distance(const Link& a, const Link& b);

}  // namespace taut::geom
