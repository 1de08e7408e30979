#include "taut/fem/constraints.hpp"

#include <cmath>
#include <vector>

namespace taut::fem {

SparseMatrix length_jacobian(const P2Curve& curve) {
  std::vector<Eigen::Triplet<double>> t;
  t.reserve(static_cast<size_t>(curve.element_count()) * 9);
  for (int e = 0; e < curve.element_count(); ++e) {
    const auto nodes = curve.element_nodes(e);
    Eigen::Matrix3d rows = Eigen::Matrix3d::Zero();  // row a: d|E| / d node a
    for (const auto& q : element_quadrature(curve, e))
      for (int a = 0; a < 3; ++a) rows.row(a) += (q.weight / q.jacobian * q.dphi[a]) * q.tangent.transpose();
    for (int a = 0; a < 3; ++a)
      for (int c = 0; c < 3; ++c) t.emplace_back(e, 3 * nodes[a] + c, rows(a, c));
  }
  SparseMatrix m(curve.element_count(), curve.x.size());
  m.setFromTriplets(t.begin(), t.end());
  return m;
}

ElementConstraint surface_constraint(const P2Curve& curve, const surface::Surface& surface,
                                     bool with_jacobian) {
  ElementConstraint out;
  out.values = Eigen::VectorXd::Zero(curve.element_count());
  std::vector<Eigen::Triplet<double>> t;
  if (with_jacobian) t.reserve(static_cast<size_t>(curve.element_count()) * 9);
  for (int e = 0; e < curve.element_count(); ++e) {
    const auto nodes = curve.element_nodes(e);
    Eigen::Matrix3d rows = Eigen::Matrix3d::Zero();
    for (const auto& q : element_quadrature(curve, e)) {
      const surface::DistanceSample s = surface.signed_distance(q.position);
      out.values[e] += q.weight * s.value;
      if (!with_jacobian) continue;
      for (int a = 0; a < 3; ++a)
        rows.row(a) += (q.weight * q.phi[a]) * s.gradient.transpose() +
                       (q.weight / q.jacobian * q.dphi[a] * s.value) * q.tangent.transpose();
    }
    if (with_jacobian)
      for (int a = 0; a < 3; ++a)
        for (int c = 0; c < 3; ++c) t.emplace_back(e, 3 * nodes[a] + c, rows(a, c));
  }
  if (with_jacobian) {
    out.jacobian.resize(curve.element_count(), curve.x.size());
    out.jacobian.setFromTriplets(t.begin(), t.end());
  }
  return out;
}

double surface_attraction(const P2Curve& curve, const surface::Surface& surface, double eps0,
                          Eigen::VectorXd* gradient) {
  double total = 0;
  for (int e = 0; e < curve.element_count(); ++e) {
    const auto nodes = curve.element_nodes(e);
    for (const auto& q : element_quadrature(curve, e)) {
      const surface::DistanceSample s = surface.distance(q.position);
      const double g = std::sqrt(eps0 * eps0 + s.value * s.value);
      total += q.weight * g;
      if (!gradient) continue;
      for (int a = 0; a < 3; ++a)
        gradient->segment<3>(3 * nodes[a]) += (q.weight * q.phi[a] * s.value / g) * s.gradient +
                                              (q.weight / q.jacobian * q.dphi[a] * g) * q.tangent;
    }
  }
  return total;
}

}  // namespace taut::fem
