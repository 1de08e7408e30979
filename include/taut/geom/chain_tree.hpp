#pragma once
// Bounding-volume tree over primitives laid out along the components of a curve (edges of a
// polygon, pieces of a smoothed curve). Each node covers a contiguous run of primitives of one
// component, so callers can prune node pairs both by distance and by what lies between them
// along the curve (index gap, total turning).

#include <Eigen/Core>
#include <algorithm>
#include <cmath>
#include <limits>
#include <queue>
#include <utility>
#include <vector>

#include "taut/geom/link.hpp"

namespace taut::geom {

struct Aabb {
  Vec3 lo = Vec3::Constant(std::numeric_limits<double>::infinity());
  Vec3 hi = Vec3::Constant(-std::numeric_limits<double>::infinity());

  void extend(const Vec3& p) {
    lo = lo.cwiseMin(p);
    hi = hi.cwiseMax(p);
  }
  void extend(const Aabb& b) {
    lo = lo.cwiseMin(b.lo);
    hi = hi.cwiseMax(b.hi);
  }
  void inflate(double r) {
    lo.array() -= r;
    hi.array() += r;
  }
  /// The centre, and the radius of the sphere about it that holds the box.
  Vec3 centre() const { return 0.5 * (lo + hi); }
  double radius() const { return 0.5 * (hi - lo).norm(); }
};

/// Euclidean distance between two boxes (0 when they overlap).
inline double box_distance(const Aabb& a, const Aabb& b) {
  const Vec3 gap = (a.lo - b.hi).cwiseMax(b.lo - a.hi).cwiseMax(0.0);
  return gap.norm();
}

struct ChainNode {
  Aabb box;
  int first = 0, last = 0;  ///< primitives [first, last)
  int component = -1;       ///< the component of all its primitives, or -1 when mixed
  int left = -1, right = -1;
  bool leaf() const { return left < 0; }
};

class ChainTree {
 public:
  /// boxes[i] bounds primitive i; component[i] is its component. Primitives of one component
  /// must be contiguous and in curve order.
  ChainTree(std::vector<Aabb> boxes, std::vector<int> component, int leaf_size = 8);

  const std::vector<ChainNode>& nodes() const { return nodes_; }
  const ChainNode& root() const { return nodes_.front(); }
  int primitive_count() const { return static_cast<int>(component_.size()); }

  /// Calls visit(i, j) with i < j for every pair of distinct primitives that lie in node pairs
  /// accepted by keep(node_a, node_b, box_distance). Nearer node pairs are visited first, so a
  /// keep() that tightens a radius as visit() finds closer pairs works as branch and bound.
  template <class Keep, class Visit>
  void for_each_pair(Keep&& keep, Visit&& visit) const;

  /// Like for_each_pair, but node pairs are taken strictly in order of increasing box distance
  /// and the search stops once that distance exceeds radius() (re-read after every visit): the
  /// efficient form of a nearest-pair search whose radius shrinks as pairs are found.
  template <class Radius, class Keep, class Visit>
  void for_each_pair_nearest_first(Radius&& radius, Keep&& keep, Visit&& visit) const;

 private:
  template <class Visit>
  void visit_leaves(int ia, int ib, Visit& visit) const;

  int build(int first, int last, int leaf_size);

  std::vector<ChainNode> nodes_;
  std::vector<Aabb> boxes_;
  std::vector<int> component_;
};

template <class Keep, class Visit>
void ChainTree::for_each_pair(Keep&& keep, Visit&& visit) const {
  if (nodes_.empty()) return;
  std::vector<std::pair<int, int>> stack{{0, 0}};
  while (!stack.empty()) {
    const auto [ia, ib] = stack.back();
    stack.pop_back();
    const ChainNode& a = nodes_[ia];
    const ChainNode& b = nodes_[ib];
    const double dist = ia == ib ? 0.0 : box_distance(a.box, b.box);
    if (!keep(a, b, dist)) continue;
    if (a.leaf() && b.leaf()) {
      visit_leaves(ia, ib, visit);
      continue;
    }
    if (ia == ib) {
      // Push the cross pair first so the two halves themselves are explored first.
      stack.emplace_back(a.left, a.right);
      stack.emplace_back(a.left, a.left);
      stack.emplace_back(a.right, a.right);
      continue;
    }
    const bool split_a = !a.leaf() && (b.leaf() || a.last - a.first >= b.last - b.first);
    const int keep_node = split_a ? ib : ia;
    const ChainNode& split = split_a ? a : b;
    const double d_left = box_distance(nodes_[split.left].box, nodes_[keep_node].box);
    const double d_right = box_distance(nodes_[split.right].box, nodes_[keep_node].box);
    const int near = d_left <= d_right ? split.left : split.right;
    const int far = near == split.left ? split.right : split.left;
    stack.emplace_back(far, keep_node);
    stack.emplace_back(near, keep_node);
  }
}

template <class Visit>
void ChainTree::visit_leaves(int ia, int ib, Visit& visit) const {
  const ChainNode& a = nodes_[ia];
  const ChainNode& b = nodes_[ib];
  if (ia == ib) {
    for (int i = a.first; i < a.last; ++i)
      for (int j = i + 1; j < a.last; ++j) visit(i, j);
  } else {
    for (int i = a.first; i < a.last; ++i)
      for (int j = b.first; j < b.last; ++j) visit(std::min(i, j), std::max(i, j));
  }
}

template <class Radius, class Keep, class Visit>
void ChainTree::for_each_pair_nearest_first(Radius&& radius, Keep&& keep, Visit&& visit) const {
  if (nodes_.empty()) return;
  struct Entry {
    double dist;
    int a, b;
    bool operator>(const Entry& o) const { return dist > o.dist; }
  };
  std::priority_queue<Entry, std::vector<Entry>, std::greater<>> queue;
  queue.push({0.0, 0, 0});
  auto push = [&](int ia, int ib) {
    const double d = ia == ib ? 0.0 : box_distance(nodes_[ia].box, nodes_[ib].box);
    if (d <= radius()) queue.push({d, ia, ib});
  };
  while (!queue.empty()) {
    const Entry e = queue.top();
    queue.pop();
    if (e.dist > radius()) break;
    const ChainNode& a = nodes_[e.a];
    const ChainNode& b = nodes_[e.b];
    if (!keep(a, b, e.dist)) continue;
    if (a.leaf() && b.leaf()) {
      visit_leaves(e.a, e.b, visit);
    } else if (e.a == e.b) {
      push(a.left, a.left);
      push(a.right, a.right);
      push(a.left, a.right);
    } else {
      const bool split_a = !a.leaf() && (b.leaf() || a.last - a.first >= b.last - b.first);
      const ChainNode& split = split_a ? a : b;
      const int other = split_a ? e.b : e.a;
      push(split.left, other);
      push(split.right, other);
    }
  }
}

/// A tree over the edges of a link; primitive k is edge edge_of(k).second of component
/// edge_of(k).first.
class EdgeTree {
 public:
  explicit EdgeTree(const Link& link, int leaf_size = 8);
  const ChainTree& tree() const { return tree_; }
  /// Global edge index of the first edge of each component (plus the total at the end).
  const std::vector<int>& offsets() const { return offsets_; }
  std::pair<int, int> edge_of(int k) const;

  /// All pairs of distinct edges (global ids i < j) whose distance is at most r, adjacent edges
  /// included.
  std::vector<std::pair<int, int>> pairs_within(const Link& link, double r) const;

 private:
  static std::vector<Aabb> edge_boxes(const Link& link);
  static std::vector<int> edge_components(const Link& link);
  std::vector<int> offsets_;
  ChainTree tree_;
};

}  // namespace taut::geom
