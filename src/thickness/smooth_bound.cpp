#include "taut/thickness/smooth_bound.hpp"

#include <fmt/format.h>

#include <cmath>
#include <limits>
#include <numbers>
#include <queue>
#include <stdexcept>
#include <vector>

#include "taut/geom/chain_tree.hpp"
#include "taut/thickness/minrad.hpp"

namespace taut::thickness {
namespace {

using geom::Vec3;
constexpr double kInf = std::numeric_limits<double>::infinity();
constexpr double kPi = std::numbers::pi;
constexpr double kTurningSlack = 1e-9;

// One piece of the smoothed curve: a straight segment or a circle arc spliced into a corner.
struct Piece {
  int comp = 0;
  double length = 0;
  double kappa = 0;          // curvature: 0 or 1/radius
  double turning_start = 0;  // total turning of the component before this piece
  Vec3 start, dir;           // straight: start + u dir
  Vec3 center, e1, e2;       // arc: center + r (e1 cos(u/r) + e2 sin(u/r))
  geom::Aabb box;

  Vec3 at(double u) const {
    if (kappa == 0) return start + u * dir;
    const double r = 1 / kappa, phi = u * kappa;
    return center + r * (e1 * std::cos(phi) + e2 * std::sin(phi));
  }
  double turning_at(double u) const { return turning_start + kappa * u; }
};

struct SmoothCurve {
  std::vector<Piece> pieces;
  std::vector<double> total_turning;  // per component
  std::vector<bool> closed;
  double length = 0;
  double minrad_min = kInf;
};

Piece straight(int comp, const Vec3& a, const Vec3& b) {
  Piece p;
  p.comp = comp;
  p.start = a;
  p.length = (b - a).norm();
  p.dir = (b - a) / p.length;
  p.box.extend(a);
  p.box.extend(b);
  return p;
}

Piece arc(int comp, const Vec3& v, const Vec3& t_in, const Vec3& t_out, double radius,
          double tangent_length, double theta) {
  Piece p;
  p.comp = comp;
  p.kappa = 1 / radius;
  p.length = radius * theta;
  const Vec3 p0 = v - tangent_length * t_in;
  const Vec3 n0 = (t_out - t_out.dot(t_in) * t_in).normalized();
  p.center = p0 + radius * n0;
  p.e1 = -n0;
  p.e2 = t_in;
  // The arc lies in the triangle of its two tangent points and the corner.
  p.box.extend(p0);
  p.box.extend(v);
  p.box.extend(v + tangent_length * t_out);
  return p;
}

SmoothCurve smooth_curve(const geom::Link& link) {
  SmoothCurve sc;
  const auto minrads = vertex_minrads(link);
  const auto turning = turning_angles(link);
  for (int k = 0; k < link.component_count(); ++k) {
    const auto& c = link.components[k];
    const int n = c.vertex_count();
    auto vert = [&](int i) { return c.vertex(((i % n) + n) % n); };
    std::vector<double> cut(n, 0.0);  // tangent length at each corner
    for (int i = 0; i < n; ++i) {
      if (turning[k][i] <= 0) continue;
      const double e_in = (vert(i) - vert(i - 1)).norm(), e_out = (vert(i + 1) - vert(i)).norm();
      cut[i] = std::min(e_in, e_out) / 2;
      sc.minrad_min = std::min(sc.minrad_min, minrads[k][i].value());
    }
    double turned = 0;
    auto push = [&](Piece p) {
      if (!(p.length > 0)) return;
      p.turning_start = turned;
      turned += p.kappa * p.length;
      sc.length += p.length;
      sc.pieces.push_back(p);
    };
    for (int e = 0; e < c.edge_count(); ++e) {
      const Vec3 a = vert(e), b = vert(e + 1);
      const Vec3 t = (b - a).normalized();
      if (cut[e] > 0) {
        const Vec3 t_in = (a - vert(e - 1)).normalized();
        push(arc(k, a, t_in, t, minrads[k][e].value(), cut[e], turning[k][e]));
      }
      push(straight(k, a + cut[e] * t, b - cut[(e + 1) % n] * t));
    }
    sc.total_turning.push_back(turned);
    sc.closed.push_back(c.closed);
  }
  return sc;
}

struct Box {
  int i, j;               // pieces, i <= j
  double u0, u1, w0, w1;  // arc-length ranges on the two pieces
};

class BoxBounds {
 public:
  explicit BoxBounds(const SmoothCurve& sc) : sc_(sc) {}

  // Whether the box may hold a pair both of whose arcs turn by at least pi.
  bool may_be_critical(const Box& b) const {
    const Piece& P = sc_.pieces[b.i];
    const Piece& Q = sc_.pieces[b.j];
    if (P.comp != Q.comp) return true;
    const double least = b.i == b.j ? 0.0 : Q.turning_at(b.w0) - P.turning_at(b.u1);
    return turning_allows(P.comp, Q.turning_at(b.w1) - P.turning_at(b.u0), least);
  }

  // Whether runs of pieces [a0, a1) and [b0, b1) of one component (a0 <= b0) may hold such a pair.
  bool may_be_critical(int a0, int a1, int b0, int b1) const {
    const Piece& first = sc_.pieces[a0];
    const Piece& last = sc_.pieces[b1 - 1];
    const double most = last.turning_at(last.length) - first.turning_start;
    const double least = a1 <= b0 ? sc_.pieces[b0].turning_start -
                                        sc_.pieces[a1 - 1].turning_at(sc_.pieces[a1 - 1].length)
                                  : 0.0;
    return turning_allows(first.comp, most, least);
  }

  // Forward turning between the two ends lies in [least, most]; both arcs must reach pi.
  bool turning_allows(int comp, double most, double least) const {
    const double m = kPi - kTurningSlack;
    if (most < m) return false;
    return !sc_.closed[comp] || sc_.total_turning[comp] - least >= m;
  }

  // Whether the centre sample is a pair both of whose arcs turn by at least pi.
  bool center_admissible(const Box& b, double u, double w) const {
    const Piece& P = sc_.pieces[b.i];
    const Piece& Q = sc_.pieces[b.j];
    if (P.comp != Q.comp) return true;
    const double fwd = Q.turning_at(w) - P.turning_at(u);
    return fwd >= kPi && (!sc_.closed[P.comp] || sc_.total_turning[P.comp] - fwd >= kPi);
  }

  // Lower bound on every critical chord in the box; records the centre sample.
  double lower_bound(const Box& b, double& sampled) const {
    const Piece& P = sc_.pieces[b.i];
    const Piece& Q = sc_.pieces[b.j];
    const double u = (b.u0 + b.u1) / 2, w = (b.w0 + b.w1) / 2;
    const double s = (b.u1 - b.u0) / 2, t = (b.w1 - b.w0) / 2;
    const double m = (P.at(u) - Q.at(w)).norm();
    if (center_admissible(b, u, w)) sampled = std::min(sampled, m);
    const double beta = P.kappa * s * s + Q.kappa * t * t;
    const double rho = (s + t) * (s + t);
    const double disc = m * m - rho;
    if (disc <= 0) return 0.0;
    return (-beta + std::sqrt(beta * beta + 4 * disc)) / 2;
  }

 private:
  const SmoothCurve& sc_;
};

}  // namespace

void SmoothBoundOptions::validate() const {
  if (!(accuracy > 0) || !(accuracy < 1))
    throw std::invalid_argument("SmoothBoundOptions.accuracy must be in (0, 1)");
  if (max_boxes < 1) throw std::invalid_argument("SmoothBoundOptions.max_boxes must be >= 1");
}

std::string SmoothBoundOptions::to_string() const {
  return fmt::format("accuracy={} max_boxes={}", accuracy, max_boxes);
}

namespace {

// Branch and bound over entries of one priority queue: pairs of tree nodes (lower bound: the
// distance of their boxes) and boxes of the parameter square of two pieces (lower bound: the
// Prop. 5.1 estimate for critical chords). Only the entry with the smallest bound is refined,
// so regions far from the shortest chord are never opened.
class ChordSearch {
 public:
  ChordSearch(const SmoothCurve& sc, double cap)
      : sc_(sc), bounds_(sc), cap_(cap), tree_(make_tree(sc)) {
    if (!sc.pieces.empty()) offer_nodes(0, 0, 0.0);
  }

  // Refines until the smallest bound is within `accuracy` of the shortest sampled chord (or of
  // the cap), or the box budget is spent. Returns the certified lower bound.
  double run(double accuracy, long max_boxes, bool& converged) {
    converged = true;
    while (!queue_.empty()) {
      const Entry e = queue_.top();
      const double target = std::min(cap_, sampled_);
      if (e.lower >= cap_ * (1 - accuracy) || target - e.lower <= accuracy * target) return e.lower;
      if (boxes_ >= max_boxes) {
        converged = false;
        return e.lower;
      }
      queue_.pop();
      if (e.node_a >= 0) {
        expand_nodes(e.node_a, e.node_b);
      } else {
        split_box(e.box);
      }
    }
    return cap_;
  }

  double sampled() const { return sampled_; }
  long boxes() const { return boxes_; }

 private:
  struct Entry {
    double lower;
    int node_a = -1, node_b = -1;
    Box box{};
    bool operator>(const Entry& o) const { return lower > o.lower; }
  };

  static geom::ChainTree make_tree(const SmoothCurve& sc) {
    std::vector<geom::Aabb> boxes;
    std::vector<int> comps;
    for (const auto& p : sc.pieces) {
      boxes.push_back(p.box);
      comps.push_back(p.comp);
    }
    return geom::ChainTree(boxes, comps);
  }

  void offer_nodes(int a, int b, double dist) {
    const geom::ChainNode& na = tree_.nodes()[a];
    const geom::ChainNode& nb = tree_.nodes()[b];
    if (dist >= cap_) return;
    if (na.component >= 0 && na.component == nb.component) {
      const auto& lo = na.first <= nb.first ? na : nb;
      const auto& hi = na.first <= nb.first ? nb : na;
      if (!bounds_.may_be_critical(lo.first, lo.last, hi.first, hi.last)) return;
    }
    Entry e;
    e.lower = dist;
    e.node_a = a;
    e.node_b = b;
    queue_.push(e);
  }

  void offer_box(Box b) {
    ++boxes_;
    if (!bounds_.may_be_critical(b)) return;
    Entry e;
    e.lower = bounds_.lower_bound(b, sampled_);
    if (e.lower >= cap_) return;
    e.box = b;
    queue_.push(e);
  }

  void expand_nodes(int a, int b) {
    const auto& nodes = tree_.nodes();
    const geom::ChainNode& na = nodes[a];
    const geom::ChainNode& nb = nodes[b];
    auto child = [&](int x, int y) {
      offer_nodes(x, y, x == y ? 0.0 : geom::box_distance(nodes[x].box, nodes[y].box));
    };
    if (na.leaf() && nb.leaf()) {
      for (int i = na.first; i < na.last; ++i)
        for (int j = (a == b ? i + 1 : nb.first); j < nb.last; ++j) {
          const int lo = std::min(i, j), hi = std::max(i, j);
          offer_box(Box{lo, hi, 0, sc_.pieces[lo].length, 0, sc_.pieces[hi].length});
        }
    } else if (a == b) {
      child(na.left, na.left);
      child(na.right, na.right);
      child(na.left, na.right);
    } else if (!na.leaf() && (nb.leaf() || na.last - na.first >= nb.last - nb.first)) {
      child(na.left, b);
      child(na.right, b);
    } else {
      child(a, nb.left);
      child(a, nb.right);
    }
  }

  void split_box(const Box& b) {
    const double su = b.u1 - b.u0, sw = b.w1 - b.w0;
    const bool split_u = su >= 0.5 * sw, split_w = sw >= 0.5 * su;
    const double um = (b.u0 + b.u1) / 2, wm = (b.w0 + b.w1) / 2;
    for (int x = 0; x < (split_u ? 2 : 1); ++x) {
      for (int y = 0; y < (split_w ? 2 : 1); ++y) {
        Box child = b;
        if (split_u) (x == 0 ? child.u1 : child.u0) = um;
        if (split_w) (y == 0 ? child.w1 : child.w0) = wm;
        offer_box(child);
      }
    }
  }

  const SmoothCurve& sc_;
  BoxBounds bounds_;
  double cap_;
  geom::ChainTree tree_;
  std::priority_queue<Entry, std::vector<Entry>, std::greater<>> queue_;
  double sampled_ = kInf;
  long boxes_ = 0;
};

}  // namespace

SmoothBoundReport smooth_ropelength_bound(const geom::Link& link,
                                          const SmoothBoundOptions& options) {
  options.validate();
  geom::validate_link(link);
  const SmoothCurve sc = smooth_curve(link);
  SmoothBoundReport r;
  r.length = sc.length;
  r.minrad_min = sc.minrad_min;
  // Chords longer than twice the smallest radius of curvature never set the thickness.
  const double cap = 2 * sc.minrad_min;
  double lower = cap;
  r.converged = true;
  r.chord_sampled = kInf;
  if (std::isfinite(cap) && cap > 0) {
    ChordSearch search(sc, cap);
    lower = search.run(options.accuracy, options.max_boxes, r.converged);
    r.boxes = search.boxes();
    r.chord_sampled = search.sampled();
  }
  r.chord_lower = std::min(lower, cap);
  r.thickness = std::min(sc.minrad_min, r.chord_lower / 2);
  r.ropelength = r.thickness > 0 ? r.length / r.thickness : kInf;
  return r;
}

}  // namespace taut::thickness
