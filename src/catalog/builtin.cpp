#include "taut/catalog/builtin.hpp"

#include <cmath>
#include <functional>
#include <numbers>
#include <stdexcept>

namespace taut::catalog {
namespace {

geom::Link sample_closed(int n, const std::function<geom::Vec3(double)>& f) {
  if (n < 3) throw std::invalid_argument("a closed curve needs at least 3 vertices");
  geom::Component c;
  c.closed = true;
  c.vertices.resize(n, 3);
  for (int i = 0; i < n; ++i) c.vertices.row(i) = f(2 * std::numbers::pi * i / n).transpose();
  geom::Link link;
  link.components.push_back(std::move(c));
  return link;
}

}  // namespace

geom::Link parametric_trefoil(int vertices) {
  return sample_closed(vertices, [](double t) {
    return geom::Vec3(std::sin(t) + 2 * std::sin(2 * t), std::cos(t) - 2 * std::cos(2 * t),
                      -std::sin(3 * t));
  });
}

geom::Link parametric_figure_eight(int vertices) {
  return sample_closed(vertices, [](double t) {
    const double r = 2 + std::cos(2 * t);
    return geom::Vec3(r * std::cos(3 * t), r * std::sin(3 * t), std::sin(4 * t));
  });
}

geom::Link circle(int vertices) {
  geom::Link link;
  link.components.push_back(geom::regular_polygon(vertices));
  return link;
}

geom::Link hopf_link(int vertices, double looseness) {
  if (vertices < 3) throw std::invalid_argument("a closed curve needs at least 3 vertices");
  if (!(looseness >= 0)) throw std::invalid_argument("hopf_link: looseness must be >= 0");
  const double r = 1 + looseness;
  geom::Link link;
  for (int k = 0; k < 2; ++k) {
    geom::Component c;
    c.closed = true;
    c.vertices.resize(vertices, 3);
    for (int i = 0; i < vertices; ++i) {
      const double t = 2 * std::numbers::pi * i / vertices;
      const geom::Vec3 p = k == 0 ? geom::Vec3(r * std::cos(t), r * std::sin(t), 0)
                                  : geom::Vec3(1 + r * std::cos(t), 0, r * std::sin(t));
      c.vertices.row(i) = p.transpose();
    }
    link.components.push_back(std::move(c));
  }
  return link;
}

geom::Link borromean_rings(int vertices) {
  if (vertices < 3) throw std::invalid_argument("a closed curve needs at least 3 vertices");
  geom::Link link;
  for (int k = 0; k < 3; ++k) {
    geom::Component c;
    c.closed = true;
    c.vertices.resize(vertices, 3);
    for (int i = 0; i < vertices; ++i) {
      const double t = 2 * std::numbers::pi * i / vertices;
      // Ellipse k lies in the plane of axes k and k+1, its major axis (2) along axis k.
      geom::Vec3 p = geom::Vec3::Zero();
      p[k] = 2 * std::cos(t);
      p[(k + 1) % 3] = std::sin(t);
      c.vertices.row(i) = p.transpose();
    }
    link.components.push_back(std::move(c));
  }
  return link;
}

std::vector<std::string> builtin_names() {
  return {"trefoil", "figure-eight", "circle", "hopf", "hopf-loose", "borromean"};
}

geom::Link builtin_curve(const std::string& spec) {
  const size_t colon = spec.find(':');
  const std::string name = spec.substr(0, colon);
  int n = 0;
  if (colon != std::string::npos) {
    const std::string count = spec.substr(colon + 1);
    size_t used = 0;
    try {
      n = std::stoi(count, &used);
    } catch (const std::exception&) {
      used = 0;
    }
    if (used != count.size() || n < 3 || n > 100'000'000)
      throw std::invalid_argument("builtin:" + spec + ": expected a vertex count of at least 3");
  }
  if (name == "trefoil") return parametric_trefoil(n ? n : 300);
  if (name == "figure-eight") return parametric_figure_eight(n ? n : 360);
  if (name == "circle") return circle(n ? n : 100);
  if (name == "hopf") return hopf_link(n ? n : 100, 0.0);
  if (name == "hopf-loose") return hopf_link(n ? n : 100, 0.1);
  if (name == "borromean") return borromean_rings(n ? n : 130);
  throw std::invalid_argument(
      "builtin:" + spec +
      ": unknown curve (expected trefoil, figure-eight, circle, hopf, hopf-loose or borromean)");
}

}  // namespace taut::catalog
