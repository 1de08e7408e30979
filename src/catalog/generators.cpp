#include "taut/catalog/generators.hpp"

#include <cmath>
#include <numbers>
#include <numeric>
#include <stdexcept>

namespace taut::catalog {

geom::Link torus_link(int p, int q, int vertices) {
  if (p < 2 || q < 2) throw std::invalid_argument("torus link T(p, q): p and q must be at least 2");
  if (vertices < 3) throw std::invalid_argument("a closed curve needs at least 3 vertices");
  const int d = std::gcd(p, q), pp = p / d, qq = q / d;
  constexpr double kCore = 2, kTube = 1;
  geom::Link link;
  for (int k = 0; k < d; ++k) {
    geom::Component c;
    c.closed = true;
    c.vertices.resize(vertices, 3);
    for (int i = 0; i < vertices; ++i) {
      const double t = 2 * std::numbers::pi * i / vertices;
      const double phi = pp * t;
      const double theta = qq * t - 2 * std::numbers::pi * k / (d * pp);
      const double rho = kCore + kTube * std::cos(theta);
      c.vertices.row(i) << rho * std::cos(phi), rho * std::sin(phi), kTube * std::sin(theta);
    }
    link.components.push_back(std::move(c));
  }
  return link;
}

geom::Link lissajous_knot(const std::array<int, 3>& n, const std::array<double, 3>& phase,
                          int vertices) {
  if (vertices < 3) throw std::invalid_argument("a closed curve needs at least 3 vertices");
  for (int k = 0; k < 3; ++k) {
    if (n[k] < 1) throw std::invalid_argument("Lissajous frequencies must be at least 1");
    if (std::gcd(n[k], n[(k + 1) % 3]) != 1)
      throw std::invalid_argument("Lissajous frequencies must be pairwise coprime");
    if (!std::isfinite(phase[k])) throw std::invalid_argument("Lissajous phases must be finite");
  }
  geom::Component c;
  c.closed = true;
  c.vertices.resize(vertices, 3);
  for (int i = 0; i < vertices; ++i) {
    const double t = 2 * std::numbers::pi * i / vertices;
    for (int k = 0; k < 3; ++k) c.vertices(i, k) = std::cos(n[k] * t + phase[k]);
  }
  geom::Link link;
  link.components.push_back(std::move(c));
  return link;
}

}  // namespace taut::catalog
