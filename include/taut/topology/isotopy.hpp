#pragma once
// Certificate that the straight-line motion of every vertex from one polygon to another is an
// isotopy: no two edges pass through each other on the way. Shared by every solver that moves
// curves (tightening, FEM).
//
// The cheap test: let delta be the clearance of the start polygon, the smallest of
//   - distances between edges that share no vertex, and
//   - distances from each vertex to the edge that follows (or precedes) its neighbour, i.e. the
//     far end of one of two adjacent edges to the other edge (0 exactly when the turning angle is
//     pi, so adjacent edges cannot fold onto each other while it stays positive).
// Along the linear homotopy every point of the polygon moves by at most the largest vertex
// displacement m. If 2 m < delta, no distance counted in delta reaches zero, so no two edges
// meet except at shared vertices: the motion is an isotopy.
//
// The fall-backs: when the cheap test fails, the motion is split in halves at the intermediate
// polygon and each half is certified the same way, recursively up to a depth limit. When that
// fails too, the exact check decides: on the linear homotopy two edges can only meet at a time
// when their four endpoints are coplanar (a cubic in t); every such time in [0, 1] is found and
// the edges' distance there is measured (coplanar motions: the times an endpoint is collinear
// with the other edge, a quadratic). Adjacent edges fold (turning angle pi) only when their
// cross product vanishes (quadratics) with the edges pointing the same way. Edge pairs are
// culled with the tree over the boxes each edge sweeps. A motion passing the exact check is
// certified; one failing it has two edges meet (to a relative 1e-12) on the way.
//
// With a margin (IsotopyOptions::margin) the cheap test asks 2 m + margin < delta, on the whole
// motion or on its bisected halves, and the exact check is not used.

#include <string>

#include "taut/geom/link.hpp"

namespace taut::topology {

struct IsotopyOptions {
  /// Largest number of bisections of the motion in the fall-back (2^depth sub-steps at most).
  int max_depth = 12;
  /// The exact check after the bisection (used only without a margin: it decides meeting, not
  /// keeping a distance).
  bool exact_fallback = true;
  /// The distance the pairs counted in delta must keep throughout the motion (0: only that they
  /// do not meet). The cheap test becomes 2 m + margin < delta. A curve within margin / 2 of the
  /// polygon (a P2 curve and its sample polygon, fem::chord_deviation_bound) then has no two arcs
  /// of non-adjacent chords meet.
  double margin = 0;
  void validate() const;
  std::string to_string() const;
};

struct IsotopyCertificate {
  bool certified = false;
  double max_displacement = 0;  ///< largest vertex displacement of the whole step
  double clearance = 0;         ///< delta of the start polygon
  int depth = 0;                ///< 0 when the cheap test sufficed
  int substeps = 0;             ///< sub-steps certified by the cheap test
  bool exact = false;           ///< the exact check was run (and decided)
  bool collision = false;       ///< the exact check found two edges meeting on the way
};

/// The exact check alone: true when no two non-adjacent edges meet and no turning angle reaches
/// pi on the linear motion before -> after (same shapes required).
bool motion_is_intersection_free(const geom::Link& before, const geom::Link& after);

/// Clearance delta of a polygon (see above); 0 when it touches or folds on itself.
double clearance(const geom::Link& link);

/// Certifies the linear motion before -> after (same components, same vertex counts; throws
/// std::invalid_argument otherwise).
IsotopyCertificate certify_isotopy(const geom::Link& before, const geom::Link& after,
                                   const IsotopyOptions& options = {});

}  // namespace taut::topology
