#include "taut/fem/global_curvature.hpp"

#include <cmath>
#include <limits>

#include "taut/fem/bending.hpp"
#include "taut/thickness/rho_g.hpp"

namespace taut::fem {

std::vector<Vec3> node_tangents(const P2Curve& curve) {
  std::vector<Vec3> t(curve.node_count(), Vec3::Zero());
  for (int e = 0; e < curve.element_count(); ++e) {
    const auto n = curve.element_nodes(e);
    const Vec3 a = curve.node(n[0]), m = curve.node(n[1]), b = curve.node(n[2]);
    for (int k = 0; k < 3; ++k) {
      const auto d = shape_derivative(0.5 * k);
      t[n[k]] += (d[0] * a + d[1] * m + d[2] * b).normalized();
    }
  }
  for (Vec3& v : t) v.normalize();
  return t;
}

Eigen::VectorXd global_radius_of_curvature(const P2Curve& curve) {
  const int n = curve.node_count();
  const std::vector<Vec3> tau = node_tangents(curve);
  const Eigen::VectorXd kappa = weak_curvature(curve);
  Eigen::VectorXd rho(n);
  for (int i = 0; i < n; ++i) {
    const double k = kappa.segment<3>(3 * i).norm();
    double best = k > 0 ? 1 / k : std::numeric_limits<double>::infinity();
    const Vec3 x = curve.node(i);
    for (int j = 0; j < n; ++j) {
      if (j == i) continue;
      const Vec3 a = x - curve.node(j);
      if (0.5 * a.norm() >= best) continue;  // R_pt >= |a| / 2
      best = std::min(best, thickness::point_tangent_radius(a, tau[j]));
    }
    rho[i] = best;
  }
  return rho;
}

}  // namespace taut::fem
