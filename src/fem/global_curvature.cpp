#include "taut/fem/global_curvature.hpp"

#include <algorithm>
#include <cmath>
#include <limits>

#include "taut/fem/bending.hpp"
#include "taut/geom/chain_tree.hpp"
#include "taut/geom/cone.hpp"
#include "taut/thickness/rho_g.hpp"

namespace taut::fem {
namespace {

constexpr double kInf = std::numeric_limits<double>::infinity();
// Slack of the lower bounds, so that rounding never prunes a node that holds the minimum.
constexpr double kAngleSlack = 1e-9;
constexpr double kBoundSlack = 1e-9;

// The nodes of a tree over the curve's nodes: a bounding sphere and a cone holding the tangents
// of the nodes under it.
struct NodeGroup {
  Vec3 centre = Vec3::Zero();
  double radius = 0;
  geom::DirectionCone tangents;
  double sin_half = 0, cos_half = -1;  // of the tangents' half angle
};

NodeGroup group_of(const geom::ChainNode& n, const std::vector<Vec3>& tau) {
  NodeGroup g;
  g.centre = n.box.centre();
  g.radius = n.box.radius();
  g.tangents = geom::bounding_cone({tau.begin() + n.first, tau.begin() + n.last});
  g.sin_half = std::sin(g.tangents.half_angle);
  g.cos_half = std::cos(g.tangents.half_angle);
  return g;
}

// A lower bound of R_pt(x - y, τ(y)) = |x - y| / (2 sin θ), θ the angle between x - y and τ(y),
// over the nodes y of a group: the distance to its box over twice the largest sin θ that the
// chord's and the tangents' cones allow. With θ_c the angle between the axis and x - centre and
// the spread σ = α + γ (α the tangents' half angle, sin γ = radius / |x - centre|), θ stays off
// π/2 when |cos θ_c| > sin σ, and then sin θ <= cos(|θ_c - π/2| - σ)
// = sin θ_c cos σ + |cos θ_c| sin σ. Cheap tests first: trigonometric functions are half the cost.
double lower_bound(const Vec3& x, const geom::ChainNode& n, const NodeGroup& g, double best) {
  const double near = geom::box_distance(n.box, geom::Aabb{x, x});
  if (near == 0 || !g.tangents.narrow()) return near / 2;
  if (near / 2 >= best) return near / 2;
  const Vec3 c = x - g.centre;
  const double length = c.norm();
  if (!(length > g.radius)) return near / 2;
  const double sin_g = g.radius / length, cos_g = std::sqrt(1 - sin_g * sin_g);
  const double sin_s = g.sin_half * cos_g + g.cos_half * sin_g;
  const double cos_s = g.cos_half * cos_g - g.sin_half * sin_g;
  if (cos_s <= 0) return near / 2;  // σ >= π/2
  const double cos_t = std::abs(g.tangents.axis.dot(c)) / length;
  if (cos_t <= sin_s) return near / 2;
  const double sin_t = std::sqrt(std::max(0.0, 1 - cos_t * cos_t));
  const double sin_max = std::min(1.0, sin_t * cos_s + cos_t * sin_s + kAngleSlack);
  return near / (2 * sin_max) * (1 - kBoundSlack);
}

std::vector<geom::Aabb> node_boxes(const P2Curve& curve) {
  std::vector<geom::Aabb> boxes(curve.node_count());
  for (int i = 0; i < curve.node_count(); ++i) boxes[i].extend(curve.node(i));
  return boxes;
}

}  // namespace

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

namespace {

// The tree search for ρ_G at one node, shared by the per-node values and their minimum.
class RhoSearch {
 public:
  explicit RhoSearch(const P2Curve& curve)
      : curve_(curve),
        tau_(node_tangents(curve)),
        kappa_(weak_curvature(curve)),
        tree_(node_boxes(curve), std::vector<int>(curve.node_count(), 0)) {
    groups_.reserve(tree_.nodes().size());
    for (const auto& node : tree_.nodes()) groups_.push_back(group_of(node, tau_));
  }

  double curvature_radius(int i) const {
    const double k = kappa_.segment<3>(3 * i).norm();
    return k > 0 ? 1 / k : kInf;
  }

  // ρ_G at node i, or some value >= cap when ρ_G(x_i) >= cap.
  double at(int i, double cap) {
    const auto& nodes = tree_.nodes();
    const Vec3 x = curve_.node(i);
    double best = std::min(cap, curvature_radius(i));
    // Depth first, the nearer child first; a subtree whose bound is not below the best is cut.
    stack_.assign(1, {0.0, 0});
    while (!stack_.empty()) {
      const auto [bound, id] = stack_.back();
      stack_.pop_back();
      if (bound >= best) continue;
      const geom::ChainNode& node = nodes[id];
      if (node.leaf()) {
        for (int j = node.first; j < node.last; ++j)
          if (j != i) best = std::min(best, thickness::point_tangent_radius(x - curve_.node(j), tau_[j]));
        continue;
      }
      const double left = lower_bound(x, nodes[node.left], groups_[node.left], best);
      const double right = lower_bound(x, nodes[node.right], groups_[node.right], best);
      if (left <= right) {
        stack_.emplace_back(right, node.right);
        stack_.emplace_back(left, node.left);
      } else {
        stack_.emplace_back(left, node.left);
        stack_.emplace_back(right, node.right);
      }
    }
    return best;
  }

 private:
  const P2Curve& curve_;
  std::vector<Vec3> tau_;
  Eigen::VectorXd kappa_;
  geom::ChainTree tree_;
  std::vector<NodeGroup> groups_;
  std::vector<std::pair<double, int>> stack_;
};

}  // namespace

Eigen::VectorXd global_radius_of_curvature(const P2Curve& curve) {
  RhoSearch search(curve);
  Eigen::VectorXd rho(curve.node_count());
  for (int i = 0; i < curve.node_count(); ++i) rho[i] = search.at(i, kInf);
  return rho;
}

double min_global_radius_of_curvature(const P2Curve& curve) {
  RhoSearch search(curve);
  // The most curved nodes first: their bound 1 / |κ| starts the cut low.
  std::vector<int> order(curve.node_count());
  for (int i = 0; i < curve.node_count(); ++i) order[i] = i;
  std::sort(order.begin(), order.end(),
            [&](int a, int b) { return search.curvature_radius(a) < search.curvature_radius(b); });
  double best = kInf;
  for (const int i : order) best = std::min(best, search.at(i, best));
  return best;
}

Eigen::VectorXd global_radius_of_curvature_brute_force(const P2Curve& curve) {
  const int n = curve.node_count();
  const std::vector<Vec3> tau = node_tangents(curve);
  const Eigen::VectorXd kappa = weak_curvature(curve);
  Eigen::VectorXd rho(n);
  for (int i = 0; i < n; ++i) {
    const double k = kappa.segment<3>(3 * i).norm();
    double best = k > 0 ? 1 / k : kInf;
    for (int j = 0; j < n; ++j)
      if (j != i) best = std::min(best, thickness::point_tangent_radius(curve.node(i) - curve.node(j), tau[j]));
    rho[i] = best;
  }
  return rho;
}

}  // namespace taut::fem
