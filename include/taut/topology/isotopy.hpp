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
// The fall-back: when the cheap test fails, the motion is split in halves at the intermediate
// polygon and each half is certified the same way, recursively up to a depth limit. A motion
// that is not certified is not proven to cross; it is merely not proven safe.

#include <string>

#include "taut/geom/link.hpp"

namespace taut::topology {

struct IsotopyOptions {
  /// Largest number of bisections of the motion in the fall-back (2^depth sub-steps at most).
  int max_depth = 12;
  void validate() const;
  std::string to_string() const;
};

struct IsotopyCertificate {
  bool certified = false;
  double max_displacement = 0;  ///< largest vertex displacement of the whole step
  double clearance = 0;         ///< delta of the start polygon
  int depth = 0;                ///< 0 when the cheap test sufficed
  int substeps = 0;             ///< sub-steps certified by the cheap test
};

/// Clearance delta of a polygon (see above); 0 when it touches or folds on itself.
double clearance(const geom::Link& link);

/// Certifies the linear motion before -> after (same components, same vertex counts; throws
/// std::invalid_argument otherwise).
IsotopyCertificate certify_isotopy(const geom::Link& before, const geom::Link& after,
                                   const IsotopyOptions& options = {});

}  // namespace taut::topology
