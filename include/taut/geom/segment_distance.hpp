#pragma once
// Closest points between segments and from a point to a segment, with gradients.

#include <Eigen/Core>

#include "taut/geom/link.hpp"

namespace taut::geom {

/// Result of a closest-point query between segments [p0,p1] and [q0,q1].
/// The closest points are p = (1-s) p0 + s p1 and q = (1-t) q0 + t q1.
struct SegmentPair {
  double s = 0, t = 0;
  double distance = 0;
  Vec3 p, q;
  /// True when the segments are parallel (to rounding), so that the minimum may be attained on a
  /// whole interval of pairs; s, t is then one of them.
  bool parallel = false;
};

/// Closest points between two segments. Robust for parallel, degenerate (zero-length) and
/// intersecting segments.
SegmentPair closest_points(const Vec3& p0, const Vec3& p1, const Vec3& q0, const Vec3& q1);

/// Gradient of |p - q| with respect to (p0, p1, q0, q1), holding s and t fixed (Ashton et al.
/// Prop. 3.3 without the factor 1/2). Zero when the distance is zero.
Eigen::Matrix<double, 12, 1> distance_gradient(const SegmentPair& pair);

struct PointSegment {
  double t = 0;  ///< closest point q = (1-t) q0 + t q1
  double distance = 0;
  Vec3 q;
};

PointSegment closest_point(const Vec3& x, const Vec3& q0, const Vec3& q1);

/// Gradient of |x - q| with respect to (x, q0, q1), holding t fixed.
Eigen::Matrix<double, 9, 1> distance_gradient(const Vec3& x, const PointSegment& ps);

}  // namespace taut::geom
