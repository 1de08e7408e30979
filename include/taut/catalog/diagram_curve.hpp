#pragma once
// Curves from diagram codes (`taut make "pd:..."`, `taut make "dt:4 6 2"`): a straight-line
// planar drawing of the diagram (Tutte's barycentric embedding of its triangulated map, outer
// face on a circle, reweighted once by its edge lengths), each strand lifted above or below the
// plane at its crossings, then smoothed.

#include <string>
#include <vector>

#include "taut/geom/link.hpp"
#include "taut/topology/pd_code.hpp"

namespace taut::catalog {

/// The PD code of a knot given by its Dowker-Thistlethwaite code (the even labels paired with
/// 1, 3, 5, ...; a negative entry flips that crossing). The planar embedding is found by trying
/// both turning senses at every crossing until the map is planar (V - E + F = 2); the crossing
/// signs are defined up to mirror image, as the DT code defines the knot. Throws
/// std::invalid_argument for codes that are not a permutation of 2, 4, ..., 2n or that no planar
/// diagram realizes.
topology::PdCode pd_from_dt(const std::vector<int>& dt);

/// Parses "4 6 2", "[4, 6, 2]" or "4,6,2"; throws std::invalid_argument.
std::vector<int> parse_dt_code(const std::string& text);

/// A closed polygon for each component of the diagram: its projection is the planar drawing, and
/// at each crossing the over strand is lifted by h and the under strand lowered by h (h a
/// quarter of the shortest edge of the drawing); then each component is resampled by a spline
/// to `vertices_per_crossing` vertices per crossing it passes, unless that changes its knot type;
/// then resampled on the polygon itself, unless that does too; then the polygon as drawn. Throws
/// io::ParseError (via the PD checks) or std::invalid_argument.
geom::Link curve_from_pd(const topology::PdCode& code, int vertices_per_crossing = 12);

/// The curve redrawn from its own diagram: projected along `directions` views (the seeds of
/// topology::ProjectionOptions from its default on), simplified by Reidemeister moves, the
/// diagram with the fewest crossings drawn as curve_from_pd does. The same knot or link, usually
/// much thicker than a coarse or crumpled input (a minimal stick knot's Rop_p drops from
/// thousands to hundreds). Throws std::invalid_argument when the curve cannot be projected or its
/// diagram has no crossings.
geom::Link redraw_from_diagram(const geom::Link& link, int vertices_per_crossing = 12, int directions = 32);

}  // namespace taut::catalog
