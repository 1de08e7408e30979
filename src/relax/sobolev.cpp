#include "taut/relax/sobolev.hpp"

#include <Eigen/Dense>
#include <cmath>
#include <memory>
#include <vector>

namespace taut::relax {
namespace {

using geom::Vec3;

struct Edge {
  int a = 0, b = 0;
  Vec3 mid, t;
  double length = 0;
};

std::vector<Edge> edges_of(const geom::Link& link) {
  std::vector<Edge> out;
  int first = 0;
  for (const auto& c : link.components) {
    for (int e = 0; e < c.edge_count(); ++e) {
      const Vec3 p = c.vertex(e), q = c.vertex(c.edge_end(e));
      Edge edge;
      edge.a = first + e;
      edge.b = first + c.edge_end(e);
      edge.mid = 0.5 * (p + q);
      edge.length = (q - p).norm();
      edge.t = (q - p) / edge.length;
      out.push_back(edge);
    }
    first += c.vertex_count();
  }
  return out;
}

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
  const auto edges = edges_of(link);
  Eigen::MatrixXd a = Eigen::MatrixXd::Zero(link.vertex_count(), link.vertex_count());
  for (const Edge& p : edges)
    for (const Edge& q : edges) {
      if (&p == &q || p.a == q.a || p.a == q.b || p.b == q.a || p.b == q.b) continue;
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

Eigen::VectorXd sobolev_gradient(const Eigen::MatrixXd& a, const Eigen::VectorXd& differential,
                                 const Eigen::VectorXd& length_gradient) {
  const auto solve = sobolev_solver(a);
  Eigen::VectorXd g = solve(differential);
  // The length held too: the A-orthogonal projection along h = A^-1 (length gradient).
  if (length_gradient.squaredNorm() > 0) {
    const Eigen::VectorXd h = solve(length_gradient);
    const double hh = length_gradient.dot(h);
    if (hh > 0) g -= (length_gradient.dot(g) / hh) * h;
  }
  return g;
}

}  // namespace taut::relax
