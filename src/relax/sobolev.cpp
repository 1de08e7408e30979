#include "taut/relax/sobolev.hpp"

#include <Eigen/Dense>
#include <algorithm>
#include <cmath>
#include <vector>

#include "edges.hpp"
#include "power.hpp"

namespace taut::relax {
namespace {

using geom::Vec3;
using detail::Edge;
// A stacked field (x0, y0, z0, x1, ...) seen as V rows of three coordinates.
using Field = Eigen::Matrix<double, Eigen::Dynamic, 3, Eigen::RowMajor>;

// The per-coordinate solve with the barycentre held: [A 1; 1^t 0] [g; m] = [f; 0].
Eigen::MatrixXd with_mean_row(const Eigen::MatrixXd& a) {
  const long n = a.rows();
  Eigen::MatrixXd s = Eigen::MatrixXd::Zero(n + 1, n + 1);
  s.topLeftCorner(n, n) = a;
  s.block(0, n, n, 1).setOnes();
  s.block(n, 0, 1, n).setOnes();
  return s;
}

}  // namespace

Eigen::MatrixXd sobolev_matrix(const geom::Link& link, const TangentPointOptions& options) {
  options.validate();
  const double sigma = (options.beta - 1) / options.alpha - 1;
  const detail::Power weight(-(sigma + 0.5));
  const auto edges = detail::edges_of(link);
  Eigen::MatrixXd a = Eigen::MatrixXd::Zero(link.vertex_count(), link.vertex_count());
  // Each unordered pair once: the ordered sum's two high-order terms are equal, its low-order
  // terms differ only in the tangent (T_I, then T_J).
  for (size_t e = 0; e < edges.size(); ++e)
    for (size_t f = e + 1; f < edges.size(); ++f) {
      const Edge &p = edges[e], &q = edges[f];
      if (p.shares_a_vertex_with(q)) continue;
      const Vec3 d = p.mid - q.mid;
      const double r2 = d.squaredNorm();
      const double w = p.length * q.length * weight(r2);
      const double high = 2 * w;
      const double low = w * (p.t.cross(d).squaredNorm() + q.t.cross(d).squaredNorm()) / (r2 * r2);
      // High order: (D_I u - D_J u)^2 with D_I u = (u_b - u_a) / l_I; low order: u_I - u_J.
      const int idx[4] = {p.a, p.b, q.a, q.b};
      const double hi[4] = {-1 / p.length, 1 / p.length, 1 / q.length, -1 / q.length};
      const double lo[4] = {0.5, 0.5, -0.5, -0.5};
      for (int i = 0; i < 4; ++i)
        for (int j = 0; j < 4; ++j) a(idx[i], idx[j]) += high * hi[i] * hi[j] + low * lo[i] * lo[j];
    }
  return a;
}

Eigen::MatrixXd sobolev_inverse(const Eigen::MatrixXd& a) {
  const long n = a.rows();
  // Any c > 0 gives the same G on mean-free fields; one of A's size keeps the factor well scaled.
  const double c = std::max(a.trace(), 1e-300) / static_cast<double>(n * n);
  const Eigen::LLT<Eigen::MatrixXd> llt(a + Eigen::MatrixXd::Constant(n, n, c));
  if (llt.info() == Eigen::Success) return llt.solve(Eigen::MatrixXd::Identity(n, n));
  // Rounding can make A + c 1 1^t look indefinite on a nearly degenerate curve: the bordered LU.
  const Eigen::MatrixXd bordered = with_mean_row(a);
  Eigen::MatrixXd rhs = Eigen::MatrixXd::Zero(n + 1, n);
  rhs.topRows(n).setIdentity();
  return bordered.partialPivLu().solve(rhs).topRows(n);
}

Eigen::VectorXd solve_keeping_edge_lengths(const Eigen::MatrixXd& inverse, const geom::Link& link,
                                           const Eigen::VectorXd& f) {
  const auto edges = detail::edges_of(link);
  const long n = inverse.rows(), m = static_cast<long>(edges.size());
  const Field d0 = inverse * Eigen::Map<const Field>(f.data(), n, 3);
  Eigen::MatrixXd s(m, m);
  Eigen::VectorXd c_d0(m);
  for (long i = 0; i < m; ++i) {
    const Edge& p = edges[static_cast<size_t>(i)];
    c_d0[i] = p.t.dot((d0.row(p.b) - d0.row(p.a)).transpose());
    for (long j = 0; j <= i; ++j) {
      const Edge& q = edges[static_cast<size_t>(j)];
      const double h = inverse(p.b, q.b) - inverse(p.b, q.a) - inverse(p.a, q.b) + inverse(p.a, q.a);
      s(i, j) = s(j, i) = h * p.t.dot(q.t);
    }
  }
  Eigen::VectorXd lambda = s.ldlt().solve(c_d0);
  // Dependent rows (a planar or degenerate polygon) leave S singular: least squares then.
  if (!lambda.allFinite() || (s * lambda - c_d0).norm() > 1e-8 * (1 + c_d0.norm()))
    lambda = s.completeOrthogonalDecomposition().solve(c_d0);
  Field ct = Field::Zero(n, 3);  // C^t lambda
  for (long i = 0; i < m; ++i) {
    const Edge& p = edges[static_cast<size_t>(i)];
    ct.row(p.b) += lambda[i] * p.t.transpose();
    ct.row(p.a) -= lambda[i] * p.t.transpose();
  }
  const Field d = d0 - inverse * ct;
  return Eigen::Map<const Eigen::VectorXd>(d.data(), 3 * n);
}

Eigen::VectorXd apply_per_coordinate(const Eigen::MatrixXd& m, const Eigen::VectorXd& field) {
  const long n = m.rows();
  const Field out = m * Eigen::Map<const Field>(field.data(), n, 3);
  return Eigen::Map<const Eigen::VectorXd>(out.data(), 3 * n);
}

Eigen::VectorXd mean_free(Eigen::VectorXd field) {
  Eigen::Map<Field> rows(field.data(), field.size() / 3, 3);
  rows.rowwise() -= rows.colwise().mean();
  return field;
}

Eigen::VectorXd constrained_solve(const std::function<Eigen::VectorXd(const Eigen::VectorXd&)>& solve,
                                  const Eigen::VectorXd& f, const std::vector<Eigen::VectorXd>& rows) {
  const Eigen::VectorXd d0 = solve(f);
  const long m = static_cast<long>(rows.size());
  if (m == 0) return d0;
  Eigen::MatrixXd y(f.size(), m), s(m, m);
  Eigen::VectorXd c_d0(m);
  for (long j = 0; j < m; ++j) y.col(j) = solve(rows[static_cast<size_t>(j)]);
  for (long i = 0; i < m; ++i) {
    c_d0[i] = rows[static_cast<size_t>(i)].dot(d0);
    for (long j = 0; j < m; ++j) s(i, j) = rows[static_cast<size_t>(i)].dot(y.col(j));
  }
  // Redundant rows (the lengths of a closed polygon against its barycentre) make S singular.
  return d0 - y * s.completeOrthogonalDecomposition().solve(c_d0);
}

Eigen::VectorXd sobolev_gradient(const Eigen::MatrixXd& a, const Eigen::VectorXd& differential,
                                 const Eigen::VectorXd& length_gradient) {
  const Eigen::MatrixXd inverse = sobolev_inverse(a);
  // G inverts A on mean-free fields: the means go to the barycentre's multiplier.
  const auto solve = [&](const Eigen::VectorXd& v) { return apply_per_coordinate(inverse, mean_free(v)); };
  return constrained_solve(solve, differential, {length_gradient});
}

}  // namespace taut::relax
