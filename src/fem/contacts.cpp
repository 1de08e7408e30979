#include "taut/fem/contacts.hpp"

#include <algorithm>
#include <array>
#include <cmath>
#include <limits>

#include "taut/geom/chain_tree.hpp"

namespace taut::fem {

namespace {

// x(ξ) = a + b ξ + c ξ² on one element.
struct Quadratic {
  Vec3 a, b, c;
  Vec3 at(double t) const { return a + t * (b + t * c); }
  Vec3 d1(double t) const { return b + 2 * t * c; }
  Vec3 d2() const { return 2 * c; }
};

Quadratic element_quadratic(const P2Curve& curve, int e) {
  const auto n = curve.element_nodes(e);
  const Vec3 x0 = curve.node(n[0]), xm = curve.node(n[1]), x1 = curve.node(n[2]);
  return {x0, -3 * x0 + 4 * xm - x1, 2 * x0 - 4 * xm + 2 * x1};
}

geom::Aabb quadratic_box(const Quadratic& q) {
  geom::Aabb box;  // Bézier control points: the element lies in their hull
  box.extend(q.a);
  box.extend(Vec3(q.a + 0.5 * q.b));
  box.extend(q.at(1));
  return box;
}

// Minimizes |P(u) − Q(v)|² over [0, 1]²: the best point of a 5 × 5 grid, then Newton steps on
// the variables not held at a bound (projected, with halving until the distance falls).
std::array<double, 3> closest(const Quadratic& p, const Quadratic& q) {
  auto f = [&](double u, double v) { return (p.at(u) - q.at(v)).squaredNorm(); };
  double u = 0, v = 0, best = std::numeric_limits<double>::infinity();
  for (int i = 0; i <= 4; ++i)
    for (int j = 0; j <= 4; ++j)
      if (const double val = f(0.25 * i, 0.25 * j); val < best) {
        best = val;
        u = 0.25 * i;
        v = 0.25 * j;
      }
  for (int it = 0; it < 30; ++it) {
    const Vec3 r = p.at(u) - q.at(v), pu = p.d1(u), qv = q.d1(v);
    const double gu = 2 * r.dot(pu), gv = -2 * r.dot(qv);
    const bool hold_u = (u <= 0 && gu > 0) || (u >= 1 && gu < 0);
    const bool hold_v = (v <= 0 && gv > 0) || (v >= 1 && gv < 0);
    const double huu = 2 * (pu.squaredNorm() + r.dot(p.d2())), hvv = 2 * (qv.squaredNorm() - r.dot(q.d2()));
    const double huv = -2 * pu.dot(qv);
    double du = 0, dv = 0;
    if (!hold_u && !hold_v && huu > 0 && huu * hvv - huv * huv > 1e-14 * huu * hvv) {
      const double det = huu * hvv - huv * huv;
      du = -(hvv * gu - huv * gv) / det;
      dv = -(huu * gv - huv * gu) / det;
    } else {
      if (!hold_u) du = huu > 0 ? -gu / huu : -gu;
      if (!hold_v) dv = hvv > 0 ? -gv / hvv : -gv;
      if (!hold_u && !hold_v) dv = 0;  // indefinite: one variable at a time
    }
    if (du == 0 && dv == 0) break;
    double step = 1;
    double nu = u, nv = v, val = best;
    for (int k = 0; k < 30; ++k, step /= 2) {
      nu = std::clamp(u + step * du, 0.0, 1.0);
      nv = std::clamp(v + step * dv, 0.0, 1.0);
      val = f(nu, nv);
      if (val <= best) break;
    }
    if (!(val <= best)) break;
    const bool moved = std::abs(nu - u) + std::abs(nv - v) > 1e-13;
    u = nu;
    v = nv;
    best = val;
    if (!moved) break;
  }
  return {u, v, std::sqrt(best)};
}

ElementContact contact_of(const Quadratic& p, const Quadratic& q, int e1, int e2) {
  const auto [u, v, dist] = closest(p, q);
  ElementContact c{e1, e2, u, v, dist, Vec3::Zero()};
  if (dist > 0) c.normal = (p.at(u) - q.at(v)) / dist;
  return c;
}

}  // namespace

bool may_come_within(const P2Curve& curve, int e1, int e2, double distance) {
  return geom::box_distance(quadratic_box(element_quadratic(curve, e1)), quadratic_box(element_quadratic(curve, e2))) < distance;
}

ElementContact closest_points(const P2Curve& curve, int e1, int e2) {
  return contact_of(element_quadratic(curve, e1), element_quadratic(curve, e2), e1, e2);
}

std::vector<ElementContact> element_contacts(const P2Curve& curve, double reach, double min_arc) {
  const int ne = curve.element_count();
  const Eigen::VectorXd lengths = element_lengths(curve);
  std::vector<double> start(ne + 1, 0.0);
  for (int e = 0; e < ne; ++e) start[e + 1] = start[e] + lengths[e];
  const double total = start[ne];
  auto far_apart = [&](int e1, int e2) {  // e1 < e2
    const double inner = start[e2] - start[e1 + 1];
    const double outer = curve.closed ? total - (start[e2 + 1] - start[e1]) : inner;
    return std::min(inner, outer) >= min_arc;
  };
  std::vector<Quadratic> quads(ne);
  std::vector<geom::Aabb> boxes(ne);
  for (int e = 0; e < ne; ++e) {
    quads[e] = element_quadratic(curve, e);
    boxes[e] = quadratic_box(quads[e]);
  }
  std::vector<ElementContact> out;
  if (ne < 2) return out;
  const geom::ChainTree tree(boxes, std::vector<int>(ne, 0));
  // A node pair whose element ranges lie within min_arc of each other along the curve holds no
  // pair to list: on fine meshes most of the boxes within reach are such neighbours.
  auto may_be_far_apart = [&](const geom::ChainNode& a, const geom::ChainNode& b) {
    const geom::ChainNode& lo = a.first <= b.first ? a : b;
    const geom::ChainNode& hi = a.first <= b.first ? b : a;
    if (lo.last > hi.first) return true;  // nested or the same: descend
    const double max_inner = start[hi.last - 1] - start[lo.first + 1];
    const double max_outer = curve.closed ? total - (start[hi.first + 1] - start[lo.last - 1]) : max_inner;
    return std::min(max_inner, max_outer) >= min_arc;
  };
  tree.for_each_pair([&](const geom::ChainNode& a, const geom::ChainNode& b, double dist) {
                       return dist < reach && may_be_far_apart(a, b);
                     },
                     [&](int i, int j) {
                       const int e1 = std::min(i, j), e2 = std::max(i, j);
                       if (geom::box_distance(boxes[e1], boxes[e2]) >= reach || !far_apart(e1, e2)) return;
                       const ElementContact c = contact_of(quads[e1], quads[e2], e1, e2);
                       if (c.distance < reach) out.push_back(c);
                     });
  std::sort(out.begin(), out.end(), [](const ElementContact& a, const ElementContact& b) {
    return a.e1 != b.e1 ? a.e1 < b.e1 : a.e2 < b.e2;
  });
  return out;
}

std::vector<std::vector<int>> neighbouring_contacts(const P2Curve& curve, const std::vector<ElementContact>& contacts) {
  const int ne = curve.element_count();
  // The contacts in (e1, e2) order (element_contacts lists them so) and where each e1 starts:
  // a pair is found among the few of its e1, where a hash map of every pair cost as much as the
  // search for the pairs.
  std::vector<int> order(contacts.size());
  for (size_t k = 0; k < order.size(); ++k) order[k] = static_cast<int>(k);
  auto before = [&](int a, int b) {
    return contacts[a].e1 != contacts[b].e1 ? contacts[a].e1 < contacts[b].e1 : contacts[a].e2 < contacts[b].e2;
  };
  if (!std::is_sorted(order.begin(), order.end(), before)) std::sort(order.begin(), order.end(), before);
  std::vector<int> first(static_cast<size_t>(ne) + 1, 0);
  for (const ElementContact& c : contacts) ++first[c.e1 + 1];
  for (int e = 0; e < ne; ++e) first[e + 1] += first[e];
  auto find = [&](int a, int b) {
    const int lo = std::min(a, b), hi = std::max(a, b);
    const auto begin = order.begin() + first[lo], end = order.begin() + first[lo + 1];
    const auto it = std::lower_bound(begin, end, hi, [&](int k, int e2) { return contacts[k].e2 < e2; });
    return it != end && contacts[*it].e2 == hi ? *it : -1;
  };
  auto wrap = [&](int e) { return curve.closed ? (e + ne) % ne : e; };
  std::vector<std::vector<int>> out(contacts.size());
  for (size_t k = 0; k < contacts.size(); ++k)
    for (int da = -1; da <= 1; ++da)
      for (int db = -1; db <= 1; ++db) {
        const int a = wrap(contacts[k].e1 + da), b = wrap(contacts[k].e2 + db);
        if ((da == 0 && db == 0) || a < 0 || b < 0 || a >= ne || b >= ne || a == b) continue;
        if (const int found = find(a, b); found >= 0) out[k].push_back(found);
      }
  return out;
}

Eigen::SparseMatrix<double, Eigen::RowMajor> contact_jacobian(const P2Curve& curve, const std::vector<ElementContact>& contacts) {
  // Written row by row into the compressed arrays (each row's 18 entries sorted by column, a
  // shared node's summed): the triplet route and the conversion to rows cost as much as finding
  // the pairs.
  const int rows = static_cast<int>(contacts.size());
  Eigen::SparseMatrix<double, Eigen::RowMajor> j(rows, static_cast<int>(curve.x.size()));
  j.resizeNonZeros(18 * rows);
  int* outer = j.outerIndexPtr();
  int* inner = j.innerIndexPtr();
  double* value = j.valuePtr();
  std::array<std::pair<int, double>, 18> row;
  int nnz = 0;
  outer[0] = 0;
  for (int k = 0; k < rows; ++k) {
    const ElementContact& c = contacts[k];
    const auto n1 = curve.element_nodes(c.e1), n2 = curve.element_nodes(c.e2);
    const auto s1 = shape(c.xi1), s2 = shape(c.xi2);
    int m = 0;
    for (int b = 0; b < 3; ++b)
      for (int d = 0; d < 3; ++d) {
        row[m++] = {3 * n1[b] + d, s1[b] * c.normal[d]};
        row[m++] = {3 * n2[b] + d, -s2[b] * c.normal[d]};
      }
    std::sort(row.begin(), row.end(), [](const auto& a, const auto& b) { return a.first < b.first; });
    for (int a = 0; a < m;) {
      const int col = row[a].first;
      double v = 0;
      for (; a < m && row[a].first == col; ++a) v += row[a].second;
      inner[nnz] = col;
      value[nnz++] = v;
    }
    outer[k + 1] = nnz;
  }
  j.resizeNonZeros(nnz);
  return j;
}

}  // namespace taut::fem
