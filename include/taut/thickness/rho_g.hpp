#pragma once
// Global radius of curvature at the vertices of a polygon (Walker 2016 eqs. (7), (9), Remark 8,
// adapted to polygons).
//
//   rho_G(v_i) = min( MinRad(v_i), min_j R_pt(v_i - v_j, tau_j) ),
//   R_pt(a, tau) = |a|^2 / (2 |a x tau|),
//
// with tau_j the unit bisector of the edge directions at v_j, and j over the vertices both of
// whose arcs to v_i turn by at least pi/2 (counting the vertices strictly between). Nearer
// vertices only resample the local curvature, which MinRad already measures; every minimiser of
// the smooth point-tangent radius that is not local has chord orthogonal to tau_j and so, by
// Fenchel's theorem, arcs turning by at least pi/2.

#include <vector>

#include "taut/geom/link.hpp"

namespace taut::thickness {

/// R_pt(a, tau) for a unit tangent tau; +inf when a is parallel to tau.
double point_tangent_radius(const geom::Vec3& a, const geom::Vec3& tau);

/// Unit tangent at each vertex: the bisector of the adjacent edge directions (the edge direction
/// at the ends of an open component).
std::vector<std::vector<geom::Vec3>> vertex_tangents(const geom::Link& link);

/// min over all vertices of rho_G: a nearest-first search with radius 2 x (best so far), since
/// R_pt(a, tau) >= |a| / 2. Fast (n log n on knots); this is what `taut measure` reports.
double min_global_radius_of_curvature(const geom::Link& link);

/// rho_G per component per vertex, computed with a vertex tree. Every vertex needs all partners
/// within twice its own value, so this is quadratic for finely sampled round curves.
std::vector<std::vector<double>> global_radius_of_curvature(const geom::Link& link);

/// The same by testing every vertex pair; for tests.
std::vector<std::vector<double>> global_radius_of_curvature_brute_force(const geom::Link& link);

}  // namespace taut::thickness
