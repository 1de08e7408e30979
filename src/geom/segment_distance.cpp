#include "taut/geom/segment_distance.hpp"

#include <algorithm>
#include <cmath>

namespace taut::geom {
namespace {

double clamp01(double x) { return std::clamp(x, 0.0, 1.0); }

}  // namespace

SegmentPair closest_points(const Vec3& p0, const Vec3& p1, const Vec3& q0, const Vec3& q1) {
  const Vec3 d1 = p1 - p0;
  const Vec3 d2 = q1 - q0;
  const Vec3 r = p0 - q0;
  const double a = d1.squaredNorm();
  const double e = d2.squaredNorm();
  const double f = d2.dot(r);
  SegmentPair out;
  double s = 0, t = 0;
  if (a == 0 && e == 0) {
    s = t = 0;
  } else if (a == 0) {
    t = clamp01(f / e);
  } else {
    const double c = d1.dot(r);
    if (e == 0) {
      s = clamp01(-c / a);
    } else {
      const double b = d1.dot(d2);
      const double denom = a * e - b * b;  // = |d1 x d2|^2 >= 0
      // Parallel to rounding: the minimum is attained on an interval; start from s = 0.
      out.parallel = denom <= 1e-14 * a * e;
      s = out.parallel ? 0.0 : clamp01((b * f - c * e) / denom);
      t = (b * s + f) / e;
      if (t < 0) {
        t = 0;
        s = clamp01(-c / a);
      } else if (t > 1) {
        t = 1;
        s = clamp01((b - c) / a);
      }
    }
  }
  out.s = s;
  out.t = t;
  out.p = p0 + s * d1;
  out.q = q0 + t * d2;
  out.distance = (out.p - out.q).norm();
  return out;
}

Eigen::Matrix<double, 12, 1> distance_gradient(const SegmentPair& pair) {
  Eigen::Matrix<double, 12, 1> g = Eigen::Matrix<double, 12, 1>::Zero();
  if (pair.distance == 0) return g;
  const Vec3 u = (pair.p - pair.q) / pair.distance;
  g.segment<3>(0) = (1 - pair.s) * u;
  g.segment<3>(3) = pair.s * u;
  g.segment<3>(6) = -(1 - pair.t) * u;
  g.segment<3>(9) = -pair.t * u;
  return g;
}

PointSegment closest_point(const Vec3& x, const Vec3& q0, const Vec3& q1) {
  const Vec3 d = q1 - q0;
  const double e = d.squaredNorm();
  PointSegment out;
  out.t = e == 0 ? 0.0 : clamp01(d.dot(x - q0) / e);
  out.q = q0 + out.t * d;
  out.distance = (x - out.q).norm();
  return out;
}

Eigen::Matrix<double, 9, 1> distance_gradient(const Vec3& x, const PointSegment& ps) {
  Eigen::Matrix<double, 9, 1> g = Eigen::Matrix<double, 9, 1>::Zero();
  if (ps.distance == 0) return g;
  const Vec3 u = (x - ps.q) / ps.distance;
  g.segment<3>(0) = u;
  g.segment<3>(3) = -(1 - ps.t) * u;
  g.segment<3>(6) = -ps.t * u;
  return g;
}

}  // namespace taut::geom
