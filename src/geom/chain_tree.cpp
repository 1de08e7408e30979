#include "taut/geom/chain_tree.hpp"

#include <stdexcept>

#include "taut/geom/segment_distance.hpp"

namespace taut::geom {

ChainTree::ChainTree(std::vector<Aabb> boxes, std::vector<int> component, int leaf_size)
    : boxes_(std::move(boxes)), component_(std::move(component)) {
  if (boxes_.size() != component_.size())
    throw std::invalid_argument("ChainTree: one component id per box is required");
  if (leaf_size < 1) throw std::invalid_argument("ChainTree: leaf_size must be at least 1");
  if (boxes_.empty()) return;
  nodes_.reserve(2 * boxes_.size() / leaf_size + 2);
  build(0, static_cast<int>(boxes_.size()), leaf_size);
}

int ChainTree::build(int first, int last, int leaf_size) {
  const int id = static_cast<int>(nodes_.size());
  nodes_.emplace_back();
  ChainNode node;
  node.first = first;
  node.last = last;
  node.component = component_[first] == component_[last - 1] ? component_[first] : -1;
  for (int i = first; i < last; ++i) node.box.extend(boxes_[i]);
  if (last - first > leaf_size) {
    int mid = first + (last - first) / 2;
    if (node.component < 0) {
      // Split at the component boundary nearest the middle, so every child below a mixed node
      // eventually belongs to a single component.
      int best = -1;
      for (int i = first + 1; i < last; ++i) {
        if (component_[i] != component_[i - 1] &&
            (best < 0 || std::abs(i - mid) < std::abs(best - mid)))
          best = i;
      }
      mid = best;
    }
    node.left = build(first, mid, leaf_size);
    node.right = build(mid, last, leaf_size);
  } else if (node.component < 0) {
    int cut = first + 1;
    while (component_[cut] == component_[first]) ++cut;
    node.left = build(first, cut, leaf_size);
    node.right = build(cut, last, leaf_size);
  }
  nodes_[id] = node;
  return id;
}

std::vector<Aabb> EdgeTree::edge_boxes(const Link& link) {
  std::vector<Aabb> boxes;
  boxes.reserve(link.edge_count());
  for (const auto& c : link.components) {
    for (int e = 0; e < c.edge_count(); ++e) {
      Aabb b;
      b.extend(c.vertex(e));
      b.extend(c.vertex(c.edge_end(e)));
      boxes.push_back(b);
    }
  }
  return boxes;
}

std::vector<int> EdgeTree::edge_components(const Link& link) {
  std::vector<int> comp;
  comp.reserve(link.edge_count());
  for (int k = 0; k < link.component_count(); ++k)
    comp.insert(comp.end(), link.components[k].edge_count(), k);
  return comp;
}

EdgeTree::EdgeTree(const Link& link, int leaf_size)
    : tree_(edge_boxes(link), edge_components(link), leaf_size) {
  offsets_.push_back(0);
  for (const auto& c : link.components) offsets_.push_back(offsets_.back() + c.edge_count());
}

std::pair<int, int> EdgeTree::edge_of(int k) const {
  const auto it = std::upper_bound(offsets_.begin(), offsets_.end(), k);
  const int comp = static_cast<int>(it - offsets_.begin()) - 1;
  return {comp, k - offsets_[comp]};
}

std::vector<std::pair<int, int>> EdgeTree::pairs_within(const Link& link, double r) const {
  std::vector<std::pair<int, int>> out;
  auto keep = [r](const ChainNode&, const ChainNode&, double dist) { return dist <= r; };
  tree_.for_each_pair(keep, [&](int i, int j) {
    const auto [ca, ea] = edge_of(i);
    const auto [cb, eb] = edge_of(j);
    const Component& A = link.components[ca];
    const Component& B = link.components[cb];
    const double d = closest_points(A.vertex(ea), A.vertex(A.edge_end(ea)), B.vertex(eb),
                                    B.vertex(B.edge_end(eb)))
                         .distance;
    if (d <= r) out.emplace_back(i, j);
  });
  std::sort(out.begin(), out.end());
  return out;
}

}  // namespace taut::geom
