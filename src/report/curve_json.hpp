#pragma once
// (Private to src/report.) Curves as the compact JSON of frames.json and of the report's data:
// components {"closed", "points": [x0, y0, z0, ...]} with coordinates to 6 significant digits of
// the curve's size, so that the files stay small.

#include <cmath>
#include <nlohmann/json.hpp>

#include "taut/geom/link.hpp"
#include "taut/thickness/minrad.hpp"
#include "taut/thickness/thickness.hpp"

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

// radius / MinRad per vertex: the curvature of the polygon at the scale of the tube; averaged over
// `window` vertices either side (a sampled P2 curve's curvature jumps at element ends).
inline nlohmann::json curvature_json(const geom::Link& link, double radius, int window) {
  nlohmann::json out = nlohmann::json::array();
  const auto minrads = thickness::vertex_minrads(link);
  for (const auto& component : minrads) {
    std::vector<double> values;
    for (const auto& m : component) {
      const double v = m.value();
      values.push_back(std::isfinite(v) && v > 0 ? radius / v : 0.0);
    }
    const int n = static_cast<int>(values.size());
    std::vector<double> smooth(values.size());
    for (int i = 0; i < n; ++i) {
      double sum = 0;
      int count = 0;
      for (int j = i - window; j <= i + window; ++j) {
        if (j < 0 || j >= n) continue;
        sum += values[static_cast<size_t>(j)];
        ++count;
      }
      smooth[static_cast<size_t>(i)] = detail::rounded(sum / count, 1e-4);
    }
    out.push_back(smooth);
  }
  return out;
}

inline nlohmann::json struts_json(const thickness::ThicknessReport& r, double quantum) {
  std::vector<double> flat;
  for (const auto& s : r.struts)
    for (const geom::Vec3& p : {s.p, s.q})
      for (int a = 0; a < 3; ++a) flat.push_back(detail::rounded(p[a], quantum));
  return flat;
}

}  // namespace taut::report::detail
