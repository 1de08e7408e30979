#pragma once
// A curve discretized by continuous piecewise quadratic (P2) finite elements (Walker §4.1):
// element e has an end node, a midpoint node and the next end node. Open curves with N elements
// have 2N + 1 nodes; closed curves 2N (the last element ends at node 0). Data only.

#include <Eigen/Core>
#include <array>
#include <functional>
#include <vector>

#include "taut/geom/link.hpp"

namespace taut::fem {

using Vec3 = Eigen::Vector3d;

struct P2Curve {
  /// Node coordinates, flat: node i is x.segment<3>(3 i).
  Eigen::VectorXd x;
  bool closed = false;

  int element_count() const { return closed ? node_count() / 2 : (node_count() - 1) / 2; }
  int node_count() const { return static_cast<int>(x.size() / 3); }
  Vec3 node(int i) const { return x.segment<3>(3 * i); }
  /// The three nodes of element e: start, midpoint, end.
  std::array<int, 3> element_nodes(int e) const {
    const int end = 2 * e + 2;
    return {2 * e, 2 * e + 1, closed && end == node_count() ? 0 : end};
  }
  /// True for the two end nodes of an open curve.
  bool is_boundary_node(int i) const { return !closed && (i == 0 || i == node_count() - 1); }
};

/// The Lagrange interpolant of alpha: [0, 1] -> R^3 with `elements` uniform elements (nodes at
/// t = k / (2 N)). Closed curves must have alpha(0) = alpha(1); the node at t = 1 is dropped.
P2Curve interpolate(const std::function<Vec3(double)>& alpha, int elements, bool closed);

/// The P2 curve through the vertices of a polygon component: each edge becomes an element whose
/// midpoint node is the edge midpoint (a straight element). Used to start from a curve file.
P2Curve from_polygon(const geom::Component& polygon);

/// The P2 curve through equal arc-length points of a spline through the polygon's vertices
/// (geom::resample): they become the end and midpoint nodes of `elements` elements.
P2Curve from_spline(const geom::Component& polygon, int elements);

/// The P2 curve with every element split in two at its parameter midpoint (exact: the new
/// nodes lie on the old quadratic pieces).
P2Curve refine(const P2Curve& curve);

/// The curve sampled at `per_element` equal parameter steps per element, as a polygon.
geom::Component sample(const P2Curve& curve, int per_element);

/// How far the curve is from its sample polygon (sample(curve, per_element)) at most: on an
/// element x'' = 4 (x0 - 2 xm + x1) is constant, and a quadratic strays from its chord over a
/// parameter interval h by at most |x''| h^2 / 8, here |x0 - 2 xm + x1| / (2 per_element^2).
double chord_deviation_bound(const P2Curve& curve, int per_element);

// ---- reference element and quadrature ----

/// Shape functions on the reference element [0, 1] (nodes at 0, 1/2, 1) and their derivatives.
std::array<double, 3> shape(double xi);
std::array<double, 3> shape_derivative(double xi);

/// Gauss-Legendre rule on [0, 1] with four points (exact for degree 7). No point falls on a
/// node, so a node is never its own quadrature point.
inline constexpr int kQuadraturePoints = 4;
const std::array<double, kQuadraturePoints>& quadrature_points();
const std::array<double, kQuadraturePoints>& quadrature_weights();

/// One quadrature point of one element, evaluated on a curve.
struct QuadraturePoint {
  Vec3 position;
  Vec3 tangent;       ///< unit tangent tau
  double jacobian;    ///< |d position / d xi|
  double weight;      ///< Gauss weight times jacobian: ds
  std::array<double, 3> phi;   ///< shape functions at the point
  std::array<double, 3> dphi;  ///< d phi / d xi (divide by jacobian for d/ds)
};

/// The quadrature points of element e.
std::array<QuadraturePoint, kQuadraturePoints> element_quadrature(const P2Curve& curve, int e);

/// Position and parameter derivative of element e at xi.
Vec3 element_position(const P2Curve& curve, int e, double xi);

/// Length of each element (by quadrature).
Eigen::VectorXd element_lengths(const P2Curve& curve);

}  // namespace taut::fem
