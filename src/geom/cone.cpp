#include "taut/geom/cone.hpp"

#include <algorithm>
#include <cmath>

namespace taut::geom {

DirectionCone bounding_cone(const std::vector<Vec3>& directions) {
  DirectionCone cone;
  Vec3 sum = Vec3::Zero();
  for (const Vec3& d : directions) {
    if (!d.allFinite() || d.squaredNorm() == 0) return cone;
    sum += d;
  }
  if (!(sum.norm() > 1e-9)) return cone;
  cone.axis = sum.normalized();
  double widest = 0;
  for (const Vec3& d : directions) widest = std::max(widest, std::acos(std::clamp(cone.axis.dot(d), -1.0, 1.0)));
  cone.half_angle = widest;
  return cone;
}

}  // namespace taut::geom
