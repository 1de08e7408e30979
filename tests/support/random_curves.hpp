#pragma once
// Random polygons and links for property tests, including lattice curves (coplanar and
// parallel edges everywhere).

#include <random>

#include "taut/geom/link.hpp"

namespace taut::test {

inline geom::Component random_component(std::mt19937& rng, int n, bool closed, bool lattice,
                                        double shift = 0) {
  std::uniform_real_distribution<double> real(-1.0, 1.0);
  std::uniform_int_distribution<int> cell(0, 3);
  geom::Component c;
  c.closed = closed;
  c.vertices.resize(n, 3);
  for (int i = 0; i < n; ++i) {
    for (int d = 0; d < 3; ++d) c.vertices(i, d) = lattice ? cell(rng) : real(rng);
    c.vertices(i, 0) += shift;
    // Lattice walks may repeat a vertex; move it to keep every edge of positive length.
    if (i > 0 && (c.vertex(i) - c.vertex(i - 1)).norm() == 0) c.vertices(i, 2) += 1;
  }
  if (closed && (c.vertex(n - 1) - c.vertex(0)).norm() == 0) c.vertices(n - 1, 1) += 1;
  return c;
}

inline geom::Link random_link(std::mt19937& rng, int components, bool lattice) {
  std::uniform_int_distribution<int> size(4, 24);
  geom::Link link;
  for (int k = 0; k < components; ++k) {
    const bool closed = (rng() % 4) != 0;
    link.components.push_back(random_component(rng, size(rng), closed, lattice, 0.7 * k));
  }
  return link;
}

/// A planar bow tie whose edges 0 and 2 cross at the origin.
inline geom::Link bowtie() {
  geom::Component c;
  c.vertices.resize(4, 3);
  c.vertices << -1, -1, 0, 1, 1, 0, 1, -1, 0, -1, 1, 0;
  geom::Link link;
  link.components.push_back(c);
  return link;
}

}  // namespace taut::test
