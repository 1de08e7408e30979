#include "taut/thickness/critical_pairs.hpp"

#include <algorithm>
#include <cmath>
#include <numbers>
#include <set>
#include <tuple>

#include "taut/geom/cone.hpp"
#include "taut/geom/segment_distance.hpp"
#include "taut/thickness/minrad.hpp"

namespace taut::thickness {
namespace {

constexpr double kPi = std::numbers::pi;
// Slack on the turning bound so that rounding never prunes a genuine pair.
constexpr double kTurningSlack = 1e-9;
// Relative slack of the first-order local-minimum test at vertex ends.
constexpr double kWedgeSlack = 1e-12;

// Moving the end `x` (a vertex) along the next polygon edge towards `toward` must not shorten the
// chord to `other`.
bool wedge_ok(const Vec3& x, const Vec3& other, const Vec3& toward) {
  const Vec3 chord = x - other;
  const Vec3 dir = toward - x;
  return chord.dot(dir) >= -kWedgeSlack * chord.norm() * dir.norm();
}

// Canonical form of one end: a vertex end is s = 0 of the edge starting there when one exists.
void canonicalize(const geom::Component& c, int& edge, double& s) {
  if (s >= 1 && (c.closed || edge + 1 < c.edge_count())) {
    edge = c.edge_end(edge);
    s = 0;
  }
}

bool is_vertex(double s) { return s <= 0 || s >= 1; }

CriticalPair make_pair(const geom::Link& link, int ca, int ea, double s, int cb, int eb, double t,
                       const Vec3& p, const Vec3& q) {
  canonicalize(link.components[ca], ea, s);
  canonicalize(link.components[cb], eb, t);
  CriticalPair out;
  if (std::tie(cb, eb, t) < std::tie(ca, ea, s)) {
    out = CriticalPair{cb, eb, t, ca, ea, s, (p - q).norm(), q, p, PairKind::edge_edge};
  } else {
    out = CriticalPair{ca, ea, s, cb, eb, t, (p - q).norm(), p, q, PairKind::edge_edge};
  }
  const int vertices = int(is_vertex(out.s)) + int(is_vertex(out.t));
  out.kind = vertices == 0   ? PairKind::edge_edge
             : vertices == 1 ? PairKind::vertex_edge
                             : PairKind::vertex_vertex;
  return out;
}

// First-order test that a closest pair of two edges is a local minimum of the self-distance of
// the whole polygon: at a vertex end, the neighbouring edge must not lead closer.
bool end_is_local_min(const geom::Component& c, int edge, double s, const Vec3& x,
                      const Vec3& other) {
  if (s <= 0) {
    if (!c.closed && edge == 0) return true;
    const int n = c.vertex_count();
    return wedge_ok(x, other, c.vertex((edge + n - 1) % n));
  }
  if (s >= 1) {
    const int end = c.edge_end(edge);
    if (!c.closed && end == c.vertex_count() - 1) return true;
    return wedge_ok(x, other, c.vertex(c.edge_end(end)));
  }
  return true;
}

using PairKey = std::tuple<int, int, int, int, int, int>;
PairKey key_of(const CriticalPair& p) {
  auto code = [](double s) { return s <= 0 ? 0 : (s >= 1 ? 2 : 1); };
  return {p.comp_a, p.edge_a, code(p.s), p.comp_b, p.edge_b, code(p.t)};
}

struct Ranges {
  int comp, a0, a1, b0, b1;
};
// Local edge ranges of two tree nodes on one component, the earlier one first.
Ranges local_ranges(const geom::EdgeTree& tree, const geom::ChainNode& a,
                    const geom::ChainNode& b) {
  const int off = tree.offsets()[a.component];
  if (a.first <= b.first)
    return {a.component, a.first - off, a.last - off, b.first - off, b.last - off};
  return {a.component, b.first - off, b.last - off, a.first - off, a.last - off};
}

bool same_component(const geom::ChainNode& a, const geom::ChainNode& b) {
  return a.component >= 0 && a.component == b.component;
}

// Whether the edge pair (global ids i < j) can hold a doubly-critical chord at all.
bool pair_may_be_critical(const geom::EdgeTree& tree, const ArcData& arcs, int i, int j, int& ca,
                          int& ea, int& cb, int& eb) {
  std::tie(ca, ea) = tree.edge_of(i);
  std::tie(cb, eb) = tree.edge_of(j);
  if (ca != cb) return true;
  if (arcs.adjacent(ca, ea, eb)) return false;
  return arcs.may_turn(ca, ea, ea + 1, eb, eb + 1, kPi);
}

// Bounding cones of the edge directions of the tree's nodes. A point p of a node's run is the end
// of a critical chord only if the chord is perpendicular to the edge there (interior) or lies
// between the two edges' half-spaces (a vertex, decided by the edge before or after the run,
// which the cone includes). When every chord between two nodes makes an angle other than 90°
// with every direction of one node's cone, the pair holds no critical chord. Nodes with an open
// end of the curve, mixed components or a wide cone are never pruned.
class TangentCones {
 public:
  TangentCones(const geom::Link& link, const geom::EdgeTree& tree);
  bool may_hold_critical(const geom::ChainNode& a, const geom::ChainNode& b) const;

 private:
  struct Cone {
    geom::DirectionCone tangents;  // not narrow: no pruning
    Vec3 centre = Vec3::Zero();
    double radius = 0;
  };
  // directions[k][e]: unit direction of edge e of component k (zero when degenerate).
  static Cone cone_of(const geom::Link& link, const geom::EdgeTree& tree, const geom::ChainNode& n,
                      const std::vector<std::vector<Vec3>>& directions);

  const geom::ChainNode* base_;
  std::vector<Cone> cones_;
};

// Angular slack: rounding never prunes a genuine pair (the wedge test's is far smaller).
constexpr double kConeSlack = 1e-9;

TangentCones::TangentCones(const geom::Link& link, const geom::EdgeTree& tree)
    : base_(tree.tree().nodes().data()) {
  std::vector<std::vector<Vec3>> directions;
  for (const auto& c : link.components) {
    std::vector<Vec3> d(c.edge_count());
    for (int e = 0; e < c.edge_count(); ++e) {
      const Vec3 v = c.vertex(c.edge_end(e)) - c.vertex(e);
      const double len = v.norm();
      d[e] = len > 0 ? Vec3(v / len) : Vec3::Zero();
    }
    directions.push_back(std::move(d));
  }
  cones_.reserve(tree.tree().nodes().size());
  for (const auto& n : tree.tree().nodes()) cones_.push_back(cone_of(link, tree, n, directions));
}

TangentCones::Cone TangentCones::cone_of(const geom::Link& link, const geom::EdgeTree& tree,
                                         const geom::ChainNode& n,
                                         const std::vector<std::vector<Vec3>>& directions) {
  Cone cone;
  cone.centre = n.box.centre();
  cone.radius = n.box.radius();
  if (n.component < 0) return cone;
  const geom::Component& c = link.components[n.component];
  const int m = c.edge_count();
  const int first = n.first - tree.offsets()[n.component], last = n.last - tree.offsets()[n.component];
  if (!c.closed && (first == 0 || last == m)) return cone;
  if (last - first + 2 > m) return cone;
  const auto& d = directions[n.component];
  std::vector<Vec3> run;
  for (int e = first - 1; e <= last; ++e) run.push_back(d[(e + m) % m]);
  cone.tangents = geom::bounding_cone(run);
  return cone;
}

bool TangentCones::may_hold_critical(const geom::ChainNode& a, const geom::ChainNode& b) const {
  const Cone& A = cones_[&a - base_];
  const Cone& B = cones_[&b - base_];
  if (!A.tangents.narrow() && !B.tangents.narrow()) return true;
  const Vec3 c = B.centre - A.centre;
  const double length = c.norm(), reach = A.radius + B.radius;
  if (length <= reach) return true;
  // Every chord q - p (p in a, q in b) lies within gamma of c.
  const double gamma = std::asin(reach / length);
  auto all_oblique = [&](const Cone& k) {
    if (!k.tangents.narrow()) return false;
    const double theta = std::acos(std::clamp(k.tangents.axis.dot(c) / length, -1.0, 1.0));
    return std::abs(theta - kPi / 2) > k.tangents.half_angle + gamma + kConeSlack;
  };
  return !all_oblique(A) && !all_oblique(B);
}

}  // namespace

ArcData::ArcData(const geom::Link& link) {
  const auto turning = turning_angles(link);
  for (int k = 0; k < link.component_count(); ++k) {
    std::vector<double> prefix(turning[k].size() + 1, 0.0);
    for (size_t m = 0; m < turning[k].size(); ++m) prefix[m + 1] = prefix[m] + turning[k][m];
    prefix_.push_back(std::move(prefix));
    closed_.push_back(link.components[k].closed);
    edges_.push_back(link.components[k].edge_count());
  }
}

double ArcData::forward_turning(int comp, int i, int j) const {
  return prefix_[comp][j + 1] - prefix_[comp][i + 1];
}

bool ArcData::may_turn(int comp, int a0, int a1, int b0, int b1, double min_turning) const {
  const auto& pre = prefix_[comp];
  double lo = 0, hi = 0;
  if (a1 <= b0) {
    lo = pre[b0 + 1] - pre[a1];
    hi = pre[b1] - pre[a0 + 1];
  } else {
    hi = pre[std::max(a1, b1)] - pre[a0 + 1];
  }
  const double m = min_turning - kTurningSlack;
  if (!closed_[comp]) return hi >= m;
  return hi >= m && lo <= total_turning(comp) - m;
}

bool ArcData::may_have_gap(int comp, int a0, int a1, int b0, int b1, int min_gap) const {
  if (min_gap <= 1) return true;
  const int dlo = a1 <= b0 ? b0 - (a1 - 1) : 1;
  const int dhi = std::max(a1, b1) - 1 - a0;
  if (!closed_[comp]) return dhi >= min_gap;
  const int n = edges_[comp];
  if (dlo <= n / 2 && n / 2 <= dhi) return n / 2 >= min_gap;
  return std::max(std::min(dlo, n - dlo), std::min(dhi, n - dhi)) >= min_gap;
}

int ArcData::gap(int comp, int i, int j) const {
  const int d = std::abs(j - i);
  return closed_[comp] ? std::min(d, edges_[comp] - d) : d;
}

bool ArcData::adjacent(int comp, int i, int j) const { return gap(comp, i, j) <= 1; }

std::vector<CriticalPair> critical_pairs_on_edges(const geom::Link& link, int ca, int ea, int cb,
                                                  int eb) {
  const geom::Component& A = link.components[ca];
  const geom::Component& B = link.components[cb];
  const Vec3 p0 = A.vertex(ea), p1 = A.vertex(A.edge_end(ea));
  const Vec3 q0 = B.vertex(eb), q1 = B.vertex(B.edge_end(eb));
  const geom::SegmentPair sp = geom::closest_points(p0, p1, q0, q1);
  std::vector<CriticalPair> out;
  if (sp.parallel && sp.distance > 0) {
    // A family of equally short chords: keep its two end chords (Def. 2.9).
    const Vec3 d1 = p1 - p0, d2 = q1 - q0;
    const double a = d1.squaredNorm(), e = d2.squaredNorm();
    const double s_q0 = (q0 - p0).dot(d1) / a, s_q1 = (q1 - p0).dot(d1) / a;
    const double lo = std::max(0.0, std::min(s_q0, s_q1));
    const double hi = std::min(1.0, std::max(s_q0, s_q1));
    if (hi - lo > 1e-12) {
      for (const double s : {lo, hi}) {
        const Vec3 p = p0 + s * d1;
        const double t = std::clamp((p - q0).dot(d2) / e, 0.0, 1.0);
        out.push_back(make_pair(link, ca, ea, s, cb, eb, t, p, q0 + t * d2));
      }
      return out;
    }
  }
  if (end_is_local_min(A, ea, sp.s, sp.p, sp.q) && end_is_local_min(B, eb, sp.t, sp.q, sp.p))
    out.push_back(make_pair(link, ca, ea, sp.s, cb, eb, sp.t, sp.p, sp.q));
  return out;
}

std::optional<CriticalPair> shortest_critical_pair(const geom::Link& link,
                                                   const geom::EdgeTree& tree,
                                                   const ArcData& arcs) {
  double best = std::numeric_limits<double>::infinity();
  std::optional<CriticalPair> found;
  const TangentCones cones(link, tree);
  auto keep = [&](const geom::ChainNode& a, const geom::ChainNode& b, double /*dist*/) {
    if (!cones.may_hold_critical(a, b)) return false;
    if (!same_component(a, b)) return true;
    const Ranges r = local_ranges(tree, a, b);
    return arcs.may_turn(r.comp, r.a0, r.a1, r.b0, r.b1, kPi);
  };
  auto visit = [&](int i, int j) {
    int ca, ea, cb, eb;
    if (!pair_may_be_critical(tree, arcs, i, j, ca, ea, cb, eb)) return;
    for (const auto& cp : critical_pairs_on_edges(link, ca, ea, cb, eb)) {
      if (cp.distance < best) {
        best = cp.distance;
        found = cp;
      }
    }
  };
  tree.tree().for_each_pair_nearest_first([&] { return best; }, keep, visit);
  return found;
}

namespace {
void add_unique(std::vector<CriticalPair>& out, std::set<PairKey>& seen,
                const std::vector<CriticalPair>& pairs, double max_distance) {
  for (const auto& cp : pairs) {
    if (cp.distance <= max_distance && seen.insert(key_of(cp)).second) out.push_back(cp);
  }
}

void sort_pairs(std::vector<CriticalPair>& pairs) {
  std::sort(pairs.begin(), pairs.end(),
            [](const CriticalPair& x, const CriticalPair& y) { return key_of(x) < key_of(y); });
}
}  // namespace

std::vector<CriticalPair> critical_pairs_within(const geom::Link& link, const geom::EdgeTree& tree,
                                                const ArcData& arcs, double max_distance,
                                                int min_gap) {
  std::vector<CriticalPair> out;
  std::set<PairKey> seen;
  const TangentCones cones(link, tree);
  auto keep = [&](const geom::ChainNode& a, const geom::ChainNode& b, double dist) {
    if (dist > max_distance || !cones.may_hold_critical(a, b)) return false;
    if (!same_component(a, b)) return true;
    const Ranges r = local_ranges(tree, a, b);
    return arcs.may_have_gap(r.comp, r.a0, r.a1, r.b0, r.b1, min_gap) &&
           arcs.may_turn(r.comp, r.a0, r.a1, r.b0, r.b1, kPi);
  };
  auto visit = [&](int i, int j) {
    int ca, ea, cb, eb;
    if (!pair_may_be_critical(tree, arcs, i, j, ca, ea, cb, eb)) return;
    if (ca == cb && arcs.gap(ca, ea, eb) < min_gap) return;
    add_unique(out, seen, critical_pairs_on_edges(link, ca, ea, cb, eb), max_distance);
  };
  tree.tree().for_each_pair(keep, visit);
  sort_pairs(out);
  return out;
}

std::vector<CriticalPair> critical_pairs_within_brute_force(const geom::Link& link,
                                                            double max_distance, int min_gap) {
  const ArcData arcs(link);
  std::vector<CriticalPair> out;
  std::set<PairKey> seen;
  for (int ca = 0; ca < link.component_count(); ++ca) {
    for (int cb = ca; cb < link.component_count(); ++cb) {
      for (int ea = 0; ea < link.components[ca].edge_count(); ++ea) {
        for (int eb = ca == cb ? ea + 1 : 0; eb < link.components[cb].edge_count(); ++eb) {
          if (ca == cb && (arcs.adjacent(ca, ea, eb) || arcs.gap(ca, ea, eb) < min_gap)) continue;
          add_unique(out, seen, critical_pairs_on_edges(link, ca, ea, cb, eb), max_distance);
        }
      }
    }
  }
  sort_pairs(out);
  return out;
}

double shortest_vb_distance(const geom::Link& link, const geom::EdgeTree& tree, const ArcData& arcs,
                            int min_gap) {
  double best = std::numeric_limits<double>::infinity();
  auto keep = [&](const geom::ChainNode& a, const geom::ChainNode& b, double /*dist*/) {
    if (!same_component(a, b)) return true;
    const Ranges r = local_ranges(tree, a, b);
    return arcs.may_have_gap(r.comp, r.a0, r.a1, r.b0, r.b1, std::max(min_gap, 2));
  };
  auto visit = [&](int i, int j) {
    const auto [ca, ea] = tree.edge_of(i);
    const auto [cb, eb] = tree.edge_of(j);
    if (ca == cb && arcs.gap(ca, ea, eb) < std::max(min_gap, 2)) return;
    const auto& A = link.components[ca];
    const auto& B = link.components[cb];
    const double d = geom::closest_points(A.vertex(ea), A.vertex(A.edge_end(ea)), B.vertex(eb),
                                          B.vertex(B.edge_end(eb)))
                         .distance;
    best = std::min(best, d);
  };
  tree.tree().for_each_pair_nearest_first([&] { return best; }, keep, visit);
  return best;
}

}  // namespace taut::thickness
