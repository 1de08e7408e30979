#pragma once
// Bounding cones of sets of unit directions (the tangents under a tree node), for pruning
// searches whose candidates must make a given angle with a tangent.

#include <numbers>
#include <vector>

#include "taut/geom/link.hpp"

namespace taut::geom {

struct DirectionCone {
  Vec3 axis = Vec3::Zero();
  double half_angle = std::numbers::pi;  ///< every direction is within this angle of the axis
  /// Whether the cone is narrower than a half space (only then does it bound anything useful).
  bool narrow() const { return half_angle < std::numbers::pi / 2; }
};

/// The cone about the normalized sum of the directions whose half angle is the widest angle to
/// it. Unbounded (half angle pi) when a direction is zero or not finite, or they nearly cancel.
DirectionCone bounding_cone(const std::vector<Vec3>& directions);

}  // namespace taut::geom
