#include "taut/topology/projection.hpp"

#include <fmt/format.h>

#include <algorithm>
#include <cmath>
#include <limits>
#include <optional>
#include <random>
#include <stdexcept>

#include "taut/geom/chain_tree.hpp"
#include "taut/geom/segment_distance.hpp"
#include "taut/topology/isotopy.hpp"

namespace taut::topology {
namespace {

using geom::Vec3;
using Vec2 = Eigen::Vector2d;

double cross2(const Vec2& a, const Vec2& b) { return a.x() * b.y() - a.y() * b.x(); }

struct Frame {
  Vec3 e1, e2, n;  // right-handed; the viewer looks along -n
};

Frame random_frame(std::mt19937_64& rng) {
  std::normal_distribution<double> g;
  Vec3 n(g(rng), g(rng), g(rng));
  n.normalize();
  const Vec3 helper = std::abs(n.x()) < 0.6 ? Vec3::UnitX() : Vec3::UnitY();
  const Vec3 e1 = helper.cross(n).normalized();
  return {e1, n.cross(e1), n};
}

// One projected edge: 2D ends, heights, component and edge index.
struct Edge2 {
  Vec2 a, b;
  double ha = 0, hb = 0;
  int component = 0, edge = 0;
};

struct Hit {
  int edge = 0;  // global edge index
  double t = 0;  // parameter along the edge
  int crossing = 0;
  bool over = false;
};

enum class PairResult { none, crossing, degenerate };

struct PairCrossing {
  double s = 0, t = 0;
  int sign = 0;
  bool a_over = false;
};

PairResult intersect(const Edge2& A, const Edge2& B, double tol, double scale, PairCrossing& out) {
  const Vec2 da = A.b - A.a, db = B.b - B.a;
  const double la = da.norm(), lb = db.norm();
  if (la < tol * scale || lb < tol * scale) return PairResult::degenerate;  // edge seen end-on
  const double denom = cross2(da, db);
  const Vec2 w = B.a - A.a;
  if (std::abs(denom) <= 1e-12 * la * lb) {
    // Parallel: degenerate only when the two lie on one line and overlap.
    if (std::abs(cross2(da, w)) / la > tol * scale) return PairResult::none;
    const double s0 = w.dot(da) / (la * la), s1 = (B.b - A.a).dot(da) / (la * la);
    return std::max(s0, s1) < -tol || std::min(s0, s1) > 1 + tol ? PairResult::none
                                                                  : PairResult::degenerate;
  }
  const double s = cross2(w, db) / denom, t = cross2(w, da) / denom;
  const double ts = tol * scale / la, tt = tol * scale / lb;
  if (s < -ts || s > 1 + ts || t < -tt || t > 1 + tt) return PairResult::none;
  if (s < ts || s > 1 - ts || t < tt || t > 1 - tt) return PairResult::degenerate;
  const double ha = A.ha + s * (A.hb - A.ha), hb = B.ha + t * (B.hb - B.ha);
  if (std::abs(ha - hb) < tol * scale) return PairResult::degenerate;
  out.s = s;
  out.t = t;
  out.a_over = ha > hb;
  out.sign = (out.a_over ? cross2(da, db) : cross2(db, da)) > 0 ? 1 : -1;
  return PairResult::crossing;
}

bool adjacent(const geom::Link& link, const Edge2& A, const Edge2& B) {
  if (A.component != B.component) return false;
  const geom::Component& c = link.components[A.component];
  return c.edge_end(A.edge) == B.edge || c.edge_end(B.edge) == A.edge;
}

// Adjacent edges folded onto each other in the projection (a cusp seen from the side).
bool folded(const Edge2& A, const Edge2& B, double tol, double scale) {
  const Vec2 da = A.b - A.a, db = B.b - B.a;
  return std::abs(cross2(da, db)) <= tol * scale * (da.norm() + db.norm()) && da.dot(db) < 0;
}

std::optional<Diagram> try_direction(const geom::Link& link, const Frame& f, double tol,
                                     double scale) {
  std::vector<Edge2> edges;
  std::vector<geom::Aabb> boxes;
  std::vector<int> owner;
  for (int c = 0; c < link.component_count(); ++c) {
    const geom::Component& comp = link.components[c];
    for (int e = 0; e < comp.edge_count(); ++e) {
      const Vec3 p = comp.vertex(e), q = comp.vertex(comp.edge_end(e));
      Edge2 E{{p.dot(f.e1), p.dot(f.e2)}, {q.dot(f.e1), q.dot(f.e2)}, p.dot(f.n), q.dot(f.n), c, e};
      geom::Aabb box;
      box.extend(Vec3(E.a.x(), E.a.y(), 0));
      box.extend(Vec3(E.b.x(), E.b.y(), 0));
      box.inflate(2 * tol * scale);
      edges.push_back(E);
      boxes.push_back(box);
      owner.push_back(c);
    }
  }
  const geom::ChainTree tree(std::move(boxes), std::move(owner));
  std::vector<Hit> hits;
  std::vector<int> signs;
  bool degenerate = false;
  auto keep = [&](const geom::ChainNode&, const geom::ChainNode&, double d) {
    return !degenerate && d <= 0;
  };
  tree.for_each_pair(keep, [&](int i, int j) {
    if (degenerate) return;
    const Edge2 &A = edges[i], &B = edges[j];
    if (adjacent(link, A, B)) {
      degenerate = folded(A, B, tol, scale);
      return;
    }
    PairCrossing pc;
    switch (intersect(A, B, tol, scale, pc)) {
      case PairResult::none: return;
      case PairResult::degenerate: degenerate = true; return;
      case PairResult::crossing: break;
    }
    const int x = static_cast<int>(signs.size());
    signs.push_back(pc.sign);
    hits.push_back({i, pc.s, x, pc.a_over});
    hits.push_back({j, pc.t, x, !pc.a_over});
  });
  if (degenerate) return std::nullopt;
  std::sort(hits.begin(), hits.end(), [](const Hit& a, const Hit& b) {
    return a.edge != b.edge ? a.edge < b.edge : a.t < b.t;
  });
  for (std::size_t k = 1; k < hits.size(); ++k) {
    const Hit &a = hits[k - 1], &b = hits[k];
    const double len = (edges[a.edge].b - edges[a.edge].a).norm();
    if (a.edge == b.edge && (b.t - a.t) * len < tol * scale) return std::nullopt;  // triple point
  }
  Diagram d;
  d.signs = std::move(signs);
  d.components.resize(link.component_count());
  for (const Hit& h : hits) d.components[edges[h.edge].component].push_back({h.crossing, h.over});
  return d;
}

double bounding_diagonal(const geom::Link& link) {
  geom::Aabb box;
  for (const auto& c : link.components)
    for (int i = 0; i < c.vertex_count(); ++i) box.extend(c.vertex(i));
  return (box.hi - box.lo).norm();
}

}  // namespace

void ProjectionOptions::validate() const {
  if (max_attempts < 1) throw std::invalid_argument("ProjectionOptions.max_attempts must be >= 1");
  if (!(tolerance > 0 && tolerance < 1e-2))
    throw std::invalid_argument("ProjectionOptions.tolerance must be in (0, 1e-2)");
}

std::string ProjectionOptions::to_string() const {
  return fmt::format("seed={} max_attempts={} tolerance={}", seed, max_attempts, tolerance);
}

namespace {

// The distance from segment (a, b) of component `skip` to every edge of the other components.
double distance_to_others(const geom::Link& link, int skip, const Vec3& a, const Vec3& b) {
  double best = std::numeric_limits<double>::infinity();
  for (int k = 0; k < link.component_count(); ++k) {
    if (k == skip) continue;
    const auto& c = link.components[k];
    const int edges = c.closed ? c.vertex_count() : c.vertex_count() - 1;
    for (int i = 0; i < edges; ++i)
      best = std::min(best, geom::closest_points(a, b, c.vertex(i), c.vertex((i + 1) % c.vertex_count())).distance);
  }
  return best;
}

}  // namespace

geom::Link direct_closure(const geom::Link& link) {
  geom::Link closed = link;
  for (int k = 0; k < closed.component_count(); ++k) {
    auto& c = closed.components[k];
    if (!c.closed && c.vertex_count() == 2) {
      // A single edge closes to a thin triangle: its apex is nearer the edge than anything else,
      // so the triangle bounds a disk the rest of the link misses (a split unknot, as an arc is).
      const Vec3 a = c.vertex(0), b = c.vertex(1), e = b - a;
      Vec3 side = e.unitOrthogonal();
      const double lift = std::min(0.25 * e.norm(), 0.25 * distance_to_others(link, k, a, b));
      geom::Vertices v(3, 3);
      v.row(0) = a;
      v.row(1) = b;
      v.row(2) = 0.5 * (a + b) + lift * side;
      c.vertices = v;
    }
    c.closed = true;
  }
  return closed;
}

Projection project(const geom::Link& input, const ProjectionOptions& options) {
  options.validate();
  geom::validate_link(input);
  const geom::Link link = direct_closure(input);
  const double scale = bounding_diagonal(link);
  const double gap = clearance(link);
  if (gap < options.tolerance * scale)
    throw std::invalid_argument(fmt::format(
        "the curve's strands intersect or touch (closest non-adjacent edges {:.3g} apart, curve "
        "size {:.3g}): it is not a knot or link",
        gap, scale));
  std::mt19937_64 rng(options.seed);
  for (int attempt = 1; attempt <= options.max_attempts; ++attempt) {
    const Frame f = random_frame(rng);
    if (auto d = try_direction(link, f, options.tolerance, scale)) return {std::move(*d), f.n, attempt};
  }
  throw std::runtime_error(fmt::format("no generic projection direction found in {} attempts",
                                       options.max_attempts));
}

}  // namespace taut::topology
