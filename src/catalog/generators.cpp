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

namespace {

// A unit ring about `centre` in the plane of the unit vectors u and v.
geom::Component ring(const geom::Vec3& centre, const geom::Vec3& u, const geom::Vec3& v, int vertices) {
  geom::Component c;
  c.closed = true;
  c.vertices.resize(vertices, 3);
  for (int i = 0; i < vertices; ++i) {
    const double t = 2 * std::numbers::pi * i / vertices;
    c.vertices.row(i) = (centre + std::cos(t) * u + std::sin(t) * v).transpose();
  }
  return c;
}

void check_rings(const char* what, int rings, int least, int vertices) {
  if (rings < least || rings > 100000 || vertices < 3)
    throw std::invalid_argument(std::string(what) + ": expected at least " + std::to_string(least) +
                                " rings of at least 3 vertices");
}

}  // namespace

geom::Link ring_chain(int rings, int vertices) {
  check_rings("chain", rings, 2, vertices);
  geom::Link link;
  const geom::Vec3 x(1, 0, 0), y(0, 1, 0), z(0, 0, 1);
  for (int k = 0; k < rings; ++k) link.components.push_back(ring(1.5 * k * x, x, k % 2 ? z : y, vertices));
  return link;
}

geom::Link ring_necklace(int rings, int vertices) {
  // Below five rings the circle of centres is smaller than a ring: the rings would not link.
  check_rings("necklace", rings, 5, vertices);
  // The odd number nearest rings / 2: rings / 2 itself, or for an odd count of rings the one
  // above it, for an even one the one below.
  int m = rings / 2;
  if (m % 2 == 0) m += rings % 2 == 1 ? 1 : -1;
  const double radius = 0.75 / std::sin(std::numbers::pi / rings);  // neighbours 1.5 apart
  geom::Link link;
  for (int k = 0; k < rings; ++k) {
    const double theta = 2 * std::numbers::pi * k / rings, turn = std::numbers::pi * m * k / rings;
    const geom::Vec3 radial(std::cos(theta), std::sin(theta), 0), tangent(-std::sin(theta), std::cos(theta), 0);
    const geom::Vec3 normal = std::cos(turn) * geom::Vec3(0, 0, 1) + std::sin(turn) * radial;
    link.components.push_back(ring(radius * radial, tangent, normal, vertices));
  }
  return link;
}

}  // namespace taut::catalog
