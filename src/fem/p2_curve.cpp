#include "taut/fem/p2_curve.hpp"

#include "taut/geom/resample.hpp"

#include <cmath>
#include <stdexcept>

namespace taut::fem {

P2Curve interpolate(const std::function<Vec3(double)>& alpha, int elements, bool closed) {
  if (elements < (closed ? 2 : 1)) throw std::invalid_argument("interpolate: too few elements");
  P2Curve c;
  c.closed = closed;
  const int nodes = closed ? 2 * elements : 2 * elements + 1;
  c.x.resize(3 * nodes);
  for (int i = 0; i < nodes; ++i) c.x.segment<3>(3 * i) = alpha(i / (2.0 * elements));
  return c;
}

P2Curve from_polygon(const geom::Component& polygon) {
  const int nv = polygon.vertex_count();
  const int ne = polygon.edge_count();
  P2Curve c;
  c.closed = polygon.closed;
  const int nodes = c.closed ? 2 * ne : 2 * ne + 1;
  c.x.resize(3 * nodes);
  for (int e = 0; e < ne; ++e) {
    const Vec3 a = polygon.vertex(e), b = polygon.vertex((e + 1) % nv);
    c.x.segment<3>(6 * e) = a;
    c.x.segment<3>(6 * e + 3) = 0.5 * (a + b);
  }
  if (!c.closed) c.x.segment<3>(3 * (nodes - 1)) = polygon.vertex(nv - 1);
  return c;
}

P2Curve from_spline(const geom::Component& polygon, int elements) {
  const int nodes = polygon.closed ? 2 * elements : 2 * elements + 1;
  const geom::Component sampled = geom::resample(polygon, nodes);
  P2Curve c;
  c.closed = polygon.closed;
  c.x.resize(3 * nodes);
  for (int i = 0; i < nodes; ++i) c.x.segment<3>(3 * i) = sampled.vertex(i);
  return c;
}

P2Curve refine(const P2Curve& curve) {
  const int ne = curve.element_count();
  P2Curve r;
  r.closed = curve.closed;
  const int nodes = r.closed ? 4 * ne : 4 * ne + 1;
  r.x.resize(3 * nodes);
  for (int e = 0; e < ne; ++e) {
    const auto n = curve.element_nodes(e);
    r.x.segment<3>(12 * e) = curve.node(n[0]);
    r.x.segment<3>(12 * e + 3) = element_position(curve, e, 0.25);
    r.x.segment<3>(12 * e + 6) = curve.node(n[1]);
    r.x.segment<3>(12 * e + 9) = element_position(curve, e, 0.75);
  }
  if (!r.closed) r.x.segment<3>(3 * (nodes - 1)) = curve.node(curve.node_count() - 1);
  return r;
}

geom::Component sample(const P2Curve& curve, int per_element) {
  const int ne = curve.element_count();
  geom::Component out;
  out.closed = curve.closed;
  const int n = ne * per_element + (curve.closed ? 0 : 1);
  out.vertices.resize(n, 3);
  for (int e = 0; e < ne; ++e)
    for (int k = 0; k < per_element; ++k)
      out.vertices.row(e * per_element + k) =
          element_position(curve, e, static_cast<double>(k) / per_element).transpose();
  if (!curve.closed) out.vertices.row(n - 1) = curve.node(curve.node_count() - 1).transpose();
  return out;
}

double chord_deviation_bound(const P2Curve& curve, int per_element) {
  double worst = 0;
  for (int e = 0; e < curve.element_count(); ++e) {
    const auto n = curve.element_nodes(e);
    worst = std::max(worst, (curve.node(n[0]) - 2 * curve.node(n[1]) + curve.node(n[2])).norm());
  }
  return worst / (2.0 * per_element * per_element);
}

std::array<double, 3> shape(double xi) {
  return {2 * (xi - 0.5) * (xi - 1), 4 * xi * (1 - xi), 2 * xi * (xi - 0.5)};
}

std::array<double, 3> shape_derivative(double xi) {
  return {4 * xi - 3, 4 - 8 * xi, 4 * xi - 1};
}

const std::array<double, kQuadraturePoints>& quadrature_points() {
  static const std::array<double, kQuadraturePoints> p = [] {
    const double a = std::sqrt(3.0 / 7 - 2.0 / 7 * std::sqrt(6.0 / 5));
    const double b = std::sqrt(3.0 / 7 + 2.0 / 7 * std::sqrt(6.0 / 5));
    return std::array<double, kQuadraturePoints>{0.5 * (1 - b), 0.5 * (1 - a), 0.5 * (1 + a),
                                                 0.5 * (1 + b)};
  }();
  return p;
}

const std::array<double, kQuadraturePoints>& quadrature_weights() {
  static const std::array<double, kQuadraturePoints> w = [] {
    const double wa = (18 + std::sqrt(30.0)) / 36, wb = (18 - std::sqrt(30.0)) / 36;
    return std::array<double, kQuadraturePoints>{0.5 * wb, 0.5 * wa, 0.5 * wa, 0.5 * wb};
  }();
  return w;
}

Vec3 element_position(const P2Curve& curve, int e, double xi) {
  const auto n = curve.element_nodes(e);
  const auto phi = shape(xi);
  return phi[0] * curve.node(n[0]) + phi[1] * curve.node(n[1]) + phi[2] * curve.node(n[2]);
}

namespace {

// The shape functions and their derivatives at the quadrature points, and the Gauss weights:
// the same for every element.
struct ReferenceQuadrature {
  std::array<std::array<double, 3>, kQuadraturePoints> phi, dphi;
  std::array<double, kQuadraturePoints> weight;
};

const ReferenceQuadrature& reference_quadrature() {
  static const ReferenceQuadrature r = [] {
    ReferenceQuadrature q;
    for (int k = 0; k < kQuadraturePoints; ++k) {
      q.phi[k] = shape(quadrature_points()[k]);
      q.dphi[k] = shape_derivative(quadrature_points()[k]);
      q.weight[k] = quadrature_weights()[k];
    }
    return q;
  }();
  return r;
}

}  // namespace

std::array<QuadraturePoint, kQuadraturePoints> element_quadrature(const P2Curve& curve, int e) {
  const auto n = curve.element_nodes(e);
  const Vec3 a = curve.node(n[0]), m = curve.node(n[1]), b = curve.node(n[2]);
  const ReferenceQuadrature& r = reference_quadrature();
  std::array<QuadraturePoint, kQuadraturePoints> out;
  for (int q = 0; q < kQuadraturePoints; ++q) {
    QuadraturePoint& p = out[q];
    p.phi = r.phi[q];
    p.dphi = r.dphi[q];
    p.position = p.phi[0] * a + p.phi[1] * m + p.phi[2] * b;
    const Vec3 d = p.dphi[0] * a + p.dphi[1] * m + p.dphi[2] * b;
    p.jacobian = d.norm();
    p.tangent = p.jacobian > 0 ? Vec3(d / p.jacobian) : Vec3::Zero();
    p.weight = r.weight[q] * p.jacobian;
  }
  return out;
}

Eigen::VectorXd element_lengths(const P2Curve& curve) {
  // The weights of element_quadrature alone (the same sums in the same order).
  const ReferenceQuadrature& r = reference_quadrature();
  Eigen::VectorXd len(curve.element_count());
  for (int e = 0; e < curve.element_count(); ++e) {
    const auto n = curve.element_nodes(e);
    const Vec3 a = curve.node(n[0]), m = curve.node(n[1]), b = curve.node(n[2]);
    double s = 0;
    for (int q = 0; q < kQuadraturePoints; ++q)
      s += r.weight[q] * (r.dphi[q][0] * a + r.dphi[q][1] * m + r.dphi[q][2] * b).norm();
    len[e] = s;
  }
  return len;
}

}  // namespace taut::fem
