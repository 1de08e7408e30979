#include "taut/tighten/equilateral.hpp"

#include "taut/tighten/rigidity.hpp"

namespace taut::tighten {
namespace {

// Relative edge-length deviations r_i = (l_i - lbar) / lbar and unit edge vectors of a component.
struct EdgeDeviation {
  Eigen::VectorXd r;
  Eigen::Matrix<double, Eigen::Dynamic, 3> unit;
  double mean = 0;
};

EdgeDeviation deviations(const geom::Component& c) {
  const int m = c.edge_count();
  EdgeDeviation d;
  d.r.resize(m);
  d.unit.resize(m, 3);
  double total = 0;
  for (int e = 0; e < m; ++e) {
    const geom::Vec3 v = c.vertex(c.edge_end(e)) - c.vertex(e);
    const double len = v.norm();
    d.r[e] = len;
    d.unit.row(e) = len > 0 ? Eigen::RowVector3d((v / len).transpose()) : Eigen::RowVector3d::Zero();
    total += len;
  }
  d.mean = m > 0 ? total / m : 0;
  if (d.mean > 0) d.r = (d.r.array() - d.mean) / d.mean;
  return d;
}

}  // namespace

double equilateral_energy(const geom::Link& link, double weight) {
  double e = 0;
  for (const auto& c : link.components) {
    const auto d = deviations(c);
    e += 0.5 * weight * d.mean * d.r.squaredNorm();  // (l - lbar)^2 / lbar = lbar r^2
  }
  return e;
}

Eigen::VectorXd equilateral_gradient(const geom::Link& link, double weight) {
  Eigen::VectorXd g = Eigen::VectorXd::Zero(3 * link.vertex_count());
  const std::vector<int> off = vertex_offsets(link);
  for (int k = 0; k < link.component_count(); ++k) {
    const auto& c = link.components[k];
    const auto d = deviations(c);
    const int m = c.edge_count();
    if (m == 0) continue;
    // Eq_c = (w/2) sum (l_i - lbar)^2 / lbar: d/dl_i = w r_i - (w/2) |r|^2 / m (through lbar;
    // the sum of the r_i vanishes).
    const double through_mean = 0.5 * weight * d.r.squaredNorm() / m;
    for (int e = 0; e < m; ++e) {
      const double coefficient = weight * d.r[e] - through_mean;
      const Eigen::Vector3d u = coefficient * d.unit.row(e).transpose();
      g.segment<3>(3 * (off[k] + c.edge_end(e))) += u;
      g.segment<3>(3 * (off[k] + e)) -= u;
    }
  }
  return g;
}

}  // namespace taut::tighten
