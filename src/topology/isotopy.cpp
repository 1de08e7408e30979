#include "taut/topology/isotopy.hpp"

#include <fmt/format.h>

#include <algorithm>
#include <array>
#include <cmath>
#include <initializer_list>
#include <limits>
#include <stdexcept>
#include <vector>

#include "taut/geom/chain_tree.hpp"
#include "taut/geom/segment_distance.hpp"

namespace taut::topology {
namespace {

constexpr double kInf = std::numeric_limits<double>::infinity();

bool share_vertex(const geom::Component& c, int e, int f) {
  if (e == f) return true;
  return c.edge_end(e) == f || c.edge_end(f) == e;
}

// Far end of each of two adjacent edges against the other edge.
double fold_clearance(const geom::Component& c) {
  double best = kInf;
  for (int e = 0; e < c.edge_count(); ++e) {
    const int f = c.edge_end(e);  // the next edge starts where e ends
    if (!c.closed && f >= c.edge_count()) continue;
    const geom::Vec3 a = c.vertex(e), b = c.vertex(f), d = c.vertex(c.edge_end(f));
    best = std::min(best, geom::closest_point(a, b, d).distance);
    best = std::min(best, geom::closest_point(d, a, b).distance);
  }
  return best;
}

double largest_displacement(const geom::Link& a, const geom::Link& b) {
  double m = 0;
  for (int k = 0; k < a.component_count(); ++k)
    m = std::max(m,
                 (a.components[k].vertices - b.components[k].vertices).rowwise().norm().maxCoeff());
  return m;
}

geom::Link midpoint(const geom::Link& a, const geom::Link& b) {
  geom::Link m = a;
  for (int k = 0; k < a.component_count(); ++k)
    m.components[k].vertices = 0.5 * (a.components[k].vertices + b.components[k].vertices);
  return m;
}

bool certify(const geom::Link& a, const geom::Link& b, int depth, int max_depth, double margin,
             IsotopyCertificate& cert) {
  const double m = largest_displacement(a, b);
  if (2 * m + margin < clearance(a)) {
    ++cert.substeps;
    return true;
  }
  if (depth >= max_depth) return false;
  cert.depth = std::max(cert.depth, depth + 1);
  const geom::Link mid = midpoint(a, b);
  return certify(a, mid, depth + 1, max_depth, margin, cert) && certify(mid, b, depth + 1, max_depth, margin, cert);
}

// ---- The exact check -------------------------------------------------------------------------

using geom::Vec3;
constexpr double kRelTol = 1e-12;

// Roots in [0, 1] of c0 + c1 t + c2 t^2 + c3 t^3, plus near-roots at the extrema (tangencies).
std::vector<double> roots_in_unit(const std::array<double, 4>& c, double eps) {
  std::vector<double> cuts{0.0, 1.0};
  // Extrema: c1 + 2 c2 t + 3 c3 t^2 = 0.
  const double A = 3 * c[3], B = 2 * c[2], C = c[1];
  if (std::abs(A) > 0) {
    const double disc = B * B - 4 * A * C;
    if (disc >= 0) {
      const double r = std::sqrt(disc);
      for (double t : {(-B - r) / (2 * A), (-B + r) / (2 * A)})
        if (t > 0 && t < 1) cuts.push_back(t);
    }
  } else if (std::abs(B) > 0) {
    const double t = -C / B;
    if (t > 0 && t < 1) cuts.push_back(t);
  }
  std::sort(cuts.begin(), cuts.end());
  auto f = [&](double t) { return c[0] + t * (c[1] + t * (c[2] + t * c[3])); };
  std::vector<double> roots;
  for (double t : cuts)
    if (std::abs(f(t)) <= eps) roots.push_back(t);
  for (std::size_t k = 0; k + 1 < cuts.size(); ++k) {
    double lo = cuts[k], hi = cuts[k + 1];
    double flo = f(lo), fhi = f(hi);
    if ((flo > 0) == (fhi > 0)) continue;
    for (int it = 0; it < 100 && hi - lo > 1e-15; ++it) {
      const double mid = 0.5 * (lo + hi);
      const double fm = f(mid);
      if ((fm > 0) == (flo > 0)) {
        lo = mid;
        flo = fm;
      } else {
        hi = mid;
      }
    }
    roots.push_back(0.5 * (lo + hi));
  }
  return roots;
}

struct Moving {
  Vec3 x, v;  // position at t = 0 and displacement to t = 1
  Vec3 at(double t) const { return x + t * v; }
};

// Coefficients of (e x g) . h for linear e, g, h.
std::array<double, 4> triple_product(const Moving& e, const Moving& g, const Moving& h) {
  const Vec3 c0 = e.x.cross(g.x), c1 = e.x.cross(g.v) + e.v.cross(g.x), c2 = e.v.cross(g.v);
  return {c0.dot(h.x), c0.dot(h.v) + c1.dot(h.x), c1.dot(h.v) + c2.dot(h.x), c2.dot(h.v)};
}

// Coefficients (per axis) of u x w for linear u, w: quadratics.
std::array<std::array<double, 4>, 3> cross_coefficients(const Moving& u, const Moving& w) {
  const Vec3 c0 = u.x.cross(w.x), c1 = u.x.cross(w.v) + u.v.cross(w.x), c2 = u.v.cross(w.v);
  return {{{c0.x(), c1.x(), c2.x(), 0}, {c0.y(), c1.y(), c2.y(), 0}, {c0.z(), c1.z(), c2.z(), 0}}};
}

double coefficient_size(const std::array<double, 4>& c) {
  return std::abs(c[0]) + std::abs(c[1]) + std::abs(c[2]) + std::abs(c[3]);
}

// Times in [0, 1] where the vector quadratic u x w may vanish: roots of its largest component;
// all of [0, 1] (as its ends and middle) when it vanishes identically.
std::vector<double> parallel_times(const Moving& u, const Moving& w, double scale2) {
  const auto c = cross_coefficients(u, w);
  int best = 0;
  for (int k = 1; k < 3; ++k)
    if (coefficient_size(c[k]) > coefficient_size(c[best])) best = k;
  if (coefficient_size(c[best]) <= kRelTol * scale2) return {0.0, 0.5, 1.0};
  return roots_in_unit(c[best], kRelTol * scale2);
}

// The size of a motion's relative vectors, the scale of its tolerances: a pair's own, so that
// tiny edges far from the rest of the link are judged by their own size (with the link's
// diagonal, a pair 1e-4 of it across counted as coplanar and its passages went unseen).
double motion_size(std::initializer_list<const Moving*> vectors) {
  double s = 0;
  for (const Moving* m : vectors) s = std::max(s, m->x.norm() + m->v.norm());
  return s;
}

bool segments_meet(const Moving& p0, const Moving& p1, const Moving& q0, const Moving& q1) {
  const Moving e{p1.x - p0.x, p1.v - p0.v}, g{q0.x - p0.x, q0.v - p0.v}, h{q1.x - p0.x, q1.v - p0.v};
  const auto f = triple_product(e, g, h);
  const double scale = motion_size({&e, &g, &h});
  const double tol = kRelTol * scale;
  auto meet_at = [&](double t) {
    return geom::closest_points(p0.at(t), p1.at(t), q0.at(t), q1.at(t)).distance <= tol;
  };
  std::vector<double> times;
  if (coefficient_size(f) <= kRelTol * scale * scale * scale) {
    // Coplanar all along: the edges meet first where an endpoint touches the other edge.
    const Moving* ends[4][3] = {{&p0, &q0, &q1}, {&p1, &q0, &q1}, {&q0, &p0, &p1}, {&q1, &p0, &p1}};
    for (const auto& [x, a, b] : ends) {
      const Moving ab{b->x - a->x, b->v - a->v}, ax{x->x - a->x, x->v - a->v};
      for (double t : parallel_times(ab, ax, scale * scale)) times.push_back(t);
    }
  } else {
    times = roots_in_unit(f, kRelTol * coefficient_size(f));
  }
  times.push_back(0.0);
  times.push_back(1.0);
  return std::any_of(times.begin(), times.end(), meet_at);
}

// Vertex i of a component folds when u = v[i-1] - v[i] and w = v[i+1] - v[i] become parallel
// and point the same way.
bool vertex_folds(const Moving& prev, const Moving& mid, const Moving& next) {
  const Moving u{prev.x - mid.x, prev.v - mid.v}, w{next.x - mid.x, next.v - mid.v};
  const double scale = motion_size({&u, &w});
  for (double t : parallel_times(u, w, scale * scale)) {
    const Vec3 a = u.at(t), b = w.at(t);
    if (a.cross(b).norm() <= 1e-9 * a.norm() * b.norm() && a.dot(b) > 0) return true;
  }
  return false;
}

std::vector<Moving> moving_vertices(const geom::Component& a, const geom::Component& b) {
  std::vector<Moving> m(a.vertex_count());
  for (int i = 0; i < a.vertex_count(); ++i) m[i] = {a.vertex(i), b.vertex(i) - a.vertex(i)};
  return m;
}

double size_of(const geom::Link& a, const geom::Link& b) {
  geom::Aabb box;
  for (const geom::Link* l : {&a, &b})
    for (const auto& c : l->components)
      for (int i = 0; i < c.vertex_count(); ++i) box.extend(c.vertex(i));
  return (box.hi - box.lo).norm();
}

}  // namespace

bool motion_is_intersection_free(const geom::Link& before, const geom::Link& after) {
  const double scale = size_of(before, after);
  std::vector<std::vector<Moving>> verts;
  std::vector<geom::Aabb> boxes;
  std::vector<int> owner;
  std::vector<std::pair<int, int>> edges;  // (component, edge)
  for (int k = 0; k < before.component_count(); ++k) {
    const auto& A = before.components[k];
    verts.push_back(moving_vertices(A, after.components[k]));
    for (int e = 0; e < A.edge_count(); ++e) {
      geom::Aabb box;
      for (int v : {e, A.edge_end(e)}) {
        box.extend(A.vertex(v));
        box.extend(after.components[k].vertex(v));
      }
      box.inflate(kRelTol * scale);
      boxes.push_back(box);
      owner.push_back(k);
      edges.emplace_back(k, e);
    }
    // Folds at the interior vertices (every vertex of a closed component).
    const int n = A.vertex_count();
    for (int i = A.closed ? 0 : 1; i < (A.closed ? n : n - 1); ++i)
      if (vertex_folds(verts[k][(i + n - 1) % n], verts[k][i], verts[k][(i + 1) % n])) return false;
  }
  const geom::ChainTree tree(std::move(boxes), std::move(owner));
  bool meet = false;
  auto keep = [&](const geom::ChainNode&, const geom::ChainNode&, double d) { return !meet && d <= 0; };
  tree.for_each_pair(keep, [&](int i, int j) {
    if (meet) return;
    const auto [ca, ea] = edges[i];
    const auto [cb, eb] = edges[j];
    const auto& A = before.components[ca];
    const auto& B = before.components[cb];
    if (ca == cb && share_vertex(A, ea, eb)) return;
    meet = segments_meet(verts[ca][ea], verts[ca][A.edge_end(ea)], verts[cb][eb], verts[cb][B.edge_end(eb)]);
  });
  return !meet;
}

void IsotopyOptions::validate() const {
  if (max_depth < 0 || max_depth > 40)
    throw std::invalid_argument("IsotopyOptions.max_depth must be in [0, 40]");
  if (!(margin >= 0) || !std::isfinite(margin)) throw std::invalid_argument("IsotopyOptions.margin must be >= 0");
}

std::string IsotopyOptions::to_string() const {
  return fmt::format("max_depth={} exact_fallback={} margin={:g}", max_depth, exact_fallback, margin);
}

double clearance(const geom::Link& link) {
  double best = kInf;
  for (const auto& c : link.components) best = std::min(best, fold_clearance(c));
  const geom::EdgeTree tree(link);
  auto keep = [](const geom::ChainNode&, const geom::ChainNode&, double) { return true; };
  auto visit = [&](int i, int j) {
    const auto [ca, ea] = tree.edge_of(i);
    const auto [cb, eb] = tree.edge_of(j);
    const auto& A = link.components[ca];
    const auto& B = link.components[cb];
    if (ca == cb && share_vertex(A, ea, eb)) return;
    best = std::min(best, geom::closest_points(A.vertex(ea), A.vertex(A.edge_end(ea)), B.vertex(eb),
                                               B.vertex(B.edge_end(eb)))
                              .distance);
  };
  tree.tree().for_each_pair_nearest_first([&] { return best; }, keep, visit);
  return best;
}

IsotopyCertificate certify_isotopy(const geom::Link& before, const geom::Link& after,
                                   const IsotopyOptions& options) {
  options.validate();
  if (before.component_count() != after.component_count())
    throw std::invalid_argument("certify_isotopy: the two links have different components");
  for (int k = 0; k < before.component_count(); ++k) {
    if (before.components[k].vertex_count() != after.components[k].vertex_count() ||
        before.components[k].closed != after.components[k].closed)
      throw std::invalid_argument("certify_isotopy: component " + std::to_string(k) +
                                  " differs in vertex count or closure");
  }
  IsotopyCertificate cert;
  cert.max_displacement = largest_displacement(before, after);
  cert.clearance = clearance(before);
  cert.certified = certify(before, after, 0, options.max_depth, options.margin, cert);
  if (!cert.certified && options.exact_fallback && options.margin == 0) {
    cert.exact = true;
    cert.certified = motion_is_intersection_free(before, after);
    cert.collision = !cert.certified;
  }
  return cert;
}

}  // namespace taut::topology
