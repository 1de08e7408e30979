#include "taut/tighten/newton.hpp"

#include <Eigen/UmfPackSupport>
#include <algorithm>
#include <cmath>

#include "taut/geom/segment_distance.hpp"
#include "taut/thickness/minrad.hpp"
#include "taut/tighten/inequality_qp.hpp"
#include "taut/tighten/rigidity.hpp"

namespace taut::tighten {

using geom::Vec3;
using Triplets = std::vector<Eigen::Triplet<double>>;

namespace {

// Central differences of an exact gradient g: R^N -> R^N, symmetrized.
template <int N, typename Gradient>
Eigen::Matrix<double, N, N> differentiate(Eigen::Matrix<double, N, 1> x, double step, const Gradient& g) {
  Eigen::Matrix<double, N, N> h;
  for (int i = 0; i < N; ++i) {
    const double xi = x[i];
    x[i] = xi + step;
    const Eigen::Matrix<double, N, 1> up = g(x);
    x[i] = xi - step;
    const Eigen::Matrix<double, N, 1> down = g(x);
    x[i] = xi;
    h.col(i) = (up - down) / (2 * step);
  }
  return 0.5 * (h + h.transpose());
}

Vec3 part(const Eigen::VectorXd& x, int k) { return x.segment<3>(3 * k); }

template <int N>
void scatter(Triplets& t, const Eigen::Matrix<double, N, N>& h, const std::array<int, N / 3>& vertices, double w) {
  for (int a = 0; a < N / 3; ++a)
    for (int b = 0; b < N / 3; ++b)
      for (int i = 0; i < 3; ++i)
        for (int j = 0; j < 3; ++j)
          t.emplace_back(3 * vertices[a] + i, 3 * vertices[b] + j, w * h(3 * a + i, 3 * b + j));
}

double mean_edge(const geom::Link& link) {
  const int edges = link.edge_count();
  return edges > 0 ? link.length() / edges : 1.0;
}

}  // namespace

Eigen::Matrix<double, 12, 12> segment_distance_hessian(const Vec3& p0, const Vec3& p1, const Vec3& q0,
                                                       const Vec3& q1, double h) {
  Eigen::Matrix<double, 12, 1> x;
  x << p0, p1, q0, q1;
  const double size = std::max({(p1 - p0).norm(), (q1 - q0).norm(), 1e-300});
  return differentiate<12>(x, h * size, [](const Eigen::Matrix<double, 12, 1>& y) {
    return geom::distance_gradient(
        geom::closest_points(y.segment<3>(0), y.segment<3>(3), y.segment<3>(6), y.segment<3>(9)));
  });
}

Eigen::Matrix<double, 9, 9> minrad_hessian(const Vec3& prev, const Vec3& v, const Vec3& next, int side, double h) {
  Eigen::Matrix<double, 9, 1> x;
  x << prev, v, next;
  const double size = std::max({(v - prev).norm(), (next - v).norm(), 1e-300});
  return differentiate<9>(x, h * size, [side](const Eigen::Matrix<double, 9, 1>& y) {
    const Vec3 a = y.segment<3>(0), b = y.segment<3>(3), c = y.segment<3>(6);
    return side > 0 ? thickness::minrad_plus_with_gradient(a, b, c).gradient
                    : thickness::minrad_minus_with_gradient(a, b, c).gradient;
  });
}

namespace {

void add_length_hessian(const geom::Link& link, Triplets& t) {
  const std::vector<int> off = vertex_offsets(link);
  for (size_t k = 0; k < link.components.size(); ++k) {
    const auto& c = link.components[k];
    for (int e = 0; e < c.edge_count(); ++e) {
      const int a = off[k] + e, b = off[k] + c.edge_end(e);
      const Vec3 d = c.vertex(c.edge_end(e)) - c.vertex(e);
      const double len = d.norm();
      if (!(len > 0)) continue;
      const Vec3 u = d / len;
      const Eigen::Matrix3d p = (Eigen::Matrix3d::Identity() - u * u.transpose()) / len;
      for (int i = 0; i < 3; ++i)
        for (int j = 0; j < 3; ++j) {
          t.emplace_back(3 * a + i, 3 * a + j, p(i, j));
          t.emplace_back(3 * b + i, 3 * b + j, p(i, j));
          t.emplace_back(3 * a + i, 3 * b + j, -p(i, j));
          t.emplace_back(3 * b + i, 3 * a + j, -p(i, j));
        }
    }
  }
}

// −Σ Λ_k ∇²c_k of the loaded constraints (Λ_k > 0 only).
void add_constraint_hessians(const geom::Link& link, const std::vector<thickness::CriticalPair>& struts,
                             const std::vector<thickness::Kink>& kinks, const Eigen::VectorXd& multipliers,
                             Triplets& t) {
  const std::vector<int> off = vertex_offsets(link);
  const Eigen::VectorXd x = flatten(link);
  for (size_t k = 0; k < struts.size(); ++k) {
    const double w = multipliers[static_cast<Eigen::Index>(k)];
    if (!(w > 0)) continue;
    const auto v = strut_vertices(link, off, struts[k]);
    const auto h = segment_distance_hessian(part(x, v[0]), part(x, v[1]), part(x, v[2]), part(x, v[3]));
    scatter<12>(t, h, v, -0.5 * w);  // c = d / 2
  }
  for (size_t k = 0; k < kinks.size(); ++k) {
    const double w = multipliers[static_cast<Eigen::Index>(struts.size() + k)];
    if (!(w > 0)) continue;
    const auto v = kink_vertices(link, off, kinks[k]);
    scatter<9>(t, minrad_hessian(part(x, v[0]), part(x, v[1]), part(x, v[2]), kinks[k].side), v, -w);
  }
}

}  // namespace

Eigen::SparseMatrix<double> length_hessian(const geom::Link& link) {
  Triplets t;
  add_length_hessian(link, t);
  const int n = 3 * link.vertex_count();
  Eigen::SparseMatrix<double> h(n, n);
  h.setFromTriplets(t.begin(), t.end());
  return h;
}

namespace {

// c_k − target_k for every strut (d/2 − 1) and kink (MinRad − τ) of the lists.
Eigen::VectorXd constraint_slack(const geom::Link& link, const std::vector<thickness::CriticalPair>& struts,
                                 const std::vector<thickness::Kink>& kinks, double tau) {
  const std::vector<int> off = vertex_offsets(link);
  const Eigen::VectorXd x = flatten(link);
  Eigen::VectorXd slack(static_cast<Eigen::Index>(struts.size() + kinks.size()));
  for (size_t k = 0; k < struts.size(); ++k) {
    const auto v = strut_vertices(link, off, struts[k]);
    slack[static_cast<Eigen::Index>(k)] =
        geom::closest_points(part(x, v[0]), part(x, v[1]), part(x, v[2]), part(x, v[3])).distance / 2 - 1;
  }
  for (size_t k = 0; k < kinks.size(); ++k) {
    const auto v = kink_vertices(link, off, kinks[k]);
    const double r = kinks[k].side > 0 ? thickness::minrad_plus(part(x, v[0]), part(x, v[1]), part(x, v[2]))
                                       : thickness::minrad_minus(part(x, v[0]), part(x, v[1]), part(x, v[2]));
    slack[static_cast<Eigen::Index>(struts.size() + k)] = r - tau;
  }
  return slack;
}

// The step as the QP min ½ dᵀ(∇²L + μI)d + ∇Lenᵀd subject to c + ∇cᵀd ≥ target for every
// constraint of the lists: the ones that should separate get multiplier 0.
NewtonStep inequality_step(int n, const Triplets& hessian, double scale, const Eigen::SparseMatrix<double>& a,
                           const Eigen::VectorXd& slack, const Eigen::VectorXd& gradient,
                           const NewtonStepOptions& options) {
  NewtonStep out;
  Eigen::SparseMatrix<double> h(n, n);
  h.setFromTriplets(hessian.begin(), hessian.end());
  const Eigen::SparseMatrix<double> g = -a;  // the rigidity matrix's columns are −∇c
  // The struts' Hessians are concave (the distance is convex), so ∇²L + μI can be indefinite
  // where the interior-point method needs it positive definite: the damping is raised tenfold
  // until it is (at most three times; the caller adapts μ for the next step).
  Eigen::SparseMatrix<double> identity(n, n);
  identity.setIdentity();
  InequalityQpResult qp;
  for (int attempt = 0; attempt < 4; ++attempt) {
    const double shift = attempt == 0 ? 0.0 : options.damping * scale * (std::pow(10.0, attempt) - 1);
    qp = solve_inequality_qp(attempt == 0 ? h : Eigen::SparseMatrix<double>(h + shift * identity), gradient, g, -slack);
    if (qp.status != QpStatus::not_positive_definite) break;
  }
  if (!qp.ok) return out;
  out.ok = true;
  out.direction = std::move(qp.d);
  const double largest = qp.lambda.size() > 0 ? qp.lambda.maxCoeff() : 0.0;
  for (long k = 0; k < qp.lambda.size(); ++k) out.loaded += qp.lambda[k] > options.load_threshold * largest;
  out.multipliers = std::move(qp.lambda);
  return out;
}

}  // namespace

NewtonStep newton_step(const geom::Link& link, const std::vector<thickness::CriticalPair>& struts,
                       const std::vector<thickness::Kink>& kinks, const Eigen::VectorXd& multipliers,
                       const Eigen::VectorXd& gradient, const NewtonStepOptions& options) {
  NewtonStep out;
  const int n = 3 * link.vertex_count();
  const int total = static_cast<int>(struts.size() + kinks.size());
  const double largest = total > 0 ? multipliers.maxCoeff() : 0.0;
  Eigen::VectorXd loads = Eigen::VectorXd::Zero(total);
  std::vector<char> in_step(static_cast<size_t>(total), 0);
  for (int k = 0; k < total; ++k)
    if (multipliers[k] > options.load_threshold * largest) {
      loads[k] = multipliers[k];
      in_step[static_cast<size_t>(k)] = 1;
    }
  const double scale = 1 / mean_edge(link);
  Triplets hessian;
  add_length_hessian(link, hessian);
  add_constraint_hessians(link, struts, kinks, loads, hessian);
  for (int i = 0; i < n; ++i) hessian.emplace_back(i, i, options.damping * scale);
  // G = [∇c_k] for the constraints in the step (the rigidity matrix's columns are −∇c_k); the
  // right side asks for max(target − c, 0).
  const Eigen::SparseMatrix<double> a = rigidity_matrix(link, struts, kinks);
  const Eigen::VectorXd slack = constraint_slack(link, struts, kinks, options.tau);
  if (options.inequality) return inequality_step(n, hessian, scale, a, slack, gradient, options);
  // Active constraints without load that the step would push below their target join it, as
  // in a primal active-set method (a few rounds).
  for (int round = 0; round < options.rounds; ++round) {
    std::vector<int> kept;
    for (int k = 0; k < total; ++k)
      if (in_step[static_cast<size_t>(k)]) kept.push_back(k);
    const int m = static_cast<int>(kept.size());
    Triplets t = hessian;
    Eigen::VectorXd rhs = Eigen::VectorXd::Zero(n + m);
    rhs.head(n) = -gradient;
    for (int j = 0; j < m; ++j) {
      const int k = kept[static_cast<size_t>(j)];
      for (Eigen::SparseMatrix<double>::InnerIterator it(a, k); it; ++it) {
        t.emplace_back(static_cast<int>(it.row()), n + j, -it.value());
        t.emplace_back(n + j, static_cast<int>(it.row()), -it.value());
      }
      t.emplace_back(n + j, n + j, -options.dual_regularization * scale);
      // A constraint above its target is held there, not pulled in: the targets of nearly
      // dependent struts with different slacks contradict each other (as in correction.hpp).
      rhs[n + j] = std::max(-slack[k], 0.0);
    }
    Eigen::SparseMatrix<double> kkt(n + m, n + m);
    kkt.setFromTriplets(t.begin(), t.end());
    Eigen::UmfPackLU<Eigen::SparseMatrix<double>> lu(kkt);
    if (lu.info() != Eigen::Success) return out;
    const Eigen::VectorXd z = lu.solve(rhs);
    if (lu.info() != Eigen::Success || !z.allFinite()) return out;
    out.ok = true;
    out.loaded = m;
    out.direction = z.head(n);
    out.multipliers = Eigen::VectorXd::Zero(total);
    for (int j = 0; j < m; ++j) out.multipliers[kept[static_cast<size_t>(j)]] = -z[n + j];
    // Linearized slack after the step: c + ∇c·d − target = slack − Aᵀd.
    const Eigen::VectorXd after = slack - a.transpose() * out.direction;
    bool added = false;
    for (int k = 0; k < total; ++k)
      if (!in_step[static_cast<size_t>(k)] && after[k] < -options.violation_tolerance) {
        in_step[static_cast<size_t>(k)] = 1;
        added = true;
      }
    if (!added) break;
  }
  return out;
}

}  // namespace taut::tighten
