#pragma once
// (Private to src/relax.) The edges of a link with their ends as global vertex indices (the
// stacked layout of tighten::flatten: components in order), shared by the energy, the metric and
// the flow's length constraints.

#include <Eigen/Core>
#include <vector>

#include "taut/geom/link.hpp"

namespace taut::relax::detail {

struct Edge {
  int a = 0, b = 0;  ///< global indices of the edge's start and end
  geom::Vec3 mid, t;  ///< midpoint, unit tangent
  double length = 0;

  bool shares_a_vertex_with(const Edge& o) const { return a == o.a || a == o.b || b == o.a || b == o.b; }
  /// The gradient of the edge's length in the stacked layout (size 3V): -t at a, +t at b.
  Eigen::VectorXd length_gradient(long size) const {
    Eigen::VectorXd r = Eigen::VectorXd::Zero(size);
    r.segment<3>(3L * b) += t;
    r.segment<3>(3L * a) -= t;
    return r;
  }
};

inline std::vector<Edge> edges_of(const geom::Link& link) {
  std::vector<Edge> out;
  int first = 0;
  for (const auto& c : link.components) {
    for (int e = 0; e < c.edge_count(); ++e) {
      const geom::Vec3 p = c.vertex(e), q = c.vertex(c.edge_end(e));
      Edge edge;
      edge.a = first + e;
      edge.b = first + c.edge_end(e);
      edge.mid = 0.5 * (p + q);
      edge.length = (q - p).norm();
      edge.t = (q - p) / edge.length;
      out.push_back(edge);
    }
    first += c.vertex_count();
  }
  return out;
}

/// The vertices in the stacked order.
inline std::vector<geom::Vec3> vertices_of(const geom::Link& link) {
  std::vector<geom::Vec3> x;
  for (const auto& c : link.components)
    for (int i = 0; i < c.vertex_count(); ++i) x.push_back(c.vertex(i));
  return x;
}

}  // namespace taut::relax::detail
