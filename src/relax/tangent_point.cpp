#include "taut/relax/tangent_point.hpp"

#include <fmt/format.h>

#include <array>
#include <cmath>
#include <limits>
#include <stdexcept>
#include <vector>

#include "edges.hpp"
#include "power.hpp"

namespace taut::relax {
namespace {

using geom::Vec3;
using detail::Edge;

// k(x, y, T) = N^(alpha/2) D^(-beta/2) with d = x - y, c = T.d, N = |T x d|^2, D = |d|^2; and
// with gradients its derivatives by d and by T (T held as a free vector, N = |d|^2 - c^2).
class Kernel {
 public:
  explicit Kernel(const TangentPointOptions& o)
      : alpha_(o.alpha), beta_(o.beta), tangential_(0.5 * o.alpha), radial_(-0.5 * o.beta) {}
  double value(const Vec3& d, const Vec3& t) const {
    return tangential_(t.cross(d).squaredNorm()) * radial_(d.squaredNorm());
  }
  double value(const Vec3& d, const Vec3& t, Vec3& by_d, Vec3& by_t) const {
    const double dd = d.squaredNorm(), c = t.dot(d), n = t.cross(d).squaredNorm();
    const double np = tangential_(n), dp = radial_(dd);
    // d/dN of N^(alpha/2): finite for alpha >= 2; at N = 0 (d along T) it is 0 for alpha > 2.
    const double dn = n > 0 ? 0.5 * alpha_ * np / n : (alpha_ == 2.0 ? 1.0 : 0.0);
    by_d = dn * dp * (2 * d - 2 * c * t) - beta_ * np * dp / dd * d;
    by_t = dn * dp * (-2 * c * d);
    return np * dp;
  }

 private:
  double alpha_, beta_;
  detail::Power tangential_, radial_;
};

// The edges at each vertex (two on a closed component, one at the ends of an open one).
struct EdgesAt {
  std::vector<std::array<int, 2>> edge;
  std::vector<int> count;
  EdgesAt(const std::vector<Edge>& edges, size_t vertices) : edge(vertices), count(vertices, 0) {
    for (size_t e = 0; e < edges.size(); ++e)
      for (const int v : {edges[e].a, edges[e].b}) edge[static_cast<size_t>(v)][static_cast<size_t>(count[static_cast<size_t>(v)]++)] = static_cast<int>(e);
  }
};

// E = sum_I l_I / 4 sum_j w_Ij (k(x_a - x_j, T_I) + k(x_b - x_j, T_I)), I = (a, b), with
// w_Ij the total length of the edges at j that share no vertex with I: the ordered sum over edge
// pairs regrouped by vertex, half the kernel evaluations. With `gradient`, its exact gradient.
double energy_of(const geom::Link& link, const TangentPointOptions& options, Eigen::VectorXd* gradient) {
  options.validate();
  const std::vector<Vec3> x = detail::vertices_of(link);
  const auto edges = detail::edges_of(link);
  const EdgesAt at(edges, x.size());
  const Kernel k(options);
  const int n = static_cast<int>(x.size());
  std::vector<Vec3> g(gradient ? x.size() : 0, Vec3::Zero());
  std::vector<double> by_length(gradient ? edges.size() : 0, 0.0);  // dE/dl_J through the weights
  double energy = 0;
  for (size_t e = 0; e < edges.size(); ++e) {
    const Edge& p = edges[e];
    const Vec3 &xa = x[static_cast<size_t>(p.a)], &xb = x[static_cast<size_t>(p.b)];
    double row = 0;
    Vec3 by_t = Vec3::Zero();
    for (int j = 0; j < n; ++j) {
      if (j == p.a || j == p.b) continue;
      const auto ju = static_cast<size_t>(j);
      double w = 0;
      for (int m = 0; m < at.count[ju]; ++m) {
        const Edge& q = edges[static_cast<size_t>(at.edge[ju][static_cast<size_t>(m)])];
        if (!p.shares_a_vertex_with(q)) w += q.length;
      }
      if (w == 0) continue;
      double s;
      if (!gradient) {
        s = k.value(xa - x[ju], p.t) + k.value(xb - x[ju], p.t);
      } else {
        Vec3 da, ta, db, tb;
        s = k.value(xa - x[ju], p.t, da, ta) + k.value(xb - x[ju], p.t, db, tb);
        const double c = 0.25 * p.length * w;
        g[static_cast<size_t>(p.a)] += c * da;
        g[static_cast<size_t>(p.b)] += c * db;
        g[ju] -= c * (da + db);
        by_t += w * (ta + tb);
        for (int m = 0; m < at.count[ju]; ++m) {
          const auto q = static_cast<size_t>(at.edge[ju][static_cast<size_t>(m)]);
          if (!p.shares_a_vertex_with(edges[q])) by_length[q] += 0.25 * p.length * s;
        }
      }
      row += w * s;
    }
    energy += 0.25 * p.length * row;
    if (gradient) {
      by_length[e] += 0.25 * row;
      // Through T_I = e_I / l_I (dT/de = (1 - T T^t) / l): the l_I of the weight cancels.
      const Vec3 through_t = 0.25 * (by_t - p.t * p.t.dot(by_t));
      g[static_cast<size_t>(p.b)] += through_t;
      g[static_cast<size_t>(p.a)] -= through_t;
    }
  }
  if (gradient) {
    for (size_t e = 0; e < edges.size(); ++e) {  // dl/de = T
      g[static_cast<size_t>(edges[e].b)] += by_length[e] * edges[e].t;
      g[static_cast<size_t>(edges[e].a)] -= by_length[e] * edges[e].t;
    }
    gradient->resize(3 * static_cast<long>(x.size()));
    for (size_t i = 0; i < g.size(); ++i) gradient->segment<3>(3 * static_cast<long>(i)) = g[i];
  }
  return std::isfinite(energy) ? energy : std::numeric_limits<double>::infinity();
}

}  // namespace

void TangentPointOptions::validate() const {
  if (!(alpha > 0) || !std::isfinite(alpha)) throw std::invalid_argument("TangentPointOptions.alpha must be > 0");
  if (!(beta > alpha + 1) || !std::isfinite(beta))
    throw std::invalid_argument("TangentPointOptions.beta must be > alpha + 1 (a repulsive energy)");
}

std::string TangentPointOptions::to_string() const { return fmt::format("alpha={:g} beta={:g}", alpha, beta); }

double tangent_point_energy(const geom::Link& link, const TangentPointOptions& options) {
  return energy_of(link, options, nullptr);
}

double tangent_point_energy(const geom::Link& link, Eigen::VectorXd& gradient, const TangentPointOptions& options) {
  return energy_of(link, options, &gradient);
}

}  // namespace taut::relax
