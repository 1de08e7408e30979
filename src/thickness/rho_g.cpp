#include "taut/thickness/rho_g.hpp"

#include <algorithm>
#include <cmath>
#include <limits>
#include <numbers>

#include "taut/geom/chain_tree.hpp"
#include "taut/thickness/minrad.hpp"

namespace taut::thickness {
namespace {

using geom::Vec3;
constexpr double kInf = std::numeric_limits<double>::infinity();
constexpr double kMinTurning = std::numbers::pi / 2;

// Turning of the vertices strictly between vertices i < j of one component, both ways round.
struct VertexArcs {
  std::vector<std::vector<double>> prefix;  // prefix[k][m] = turning of vertices < m
  std::vector<bool> closed;

  explicit VertexArcs(const geom::Link& link) {
    for (const auto& t : turning_angles(link)) {
      std::vector<double> p(t.size() + 1, 0.0);
      for (size_t m = 0; m < t.size(); ++m) p[m + 1] = p[m] + t[m];
      prefix.push_back(std::move(p));
    }
    for (const auto& c : link.components) closed.push_back(c.closed);
  }

  // Whether vertex runs [a0, a1) and [b0, b1) (a0 <= b0) may hold i < j whose arcs both turn by
  // at least pi/2. Conservative.
  bool may_pair(int k, int a0, int a1, int b0, int b1) const {
    const auto& p = prefix[k];
    const double m = kMinTurning - 1e-9;
    const double forward_max = p[b1 - 1] - p[std::min(a0 + 1, b1 - 1)];
    if (forward_max < m) return false;
    if (!closed[k]) return true;
    const double total = p.back();
    const double through_min = a1 <= b0 ? p[b0 + 1] - p[a1 - 1] : 0.0;
    return total - through_min >= m;
  }
  bool pair_allowed(int k, int i, int j) const { return may_pair(k, i, i + 1, j, j + 1); }
};

std::vector<geom::Aabb> vertex_boxes(const geom::Link& link) {
  std::vector<geom::Aabb> boxes;
  for (const auto& c : link.components) {
    for (int i = 0; i < c.vertex_count(); ++i) {
      geom::Aabb b;
      b.extend(c.vertex(i));
      boxes.push_back(b);
    }
  }
  return boxes;
}

std::vector<int> vertex_components(const geom::Link& link) {
  std::vector<int> comp;
  for (int k = 0; k < link.component_count(); ++k)
    comp.insert(comp.end(), link.components[k].vertex_count(), k);
  return comp;
}

std::vector<std::vector<double>> minrad_values(const geom::Link& link) {
  std::vector<std::vector<double>> out;
  for (const auto& comp : vertex_minrads(link)) {
    std::vector<double> v;
    for (const auto& m : comp) v.push_back(m.value());
    out.push_back(std::move(v));
  }
  return out;
}

// Offers the point-tangent radii of the vertex pair (i, j) to both vertices.
struct PairUpdater {
  const geom::Link& link;
  const std::vector<std::vector<Vec3>>& tangents;
  std::vector<std::vector<double>>& rho;
  void operator()(int ka, int i, int kb, int j) const {
    const Vec3 a = link.components[ka].vertex(i) - link.components[kb].vertex(j);
    rho[ka][i] = std::min(rho[ka][i], point_tangent_radius(a, tangents[kb][j]));
    rho[kb][j] = std::min(rho[kb][j], point_tangent_radius(-a, tangents[ka][i]));
  }
};

}  // namespace

double point_tangent_radius(const Vec3& a, const Vec3& tau) {
  const double cross = a.cross(tau).norm();
  return cross > 0 ? a.squaredNorm() / (2 * cross) : kInf;
}

std::vector<std::vector<Vec3>> vertex_tangents(const geom::Link& link) {
  std::vector<std::vector<Vec3>> out;
  for (const auto& c : link.components) {
    const int n = c.vertex_count();
    std::vector<Vec3> t(n, Vec3::Zero());
    for (int i = 0; i < n; ++i) {
      const bool has_prev = c.closed || i > 0;
      const bool has_next = c.closed || i + 1 < n;
      Vec3 sum = Vec3::Zero();
      if (has_prev) sum += (c.vertex(i) - c.vertex((i + n - 1) % n)).normalized();
      if (has_next) sum += (c.vertex((i + 1) % n) - c.vertex(i)).normalized();
      const double len = sum.norm();
      // A fold has no tangent; its MinRad is 0 anyway.
      t[i] = len > 0 ? Vec3(sum / len) : Vec3::Zero();
    }
    out.push_back(std::move(t));
  }
  return out;
}

namespace {

// The vertex tree and per-vertex data shared by the searches.
struct VertexSearch {
  std::vector<std::vector<Vec3>> tangents;
  VertexArcs arcs;
  std::vector<int> comp, offset;
  geom::ChainTree tree;

  explicit VertexSearch(const geom::Link& link)
      : tangents(vertex_tangents(link)),
        arcs(link),
        comp(vertex_components(link)),
        offset(link.component_count() + 1, 0),
        tree(vertex_boxes(link), comp) {
    for (int k = 0; k < link.component_count(); ++k)
      offset[k + 1] = offset[k] + link.components[k].vertex_count();
  }
  // Whether two vertex nodes may hold a pair whose arcs both turn by pi/2.
  bool may_pair(const geom::ChainNode& a, const geom::ChainNode& b) const {
    if (a.component < 0 || a.component != b.component) return true;
    const int off = offset[a.component];
    const auto& lo = a.first <= b.first ? a : b;
    const auto& hi = a.first <= b.first ? b : a;
    return arcs.may_pair(a.component, lo.first - off, lo.last - off, hi.first - off, hi.last - off);
  }
};

}  // namespace

double min_global_radius_of_curvature(const geom::Link& link) {
  double best = kInf;
  for (const auto& comp : minrad_values(link))
    for (const double v : comp) best = std::min(best, v);
  const VertexSearch search(link);
  auto keep = [&](const geom::ChainNode& a, const geom::ChainNode& b, double) {
    return search.may_pair(a, b);
  };
  auto visit = [&](int gi, int gj) {
    const int ka = search.comp[gi], kb = search.comp[gj];
    const int i = gi - search.offset[ka], j = gj - search.offset[kb];
    if (ka == kb && !search.arcs.pair_allowed(ka, i, j)) return;
    const Vec3 a = link.components[ka].vertex(i) - link.components[kb].vertex(j);
    best = std::min(best, point_tangent_radius(a, search.tangents[kb][j]));
    best = std::min(best, point_tangent_radius(-a, search.tangents[ka][i]));
  };
  search.tree.for_each_pair_nearest_first([&] { return 2 * best; }, keep, visit);
  return best;
}

std::vector<std::vector<double>> global_radius_of_curvature(const geom::Link& link) {
  const VertexSearch search(link);
  auto rho = minrad_values(link);
  const auto& comp = search.comp;
  const auto& offset = search.offset;
  // rho_G <= MinRad, so a node pair whose boxes are further apart than twice the largest MinRad
  // in either node cannot lower any value (R_pt >= |a| / 2).
  const auto& nodes = search.tree.nodes();
  std::vector<double> node_bound(nodes.size(), 0.0);
  for (size_t n = 0; n < nodes.size(); ++n)
    for (int g = nodes[n].first; g < nodes[n].last; ++g)
      node_bound[n] = std::max(node_bound[n], rho[comp[g]][g - offset[comp[g]]]);
  const geom::ChainNode* base = nodes.data();
  auto keep = [&](const geom::ChainNode& a, const geom::ChainNode& b, double dist) {
    if (dist / 2 >= std::max(node_bound[&a - base], node_bound[&b - base])) return false;
    return search.may_pair(a, b);
  };
  const PairUpdater update{link, search.tangents, rho};
  auto visit = [&](int gi, int gj) {
    const int ka = comp[gi], kb = comp[gj];
    const int i = gi - offset[ka], j = gj - offset[kb];
    if (ka == kb && !search.arcs.pair_allowed(ka, i, j)) return;
    update(ka, i, kb, j);
  };
  search.tree.for_each_pair(keep, visit);
  return rho;
}

std::vector<std::vector<double>> global_radius_of_curvature_brute_force(const geom::Link& link) {
  const auto tangents = vertex_tangents(link);
  auto rho = minrad_values(link);
  const VertexArcs arcs(link);
  const PairUpdater update{link, tangents, rho};
  for (int ka = 0; ka < link.component_count(); ++ka) {
    for (int kb = ka; kb < link.component_count(); ++kb) {
      for (int i = 0; i < link.components[ka].vertex_count(); ++i) {
        for (int j = ka == kb ? i + 1 : 0; j < link.components[kb].vertex_count(); ++j) {
          if (ka == kb && !arcs.pair_allowed(ka, i, j)) continue;
          update(ka, i, kb, j);
        }
      }
    }
  }
  return rho;
}

}  // namespace taut::thickness
