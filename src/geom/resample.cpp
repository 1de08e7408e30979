#include "taut/geom/resample.hpp"

#include <Eigen/SparseLU>
#include <cmath>
#include <limits>
#include <stdexcept>

#include "taut/geom/segment_distance.hpp"

namespace taut::geom {
namespace {

// Second derivatives M of the cubic spline through the knots at parameters t (chord lengths):
// the standard tridiagonal (cyclic when closed) system of the C2 conditions.
Eigen::MatrixXd spline_second_derivatives(const Vertices& p, const Eigen::VectorXd& h,
                                          bool closed) {
  const int n = static_cast<int>(p.rows());
  std::vector<Eigen::Triplet<double>> t;
  Eigen::MatrixXd rhs = Eigen::MatrixXd::Zero(n, 3);
  for (int i = 0; i < n; ++i) {
    const bool end = !closed && (i == 0 || i == n - 1);
    if (end) {  // natural spline: zero curvature at the ends
      t.emplace_back(i, i, 1.0);
      continue;
    }
    const int prev = (i + n - 1) % n, next = (i + 1) % n;
    const double hp = h[prev], hn = h[i];  // segment lengths before and after knot i
    t.emplace_back(i, prev, hp / 6);
    t.emplace_back(i, i, (hp + hn) / 3);
    t.emplace_back(i, next, hn / 6);
    rhs.row(i) = (p.row(next) - p.row(i)) / hn - (p.row(i) - p.row(prev)) / hp;
  }
  Eigen::SparseMatrix<double> A(n, n);
  A.setFromTriplets(t.begin(), t.end());
  Eigen::SparseLU<Eigen::SparseMatrix<double>> lu(A);
  if (lu.info() != Eigen::Success) throw std::invalid_argument("resample: degenerate polygon");
  return lu.solve(rhs);
}

}  // namespace

namespace {
// Points at equal arc length along the polyline `dense` (closed: it ends where it starts).
Component equal_arc_length(const std::vector<Vec3>& dense, const Component& c, int vertices);
}  // namespace

Component resample(const Component& c, int vertices) {
  const int n = c.vertex_count();
  const int m = c.edge_count();
  if (vertices < (c.closed ? 3 : 2)) throw std::invalid_argument("resample: too few vertices");
  if (m < (c.closed ? 3 : 1)) throw std::invalid_argument("resample: too few input vertices");
  Eigen::VectorXd h(m);
  for (int e = 0; e < m; ++e) {
    h[e] = (c.vertex(c.edge_end(e)) - c.vertex(e)).norm();
    if (!(h[e] > 0)) throw std::invalid_argument("resample: zero-length edge");
  }
  const Eigen::MatrixXd M = spline_second_derivatives(c.vertices, h, c.closed);
  // Dense samples of the spline, their arc length, then equal-arc-length picks.
  constexpr int kPerSegment = 32;
  std::vector<Vec3> dense;
  dense.reserve(static_cast<size_t>(m * kPerSegment + 1));
  for (int e = 0; e < m; ++e) {
    const int j = c.edge_end(e);
    for (int k = 0; k < kPerSegment; ++k) {
      const double u = static_cast<double>(k) / kPerSegment, a = 1 - u;
      const Eigen::RowVector3d q =
          a * c.vertices.row(e) + u * c.vertices.row(j) +
          h[e] * h[e] / 6 * ((a * a * a - a) * M.row(e) + (u * u * u - u) * M.row(j));
      dense.push_back(q.transpose());
    }
  }
  dense.push_back(c.closed ? dense.front() : c.vertex(n - 1));
  return equal_arc_length(dense, c, vertices);
}

Component resample_polygon(const Component& c, int vertices) {
  if (vertices < (c.closed ? 3 : 2)) throw std::invalid_argument("resample: too few vertices");
  if (c.edge_count() < (c.closed ? 3 : 1))
    throw std::invalid_argument("resample: too few input vertices");
  std::vector<Vec3> points;
  for (int i = 0; i < c.vertex_count(); ++i) points.push_back(c.vertex(i));
  if (c.closed) points.push_back(c.vertex(0));
  return equal_arc_length(points, c, vertices);
}

Component subdivide(const Component& c, int vertices) {
  const int n = c.vertex_count(), edges = c.edge_count();
  if (vertices < n || edges < 1) throw std::invalid_argument("subdivide: fewer vertices than the polygon has");
  std::vector<double> length(edges);
  double total = 0;
  for (int e = 0; e < edges; ++e) total += length[e] = (c.vertex((e + 1) % n) - c.vertex(e)).norm();
  // New points per edge: the floor of its share, then one more for the largest remainders.
  const int extra = vertices - n;
  std::vector<int> add(edges);
  std::vector<std::pair<double, int>> remainder;
  int given = 0;
  for (int e = 0; e < edges; ++e) {
    const double share = total > 0 ? extra * length[e] / total : 0.0;
    add[e] = static_cast<int>(share);
    given += add[e];
    remainder.push_back({share - add[e], e});
  }
  std::sort(remainder.begin(), remainder.end(), [](const auto& a, const auto& b) {
    return a.first != b.first ? a.first > b.first : a.second < b.second;
  });
  for (int k = 0; k < extra - given; ++k) ++add[remainder[static_cast<size_t>(k % edges)].second];
  Component out;
  out.closed = c.closed;
  if (c.colors.size() == 1) out.colors = c.colors;
  out.vertices.resize(vertices, 3);
  int row = 0;
  for (int i = 0; i < n; ++i) {
    out.vertices.row(row++) = c.vertices.row(i);
    if (i >= edges) break;  // an open component's last vertex
    const Vec3 a = c.vertex(i), b = c.vertex((i + 1) % n);
    for (int k = 1; k <= add[i]; ++k) out.vertices.row(row++) = (a + (b - a) * k / (add[i] + 1.0)).transpose();
  }
  return out;
}

namespace {
Component equal_arc_length(const std::vector<Vec3>& dense, const Component& c, int vertices) {
  std::vector<double> s(dense.size(), 0.0);
  for (size_t i = 1; i < dense.size(); ++i) s[i] = s[i - 1] + (dense[i] - dense[i - 1]).norm();
  const double total = s.back();
  Component out;
  out.closed = c.closed;
  if (c.colors.size() == 1) out.colors = c.colors;
  out.vertices.resize(vertices, 3);
  const int intervals = c.closed ? vertices : vertices - 1;
  size_t k = 0;
  for (int i = 0; i < vertices; ++i) {
    const double target = total * i / intervals;
    while (k + 2 < s.size() && s[k + 1] < target) ++k;
    const double span = s[k + 1] - s[k];
    const double f = span > 0 ? std::clamp((target - s[k]) / span, 0.0, 1.0) : 0.0;
    out.vertices.row(i) = ((1 - f) * dense[k] + f * dense[k + 1]).transpose();
  }
  return out;
}
}  // namespace

std::vector<int> resample_counts(const Link& link, double per_unit_length, int minimum) {
  if (!(per_unit_length > 0) || !std::isfinite(per_unit_length))
    throw std::invalid_argument("resample: vertices per unit length must be positive");
  std::vector<int> counts;
  for (const auto& c : link.components) {
    const double want = std::round(per_unit_length * component_length(c));
    counts.push_back(static_cast<int>(std::max<double>(minimum, std::min(want, 1e8))));
  }
  return counts;
}

Link resample(const Link& link, double per_unit_length, int minimum) {
  const std::vector<int> counts = resample_counts(link, per_unit_length, minimum);
  Link out;
  for (size_t k = 0; k < counts.size(); ++k) out.components.push_back(resample(link.components[k], counts[k]));
  return out;
}

double hausdorff_distance(const Link& a, const Link& b) {
  auto one_way = [](const Link& from, const Link& to) {
    double worst = 0;
    for (const auto& c : from.components) {
      for (int i = 0; i < c.vertex_count(); ++i) {
        double best = std::numeric_limits<double>::infinity();
        for (const auto& d : to.components)
          for (int e = 0; e < d.edge_count(); ++e)
            best = std::min(
                best, closest_point(c.vertex(i), d.vertex(e), d.vertex(d.edge_end(e))).distance);
        worst = std::max(worst, best);
      }
    }
    return worst;
  };
  return std::max(one_way(a, b), one_way(b, a));
}

Component round_corners(const Component& c, double gap_fraction, int points_per_corner,
                        bool fill_straight_parts) {
  if (!c.closed) throw std::invalid_argument("round_corners: the component must be closed");
  const int n = c.vertex_count();
  if (n < 3) throw std::invalid_argument("round_corners: a closed polygon needs 3 vertices");
  if (!(gap_fraction > 0 && gap_fraction < 1) || points_per_corner < 2)
    throw std::invalid_argument(
        "round_corners: expected 0 < gap_fraction < 1 and points_per_corner >= 2");
  double gap = std::numeric_limits<double>::infinity(), shortest = gap;
  for (int i = 0; i < n; ++i) {
    shortest = std::min(shortest, (c.vertex((i + 1) % n) - c.vertex(i)).norm());
    for (int j = i + 2; j < n; ++j) {
      if (i == 0 && j == n - 1) continue;  // adjacent across the seam
      gap = std::min(gap, closest_points(c.vertex(i), c.vertex((i + 1) % n), c.vertex(j),
                                         c.vertex((j + 1) % n))
                              .distance);
    }
  }
  if (!(gap > 0)) throw std::invalid_argument("round_corners: the polygon meets itself");
  const double cut = std::min(gap_fraction * gap, shortest / 3);
  // The straight parts between the arcs get points at about the arcs' spacing (they stay on the
  // old edges, so they change nothing but the vertex count).
  const double spacing = 2 * cut / (points_per_corner - 1);
  std::vector<Vec3> points;
  for (int i = 0; i < n; ++i) {
    const Vec3 v = c.vertex(i), before = c.vertex((i + n - 1) % n), after = c.vertex((i + 1) % n);
    const Vec3 p = v + cut * (before - v).normalized(), q = v + cut * (after - v).normalized();
    for (int k = 0; k < points_per_corner; ++k) {
      const double t = static_cast<double>(k) / (points_per_corner - 1);
      points.push_back((1 - t) * (1 - t) * p + 2 * t * (1 - t) * v + t * t * q);
    }
    const Vec3 next_p = after + cut * (v - after).normalized();
    const int inner =
        fill_straight_parts ? static_cast<int>(std::ceil((next_p - q).norm() / spacing)) - 1 : 0;
    for (int k = 1; k <= inner; ++k)
      points.push_back(q + (next_p - q) * (static_cast<double>(k) / (inner + 1)));
  }
  Component out;
  out.closed = true;
  out.vertices.resize(static_cast<Eigen::Index>(points.size()), 3);
  for (size_t k = 0; k < points.size(); ++k)
    out.vertices.row(static_cast<Eigen::Index>(k)) = points[k].transpose();
  return out;
}

}  // namespace taut::geom
