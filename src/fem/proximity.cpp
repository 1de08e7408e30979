#include "taut/fem/proximity.hpp"

#include <cmath>
#include <limits>
#include <stdexcept>
#include <vector>

#include "taut/geom/chain_tree.hpp"

namespace taut::fem {

ContactValue contact_value(const Vec3& a, const Vec3& tau) {
  const double r2 = a.squaredNorm();
  const double c = a.dot(tau);
  const double den = r2 - c * c;
  ContactValue out{std::numeric_limits<double>::infinity(), Vec3::Zero(), Vec3::Zero()};
  if (!(den > 0)) return out;
  const double r = std::sqrt(r2);
  out.radius_sum = r2 * r / den;
  out.d_a = (3 * r / den) * a - (r2 * r / (den * den)) * (2 * a - 2 * c * tau);
  out.d_tau = (2 * r2 * r * c / (den * den)) * a;
  return out;
}

namespace {

// |a| / N² alone, with the same arithmetic as contact_value (the sweep evaluates it at every
// quadrature point in reach, and most of them are not in contact).
double radius_sum(const Vec3& a, const Vec3& tau) {
  const double r2 = a.squaredNorm();
  const double c = a.dot(tau);
  const double den = r2 - c * c;
  if (!(den > 0)) return std::numeric_limits<double>::infinity();
  return r2 * std::sqrt(r2) / den;
}

geom::Aabb element_box(const P2Curve& curve, int e) {
  const auto n = curve.element_nodes(e);
  const Vec3 a = curve.node(n[0]), m = curve.node(n[1]), b = curve.node(n[2]);
  geom::Aabb box;
  box.extend(a);
  box.extend(b);
  box.extend(Vec3(2 * m - 0.5 * (a + b)));  // Bézier control point: the element lies in the hull
  return box;
}

// Turning of the curve along its elements: within element e the tangent x'(ξ) moves on a line
// segment (x' is linear for P2), so the element turns by the angle between x'(0) and x'(1); at
// the node shared with the next element the tangent may jump. prefix[k] is the turning before
// element k (with the jump into it), so arcs can be bounded in O(1).
struct Turning {
  std::vector<double> prefix;
  bool closed;
  double total() const { return prefix.back(); }
  // The turning of the shorter-turning arc that contains every pair of points of elements
  // [a0, a1] and [b0, b1] (a1 < b0).
  double between(int a0, int a1, int b0, int b1) const {
    const double inner = prefix[b1 + 1] - prefix[a0];
    if (!closed) return inner;
    const double outer = total() - (prefix[b0] - prefix[a1 + 1]);
    return std::min(inner, outer);
  }
};

Turning element_turning(const P2Curve& curve) {
  const int ne = curve.element_count();
  Turning t{std::vector<double>(ne + 1, 0.0), curve.closed};
  auto derivative = [&](int e, double xi) {
    const auto n = curve.element_nodes(e);
    const auto d = shape_derivative(xi);
    return Vec3(d[0] * curve.node(n[0]) + d[1] * curve.node(n[1]) + d[2] * curve.node(n[2]));
  };
  auto angle = [](const Vec3& u, const Vec3& v) { return std::atan2(u.cross(v).norm(), u.dot(v)); };
  for (int e = 0; e < ne; ++e) {
    const double jump = e > 0 ? angle(derivative(e - 1, 1), derivative(e, 0)) : 0.0;
    t.prefix[e + 1] = t.prefix[e] + jump + angle(derivative(e, 0), derivative(e, 1));
  }
  if (curve.closed) t.prefix[ne] += angle(derivative(ne - 1, 1), derivative(0, 0));
  return t;
}

// Whether points of elements [a0, a1] and [b0, b1] may have S_c < 0. On an arc that turns by
// θ < π/2 the chord a makes an angle of at most θ with the tangent at its end, so N² ≤ sin²θ and
// 2 R̃ = |a| / N² ≥ |a| / sin²θ: a pair can be in contact only when |a| < 2d sin²θ.
bool may_contact(const Turning& t, int a0, int a1, int b0, int b1, double distance, double two_d) {
  if (distance >= two_d) return false;
  if (a1 >= b0) return true;  // overlapping ranges: no arc between them to bound
  const double theta = t.between(a0, a1, b0, b1);
  if (theta >= M_PI / 2) return true;
  const double s = std::sin(theta);
  return distance < two_d * s * s;
}

// The nodes element e is responsible for (each node belongs to exactly one element).
int owned_nodes(const P2Curve& curve, int e, int out[3]) {
  out[0] = 2 * e;
  out[1] = 2 * e + 1;
  if (!curve.closed && e == curve.element_count() - 1) {
    out[2] = 2 * e + 2;
    return 3;
  }
  return 2;
}

struct Workspace {
  const P2Curve& curve;
  double two_d;
  bool with_gradient;
  bool walker_only = false;  // Walker's (43): no terms through y, τ(y), ds(y)
  std::vector<std::array<QuadraturePoint, kQuadraturePoints>> quad;
  std::vector<geom::Aabb> boxes;
  Eigen::VectorXd q;              // Q_p at nodes
  Eigen::VectorXd node_weight;    // μ_i = ∫ f_h φ_i ds
  Eigen::VectorXd grad;
  // The (node, quadrature point) pairs with S_c < 0, in the order the sweep found them: the
  // gradient needs μ_i, known only after the sweep, and is then summed over these alone.
  struct Hit {
    int node, element, point;
    double s;  // S_c
  };
  std::vector<Hit> hits;
  long active = 0;

  // Contributions of the quadrature points of element e to node i.
  void node_element(int i, int e) {
    const Vec3 x = curve.node(i);
    if (geom::box_distance(boxes[e], geom::Aabb{x, x}) >= two_d) return;
    // |a| ≥ 2d gives S_c ≥ 0 (N ≤ 1); the margin keeps that true after rounding, so skipping
    // these points changes nothing.
    const double far2 = 1.0001 * two_d * two_d;
    for (int k = 0; k < kQuadraturePoints; ++k) {
      const QuadraturePoint& p = quad[e][k];
      const Vec3 a = x - p.position;
      if (a.squaredNorm() > far2) continue;
      const double s = radius_sum(a, p.tangent) - two_d;
      if (!(s < 0)) continue;
      q[i] += p.weight * (0.5 * s * s);  // ψ(S)
      ++active;
      if (with_gradient) hits.push_back({i, e, k, s});
    }
  }

  // The gradient terms of one hit (ψ'(S) = S).
  void add_gradient(const Hit& h) {
    const QuadraturePoint& p = quad[h.element][h.point];
    const Vec3 a = curve.node(h.node) - p.position;
    const ContactValue cv = contact_value(a, p.tangent);
    const double s = h.s, psi = 0.5 * s * s;
    const double mu = node_weight[h.node];
    grad.segment<3>(3 * h.node) += (mu * p.weight * s) * cv.d_a;
    if (walker_only) return;
    const Vec3 d_tau = cv.d_tau - cv.d_tau.dot(p.tangent) * p.tangent;
    const auto nodes = curve.element_nodes(h.element);
    for (int b = 0; b < 3; ++b) {
      grad.segment<3>(3 * nodes[b]) +=
          mu * (p.weight * s * (-p.phi[b] * cv.d_a + (p.dphi[b] / p.jacobian) * d_tau) +
                (psi * quadrature_weights()[h.point] * p.dphi[b]) * p.tangent);
    }
  }

  void element_pair(int e1, int e2) {
    int own[3];
    const int n1 = owned_nodes(curve, e1, own);
    for (int k = 0; k < n1; ++k) node_element(own[k], e2);
    if (e1 == e2) return;
    const int n2 = owned_nodes(curve, e2, own);
    for (int k = 0; k < n2; ++k) node_element(own[k], e1);
  }
};

}  // namespace

ProximityResult proximity(const P2Curve& curve, double thickness, bool with_gradient,
                          const Eigen::VectorXd* weights, ProximityGradient kind) {
  if (!(thickness > 0)) throw std::invalid_argument("proximity: thickness must be positive");
  const int ne = curve.element_count();
  const int n = curve.node_count();
  if (weights && weights->size() != n) throw std::invalid_argument("proximity: one weight per node");
  Workspace w{curve, 2 * thickness, with_gradient, kind == ProximityGradient::walker, {}, {}, Eigen::VectorXd::Zero(n), {}, {}, {}, 0};
  w.quad.resize(ne);
  w.boxes.resize(ne);
  for (int e = 0; e < ne; ++e) {
    w.quad[e] = element_quadrature(curve, e);
    w.boxes[e] = element_box(curve, e);
  }
  const geom::ChainTree tree(w.boxes, std::vector<int>(ne, 0));
  const Turning turning = element_turning(curve);
  for (int e = 0; e < ne; ++e) w.element_pair(e, e);
  tree.for_each_pair(
      [&](const geom::ChainNode& a, const geom::ChainNode& b, double dist) {
        const bool a_first = a.first <= b.first;
        const geom::ChainNode& lo = a_first ? a : b;
        const geom::ChainNode& hi = a_first ? b : a;
        return may_contact(turning, lo.first, lo.last - 1, hi.first, hi.last - 1, dist, w.two_d);
      },
      [&](int i, int j) {
        const double dist = geom::box_distance(w.boxes[i], w.boxes[j]);
        if (may_contact(turning, i, i, j, j, dist, w.two_d)) w.element_pair(i, j);
      });

  // J = Σ_e Σ_q ds f_h Q_h; μ_i = ∫ f_h φ_i ds.
  ProximityResult out;
  w.node_weight = Eigen::VectorXd::Zero(n);
  auto nodal = [&](const Eigen::VectorXd& v, const std::array<int, 3>& nodes, const QuadraturePoint& p) {
    return p.phi[0] * v[nodes[0]] + p.phi[1] * v[nodes[1]] + p.phi[2] * v[nodes[2]];
  };
  if (with_gradient) w.grad = Eigen::VectorXd::Zero(3 * n);
  for (int e = 0; e < ne; ++e) {
    const auto nodes = curve.element_nodes(e);
    for (int k = 0; k < kQuadraturePoints; ++k) {
      const QuadraturePoint& p = w.quad[e][k];
      const double f = weights ? nodal(*weights, nodes, p) : 1.0;
      const double qh = nodal(w.q, nodes, p);
      out.energy += p.weight * f * qh;
      for (int b = 0; b < 3; ++b) w.node_weight[nodes[b]] += p.weight * f * p.phi[b];
      if (with_gradient)
        for (int b = 0; b < 3; ++b)  // d(ds)/dX at fixed Q_i
          w.grad.segment<3>(3 * nodes[b]) += (quadrature_weights()[k] * f * qh * p.dphi[b]) * p.tangent;
    }
  }
  out.active_pairs = w.active;
  if (with_gradient)
    for (const auto& h : w.hits) w.add_gradient(h);
  out.node_penalty = std::move(w.q);
  if (with_gradient) out.gradient = std::move(w.grad);
  return out;
}

}  // namespace taut::fem
