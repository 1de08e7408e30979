#include "taut/fem/global_curvature.hpp"

#include <Eigen/Geometry>
#include <algorithm>
#include <array>
#include <cmath>
#include <cstdint>
#include <limits>
#include <unordered_map>
#include <vector>

#include "taut/fem/bending.hpp"
#include "taut/thickness/rho_g.hpp"

namespace taut::fem {

std::vector<Vec3> node_tangents(const P2Curve& curve) {
  std::vector<Vec3> t(curve.node_count(), Vec3::Zero());
  for (int e = 0; e < curve.element_count(); ++e) {
    const auto n = curve.element_nodes(e);
    const Vec3 a = curve.node(n[0]), m = curve.node(n[1]), b = curve.node(n[2]);
    for (int k = 0; k < 3; ++k) {
      const auto d = shape_derivative(0.5 * k);
      t[n[k]] += (d[0] * a + d[1] * m + d[2] * b).normalized();
    }
  }
  for (Vec3& v : t) v.normalize();
  return t;
}

namespace {

// Nodes bucketed in a uniform grid of cubes of side `cell`, so that the candidates y of a node x
// can be visited in shells of cubes at increasing distance from x: a cube k shells away is at
// least (k − 1) cell away, and since R_pt(x − y, ·) ≥ |x − y| / 2 the search ends once
// (k − 1) cell / 2 reaches the best value found. The result is that of the full search.
class NodeGrid {
 public:
  NodeGrid(const P2Curve& curve, double cell) : cell_(cell) {
    lo_ = hi_ = key(curve.node(0));
    for (int i = 0; i < curve.node_count(); ++i) {
      const std::array<int, 3> k = key(curve.node(i));
      for (int c = 0; c < 3; ++c) {
        lo_[c] = std::min(lo_[c], k[c]);
        hi_[c] = std::max(hi_[c], k[c]);
      }
      cells_[pack(k)].push_back(i);
    }
  }

  // visit(j) for the nodes of the cubes in shell k around the cube of x; false once the shell
  // lies wholly outside the occupied box.
  template <class Visit>
  bool visit_shell(const Vec3& x, int k, Visit&& visit) const {
    const std::array<int, 3> c = key(x);
    bool any = false;
    for (int dx = -k; dx <= k; ++dx)
      for (int dy = -k; dy <= k; ++dy) {
        // On the shell's faces in x or y every dz; inside them only its top and bottom.
        const bool side = std::max(std::abs(dx), std::abs(dy)) == k;
        for (int dz = -k; dz <= k; dz += side || k == 0 ? 1 : 2 * k) {
          const std::array<int, 3> q{c[0] + dx, c[1] + dy, c[2] + dz};
          if (!inside(q)) continue;
          any = true;
          const auto it = cells_.find(pack(q));
          if (it != cells_.end())
            for (int j : it->second) visit(j);
        }
      }
    return any || k == 0;
  }

  double cell() const { return cell_; }

 private:
  std::array<int, 3> key(const Vec3& p) const {
    // Clamped so that far-off points stay representable (they then share cubes: more candidates,
    // never fewer).
    const auto index = [this](double v) { return static_cast<int>(std::clamp(std::floor(v / cell_), -1e8, 1e8)); };
    return {index(p.x()), index(p.y()), index(p.z())};
  }
  bool inside(const std::array<int, 3>& q) const {
    for (int c = 0; c < 3; ++c)
      if (q[c] < lo_[c] || q[c] > hi_[c]) return false;
    return true;
  }
  static std::uint64_t pack(const std::array<int, 3>& k) {
    const auto u = [](int v) { return static_cast<std::uint64_t>(static_cast<std::uint32_t>(v) & 0x1fffff); };
    return u(k[0]) | (u(k[1]) << 21) | (u(k[2]) << 42);
  }

  double cell_;
  std::array<int, 3> lo_{}, hi_{};
  std::unordered_map<std::uint64_t, std::vector<int>> cells_;
};

}  // namespace

Eigen::VectorXd global_radius_of_curvature(const P2Curve& curve) {
  const int n = curve.node_count();
  Eigen::VectorXd rho(n);
  if (n == 0) return rho;
  const std::vector<Vec3> tau = node_tangents(curve);
  const Eigen::VectorXd kappa = weak_curvature(curve);
  // Cubes of about eight node spacings, and at least 1/200 of the curve's extent (so that a
  // shell never holds more than a few million cubes).
  Eigen::AlignedBox3d box;
  for (int i = 0; i < n; ++i) box.extend(curve.node(i));
  const double spacing = element_lengths(curve).sum() / std::max(n, 1);
  double cell = std::max(8 * spacing, box.diagonal().norm() / 200);
  if (!(cell > 0) || !std::isfinite(cell)) cell = 1;  // all nodes at one point
  const NodeGrid grid(curve, cell);
  for (int i = 0; i < n; ++i) {
    const double k = kappa.segment<3>(3 * i).norm();
    double best = k > 0 ? 1 / k : std::numeric_limits<double>::infinity();
    const Vec3 x = curve.node(i);
    auto candidate = [&](int j) {
      if (j == i) return;
      const Vec3 a = x - curve.node(j);
      if (0.5 * a.norm() >= best) return;  // R_pt >= |a| / 2
      best = std::min(best, thickness::point_tangent_radius(a, tau[j]));
    };
    for (int shell = 0; (shell - 1) * grid.cell() / 2 < best; ++shell)
      if (!grid.visit_shell(x, shell, candidate)) break;
    rho[i] = best;
  }
  return rho;
}

}  // namespace taut::fem
