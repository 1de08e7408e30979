#pragma once
// (Private to src/report.) Curves as the compact JSON of frames.json and of the report's data:
// components {"closed", "points": [x0, y0, z0, ...]} with coordinates to 6 significant digits of
// the curve's size, so that the files stay small.

#include <cmath>
#include <nlohmann/json.hpp>

#include "taut/geom/link.hpp"

namespace taut::report::detail {

/// The rounding step: 1e-5 of the largest coordinate's decade (1e-6 for an empty curve).
inline double coordinate_quantum(const geom::Link& link) {
  double size = 0;
  for (const auto& c : link.components)
    if (c.vertex_count() > 0) size = std::max(size, c.vertices.cwiseAbs().maxCoeff());
  return size > 0 ? std::pow(10.0, std::floor(std::log10(size)) - 5) : 1e-6;
}

inline double rounded(double x, double quantum) { return std::round(x / quantum) * quantum; }

inline nlohmann::json components_json(const geom::Link& link) {
  const double quantum = coordinate_quantum(link);
  nlohmann::json components = nlohmann::json::array();
  for (const auto& c : link.components) {
    std::vector<double> points;
    points.reserve(static_cast<size_t>(3 * c.vertex_count()));
    for (int i = 0; i < c.vertex_count(); ++i)
      for (int a = 0; a < 3; ++a) points.push_back(rounded(c.vertices(i, a), quantum));
    components.push_back({{"closed", c.closed}, {"points", points}});
  }
  return components;
}

}  // namespace taut::report::detail
