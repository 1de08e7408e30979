#include "taut/tighten/rigidity.hpp"

#include "taut/thickness/minrad.hpp"

namespace taut::tighten {

std::vector<int> vertex_offsets(const geom::Link& link) {
  std::vector<int> off{0};
  for (const auto& c : link.components) off.push_back(off.back() + c.vertex_count());
  return off;
}

Eigen::VectorXd flatten(const geom::Link& link) {
  Eigen::VectorXd x(3 * link.vertex_count());
  long k = 0;
  for (const auto& c : link.components)
    for (int i = 0; i < c.vertex_count(); ++i)
      for (int d = 0; d < 3; ++d) x[k++] = c.vertices(i, d);
  return x;
}

void unflatten(const Eigen::VectorXd& x, geom::Link& link) {
  long k = 0;
  for (auto& c : link.components)
    for (int i = 0; i < c.vertex_count(); ++i)
      for (int d = 0; d < 3; ++d) c.vertices(i, d) = x[k++];
}

Eigen::VectorXd length_gradient(const geom::Link& link) {
  Eigen::VectorXd g(3 * link.vertex_count());
  long k = 0;
  for (const auto& c : link.components) {
    const geom::Vertices gc = thickness::length_gradient(c);
    for (int i = 0; i < c.vertex_count(); ++i)
      for (int d = 0; d < 3; ++d) g[k++] = gc(i, d);
  }
  return g;
}

std::array<int, 4> strut_vertices(const geom::Link& link, const std::vector<int>& offsets,
                                  const thickness::CriticalPair& s) {
  const auto& a = link.components[s.comp_a];
  const auto& b = link.components[s.comp_b];
  return {offsets[s.comp_a] + s.edge_a, offsets[s.comp_a] + a.edge_end(s.edge_a),
          offsets[s.comp_b] + s.edge_b, offsets[s.comp_b] + b.edge_end(s.edge_b)};
}

std::array<int, 3> kink_vertices(const geom::Link& link, const std::vector<int>& offsets,
                                 const thickness::Kink& k) {
  const int n = link.components[k.component].vertex_count();
  const int o = offsets[k.component];
  return {o + (k.vertex + n - 1) % n, o + k.vertex, o + (k.vertex + 1) % n};
}

Eigen::SparseMatrix<double> rigidity_matrix(const geom::Link& link,
                                            const std::vector<thickness::CriticalPair>& struts,
                                            const std::vector<thickness::Kink>& kinks) {
  const std::vector<int> off = vertex_offsets(link);
  std::vector<Eigen::Triplet<double>> t;
  t.reserve(12 * struts.size() + 9 * kinks.size());
  auto add = [&](int col, int vertex, const Eigen::Vector3d& g) {
    for (int d = 0; d < 3; ++d)
      if (g[d] != 0) t.emplace_back(3 * vertex + d, col, -g[d]);
  };
  int col = 0;
  for (const auto& s : struts) {
    const Eigen::Matrix<double, 4, 3> g = thickness::strut_gradient(s);
    const auto verts = strut_vertices(link, off, s);
    for (int r = 0; r < 4; ++r) add(col, verts[r], g.row(r).transpose());
    ++col;
  }
  for (const auto& k : kinks) {
    const auto& c = link.components[k.component];
    const auto verts = kink_vertices(link, off, k);
    const auto at = [&](int r) { return c.vertex(verts[r] - off[k.component]); };
    const auto m = k.side > 0 ? thickness::minrad_plus_with_gradient(at(0), at(1), at(2))
                              : thickness::minrad_minus_with_gradient(at(0), at(1), at(2));
    for (int r = 0; r < 3; ++r) add(col, verts[r], m.gradient.segment<3>(3 * r));
    ++col;
  }
  Eigen::SparseMatrix<double> A(3 * link.vertex_count(), col);
  A.setFromTriplets(t.begin(), t.end());
  return A;
}

ConstrainedGradient constrained_gradient(const Eigen::SparseMatrix<double>& A,
                                         const Eigen::VectorXd& grad_f,
                                         const NnlsOptions& options,
                                         const std::vector<char>& initial_free) {
  ConstrainedGradient out;
  out.nnls = solve_nnls(A, -grad_f, options, initial_free);
  out.multipliers = out.nnls.x;
  out.direction = -grad_f - A * out.multipliers;
  const double g = grad_f.norm();
  out.residual = g > 0 ? out.direction.norm() / g : 0.0;
  return out;
}

}  // namespace taut::tighten
