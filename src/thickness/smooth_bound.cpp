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
  double kappa = 0;         // curvature: 0 or 1/radius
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
  int i, j;  // pieces, i <= j
  double u0, u1, w0, w1;
  double lower;
  bool operator>(const Box& o) const { return lower > o.lower; }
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
    const double least =
        a1 <= b0 ? sc_.pieces[b0].turning_start - sc_.pieces[a1 - 1].turning_at(sc_.pieces[a1 - 1].length)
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
  double sampled = kInf;
  const BoxBounds bounds(sc);
  std::priority_queue<Box, std::vector<Box>, std::greater<>> queue;
  auto offer = [&](Box b) {
    ++r.boxes;
    if (!bounds.may_be_critical(b)) return;
    b.lower = bounds.lower_bound(b, sampled);
    if (b.lower < cap) queue.push(b);
  };

  if (std::isfinite(cap) && cap > 0) {
    std::vector<geom::Aabb> boxes;
    std::vector<int> comps;
    for (const auto& p : sc.pieces) {
      boxes.push_back(p.box);
      comps.push_back(p.comp);
    }
    const geom::ChainTree tree(boxes, comps);
    auto keep = [&](const geom::ChainNode& a, const geom::ChainNode& b, double dist) {
      if (dist >= cap) return false;
      if (a.component < 0 || a.component != b.component) return true;
      const auto& lo = a.first <= b.first ? a : b;
      const auto& hi = a.first <= b.first ? b : a;
      return bounds.may_be_critical(lo.first, lo.last, hi.first, hi.last);
    };
    tree.for_each_pair(keep, [&](int i, int j) {
      offer(Box{i, j, 0, sc.pieces[i].length, 0, sc.pieces[j].length, 0});
    });
  }

  double lower = cap;
  r.converged = true;
  while (!queue.empty()) {
    const Box b = queue.top();
    lower = b.lower;
    const double target = std::min(cap, sampled);
    if (lower >= cap * (1 - options.accuracy) || target - lower <= options.accuracy * target)
      break;
    if (r.boxes >= options.max_boxes) {
      r.converged = false;
      break;
    }
    queue.pop();
    const double su = b.u1 - b.u0, sw = b.w1 - b.w0;
    const bool split_u = su >= 0.5 * sw, split_w = sw >= 0.5 * su;
    const double um = (b.u0 + b.u1) / 2, wm = (b.w0 + b.w1) / 2;
    for (int a = 0; a < (split_u ? 2 : 1); ++a) {
      for (int c = 0; c < (split_w ? 2 : 1); ++c) {
        Box child = b;
        if (split_u) (a == 0 ? child.u1 : child.u0) = um;
        if (split_w) (c == 0 ? child.w1 : child.w0) = wm;
        offer(child);
      }
    }
    lower = queue.empty() ? cap : queue.top().lower;
  }
  r.chord_lower = std::min(lower, cap);
  r.chord_sampled = sampled;
  r.thickness = std::min(sc.minrad_min, r.chord_lower / 2);
  r.ropelength = r.thickness > 0 ? r.length / r.thickness : kInf;
  return r;
}

}  // namespace taut::thickness
