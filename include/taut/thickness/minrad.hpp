#pragma once
// Rawdon's MinRad (Ashton et al. Def. 2.1, eq. 2-1), turning angles and the length gradient.

#include <Eigen/Core>
#include <vector>

#include "taut/geom/link.hpp"

namespace taut::thickness {

using geom::Vec3;

/// Turning angle at v between edges (prev -> v) and (v -> next), in [0, pi].
double turning_angle(const Vec3& prev, const Vec3& v, const Vec3& next);

/// MinRad+(v) = |next - v| / (2 tan(theta/2)); +inf when the three points are collinear and
/// straight, 0 when the curve folds back on itself.
double minrad_plus(const Vec3& prev, const Vec3& v, const Vec3& next);
/// MinRad-(v) = |v - prev| / (2 tan(theta/2)).
double minrad_minus(const Vec3& prev, const Vec3& v, const Vec3& next);

struct MinRadValue {
  double value = 0;
  /// Gradient with respect to (prev, v, next); meaningful only where value is finite and > 0.
  Eigen::Matrix<double, 9, 1> gradient = Eigen::Matrix<double, 9, 1>::Zero();
};
/// MinRad+ with its gradient (Ashton et al. Prop. 3.4).
MinRadValue minrad_plus_with_gradient(const Vec3& prev, const Vec3& v, const Vec3& next);
MinRadValue minrad_minus_with_gradient(const Vec3& prev, const Vec3& v, const Vec3& next);

/// MinRad-, MinRad+ at one vertex. Both +inf at the ends of an open component.
struct VertexMinRad {
  double minus = 0, plus = 0;
  double value() const { return minus < plus ? minus : plus; }
};

/// Per component, per vertex.
std::vector<std::vector<VertexMinRad>> vertex_minrads(const geom::Link& link);

/// Per component, per vertex turning angles (0 at the ends of open components).
std::vector<std::vector<double>> turning_angles(const geom::Link& link);

/// Gradient of the length of a component with respect to its vertices (Prop. 3.2), n x 3.
geom::Vertices length_gradient(const geom::Component& c);

}  // namespace taut::thickness
