#include "taut/relax/sobolev.hpp"

#include <Eigen/Dense>
#include <cmath>
#include <memory>
#include <vector>

#include "edges.hpp"

namespace taut::relax {
namespace {

using geom::Vec3;
using detail::Edge;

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
  const auto edges = detail::edges_of(link);
  Eigen::MatrixXd a = Eigen::MatrixXd::Zero(link.vertex_count(), link.vertex_count());
  for (const Edge& p : edges)
    for (const Edge& q : edges) {
      if (&p == &q || p.shares_a_vertex_with(q)) continue;
      const Vec3 d = p.mid - q.mid;
      const double r2 = d.squaredNorm();
      const double w = p.length * q.length / std::pow(r2, sigma + 0.5);
      const double w0 = w * p.t.cross(d).squaredNorm() / (r2 * r2);
      // High order: (D_I u - D_J u)^2 with D_I u = (u_b - u_a) / l_I.
      const int idx[4] = {p.a, p.b, q.a, q.b};
      const double hi[4] = {-1 / p.length, 1 / p.length, 1 / q.length, -1 / q.length};
      const double lo[4] = {0.5, 0.5, -0.5, -0.5};  // u_I - u_J
      for (int i = 0; i < 4; ++i)
        for (int j = 0; j < 4; ++j) a(idx[i], idx[j]) += w * hi[i] * hi[j] + w0 * lo[i] * lo[j];
    }
  return a;
}

std::function<Eigen::VectorXd(const Eigen::VectorXd&)> sobolev_solver(const Eigen::MatrixXd& a) {
  const long n = a.rows();
  auto lu = std::make_shared<Eigen::PartialPivLU<Eigen::MatrixXd>>(with_mean_row(a));
  return [lu, n](const Eigen::VectorXd& f) {
    Eigen::MatrixXd rhs = Eigen::MatrixXd::Zero(n + 1, 3);
    for (long i = 0; i < n; ++i)
      for (int c = 0; c < 3; ++c) rhs(i, c) = f[3 * i + c];
    const Eigen::MatrixXd x = lu->solve(rhs);
    Eigen::VectorXd g(3 * n);
    for (long i = 0; i < n; ++i)
      for (int c = 0; c < 3; ++c) g[3 * i + c] = x(i, c);
    return g;
  };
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
  return constrained_solve(sobolev_solver(a), differential, {length_gradient});
}

}  // namespace taut::relax
