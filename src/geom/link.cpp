#include "taut/geom/link.hpp"

#include <cmath>
#include <numbers>
#include <stdexcept>
#include <string>

namespace taut::geom {

int Component::edge_count() const {
  const int n = vertex_count();
  return closed ? n : std::max(0, n - 1);
}

int Component::edge_end(int e) const {
  const int n = vertex_count();
  return e + 1 == n ? 0 : e + 1;
}

int Link::vertex_count() const {
  int n = 0;
  for (const auto& c : components) n += c.vertex_count();
  return n;
}

int Link::edge_count() const {
  int n = 0;
  for (const auto& c : components) n += c.edge_count();
  return n;
}

double component_length(const Component& c) {
  double total = 0;
  for (int e = 0; e < c.edge_count(); ++e) total += (c.vertex(c.edge_end(e)) - c.vertex(e)).norm();
  return total;
}

double Link::length() const {
  double total = 0;
  for (const auto& c : components) total += component_length(c);
  return total;
}

void validate_link(const Link& link) {
  if (link.components.empty()) throw std::invalid_argument("the curve has no components");
  for (int k = 0; k < link.component_count(); ++k) {
    const Component& c = link.components[k];
    const std::string where = "component " + std::to_string(k);
    const int minimum = c.closed ? 3 : 2;
    if (c.vertex_count() < minimum) {
      throw std::invalid_argument(where + ": " + (c.closed ? "a closed" : "an open") +
                                  " component needs at least " + std::to_string(minimum) +
                                  " vertices, found " + std::to_string(c.vertex_count()));
    }
    for (int i = 0; i < c.vertex_count(); ++i) {
      if (!c.vertices.row(i).allFinite()) {
        throw std::invalid_argument(where + " vertex " + std::to_string(i) +
                                    ": coordinates must be finite numbers");
      }
      // Squared distances and the cubics of the isotopy check overflow or underflow beyond this:
      // a trefoil scaled by 1e100 measured Rop_p 22.46 with no struts. Ropelength is scale-free.
      if (!(c.vertices.row(i).cwiseAbs().maxCoeff() <= kLargestCoordinate)) {
        throw std::invalid_argument(where + " vertex " + std::to_string(i) +
                                    ": coordinates must be at most 1e30 in size (ropelength is scale-free: "
                                    "rescale the curve)");
      }
    }
    for (int e = 0; e < c.edge_count(); ++e) {
      const double len = (c.vertex(c.edge_end(e)) - c.vertex(e)).norm();
      if (len > 0 && len < kSmallestEdge) {
        throw std::invalid_argument(where + " vertex " + std::to_string(c.edge_end(e)) +
                                    ": an edge shorter than 1e-30 (ropelength is scale-free: rescale the curve)");
      }
      if (!(len > 0)) {
        throw std::invalid_argument(where + " vertex " + std::to_string(c.edge_end(e)) +
                                    ": repeats vertex " + std::to_string(e) +
                                    " (zero-length edge)");
      }
    }
  }
}

Component regular_polygon(int n, double radius) {
  Component c;
  c.closed = true;
  c.vertices.resize(n, 3);
  for (int i = 0; i < n; ++i) {
    const double t = 2 * std::numbers::pi * i / n;
    c.vertices.row(i) << radius * std::cos(t), radius * std::sin(t), 0.0;
  }
  return c;
}

}  // namespace taut::geom
