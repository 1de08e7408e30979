#include "taut/relax/tangent_point.hpp"

#include <fmt/format.h>

#include <cmath>
#include <limits>
#include <stdexcept>
#include <vector>

#include "edges.hpp"

namespace taut::relax {
namespace {

using geom::Vec3;
using detail::Edge;

// k(x, y, T) = N^(alpha/2) D^(-beta/2) with d = x - y, c = T.d, N = |d|^2 - c^2, D = |d|^2; and
// with gradients its derivatives by d and by T (T held as a free vector).
struct Kernel {
  double alpha, beta;
  double value(const Vec3& d, const Vec3& t) const {
    const double dd = d.squaredNorm(), c = t.dot(d);
    const double n = std::max(dd - c * c, 0.0);
    return std::pow(n, 0.5 * alpha) * std::pow(dd, -0.5 * beta);
  }
  double value(const Vec3& d, const Vec3& t, Vec3& by_d, Vec3& by_t) const {
    const double dd = d.squaredNorm(), c = t.dot(d);
    const double n = std::max(dd - c * c, 0.0);
    const double np = std::pow(n, 0.5 * alpha), dp = std::pow(dd, -0.5 * beta);
    // d/dN of N^(alpha/2): finite for alpha >= 2; at N = 0 (d along T) it is 0 for alpha > 2.
    const double dn = n > 0 ? 0.5 * alpha * np / n : (alpha == 2.0 ? 1.0 : 0.0);
    by_d = dn * dp * (2 * d - 2 * c * t) - beta * np * dp / dd * d;
    by_t = dn * dp * (-2 * c * d);
    return np * dp;
  }
};

}  // namespace

void TangentPointOptions::validate() const {
  if (!(alpha > 0) || !std::isfinite(alpha)) throw std::invalid_argument("TangentPointOptions.alpha must be > 0");
  if (!(beta > alpha + 1) || !std::isfinite(beta))
    throw std::invalid_argument("TangentPointOptions.beta must be > alpha + 1 (a repulsive energy)");
}

std::string TangentPointOptions::to_string() const { return fmt::format("alpha={:g} beta={:g}", alpha, beta); }

double tangent_point_energy(const geom::Link& link, const TangentPointOptions& options) {
  options.validate();
  const std::vector<Vec3> x = detail::vertices_of(link);
  const auto edges = detail::edges_of(link);
  const Kernel k{options.alpha, options.beta};
  double energy = 0;
  for (const Edge& p : edges)
    for (const Edge& q : edges) {
      if (&p == &q || p.shares_a_vertex_with(q)) continue;
      double sum = 0;
      for (const int i : {p.a, p.b})
        for (const int j : {q.a, q.b}) sum += k.value(x[static_cast<size_t>(i)] - x[static_cast<size_t>(j)], p.t);
      energy += 0.25 * p.length * q.length * sum;
    }
  return std::isfinite(energy) ? energy : std::numeric_limits<double>::infinity();
}

double tangent_point_energy(const geom::Link& link, Eigen::VectorXd& gradient, const TangentPointOptions& options) {
  options.validate();
  const std::vector<Vec3> x = detail::vertices_of(link);
  const auto edges = detail::edges_of(link);
  const Kernel k{options.alpha, options.beta};
  std::vector<Vec3> g(x.size(), Vec3::Zero());
  double energy = 0;
  for (const Edge& p : edges)
    for (const Edge& q : edges) {
      if (&p == &q || p.shares_a_vertex_with(q)) continue;
      const double w = 0.25 * p.length * q.length;
      double sum = 0;
      Vec3 by_t = Vec3::Zero();
      for (const int i : {p.a, p.b})
        for (const int j : {q.a, q.b}) {
          Vec3 kd, kt;
          sum += k.value(x[static_cast<size_t>(i)] - x[static_cast<size_t>(j)], p.t, kd, kt);
          g[static_cast<size_t>(i)] += w * kd;
          g[static_cast<size_t>(j)] -= w * kd;
          by_t += kt;
        }
      energy += w * sum;
      // Through the lengths (dl/de = T) and through T_I = e_I / l_I (dT/de = (1 - T T^t) / l).
      const Vec3 by_ep = 0.25 * q.length * sum * p.t + w * (by_t - p.t * p.t.dot(by_t)) / p.length;
      const Vec3 by_eq = 0.25 * p.length * sum * q.t;
      g[static_cast<size_t>(p.b)] += by_ep;
      g[static_cast<size_t>(p.a)] -= by_ep;
      g[static_cast<size_t>(q.b)] += by_eq;
      g[static_cast<size_t>(q.a)] -= by_eq;
    }
  gradient.resize(3 * static_cast<long>(x.size()));
  for (size_t i = 0; i < g.size(); ++i) gradient.segment<3>(3 * static_cast<long>(i)) = g[i];
  return std::isfinite(energy) ? energy : std::numeric_limits<double>::infinity();
}

}  // namespace taut::relax
