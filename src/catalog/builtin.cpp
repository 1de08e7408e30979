#include "taut/catalog/builtin.hpp"

#include "taut/catalog/generators.hpp"

#include <cmath>
#include <array>
#include <functional>
#include <numeric>
#include <string>
#include <vector>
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
  return {"trefoil", "figure-eight", "circle", "unknot", "hopf", "hopf-loose", "borromean", "torus:P,Q",
          "lissajous:NX,NY,NZ[,PX,PY,PZ]", "chain:RINGS", "necklace:RINGS"};
}

namespace {

std::vector<std::string> split(const std::string& s, char sep) {
  std::vector<std::string> out;
  std::size_t start = 0;
  for (std::size_t k = 0; k <= s.size(); ++k)
    if (k == s.size() || s[k] == sep) {
      out.push_back(s.substr(start, k - start));
      start = k + 1;
    }
  return out;
}

int vertex_count(const std::string& spec, const std::string& count) {
  size_t used = 0;
  int n = 0;
  try {
    n = std::stoi(count, &used);
  } catch (const std::exception&) {
    used = 0;
  }
  if (used != count.size() || n < 3 || n > 100'000'000)
    throw std::invalid_argument("builtin:" + spec + ": expected a vertex count of at least 3");
  return n;
}

std::vector<double> numbers(const std::string& spec, const std::string& list, size_t expected) {
  std::vector<double> out;
  for (const auto& item : split(list, ',')) {
    size_t used = 0;
    double x = 0;
    try {
      x = std::stod(item, &used);
    } catch (const std::exception&) {
      used = 0;
    }
    if (used == 0 || used != item.size())
      throw std::invalid_argument("builtin:" + spec + ": expected numbers separated by commas, found '" + item + "'");
    out.push_back(x);
  }
  if (out.size() != expected)
    throw std::invalid_argument("builtin:" + spec + ": expected " + std::to_string(expected) + " parameters");
  return out;
}

int as_int(const std::string& spec, double x) {
  if (x != std::floor(x) || std::abs(x) > 1e6)
    throw std::invalid_argument("builtin:" + spec + ": expected whole numbers");
  return static_cast<int>(x);
}

}  // namespace

geom::Link builtin_curve(const std::string& spec) {
  const auto parts = split(spec, ':');
  const std::string& name = parts[0];
  if (name == "torus" || name == "lissajous") {
    if (parts.size() < 2 || parts.size() > 3)
      throw std::invalid_argument("builtin:" + spec + ": expected " + name +
                                  (name == "torus" ? ":P,Q[:N]" : ":NX,NY,NZ[,PX,PY,PZ][:N]"));
    const int n = parts.size() == 3 ? vertex_count(spec, parts[2]) : 0;
    if (name == "torus") {
      const auto pq = numbers(spec, parts[1], 2);
      const int p = as_int(spec, pq[0]), q = as_int(spec, pq[1]);
      const int d = std::gcd(p, q) > 0 ? std::gcd(p, q) : 1;
      return torus_link(p, q, n ? n : 30 * (p + q) / d);
    }
    const auto items = split(parts[1], ',');
    const auto v = numbers(spec, parts[1], items.size() == 6 ? 6 : 3);
    const std::array<int, 3> f{as_int(spec, v[0]), as_int(spec, v[1]), as_int(spec, v[2])};
    const std::array<double, 3> phase =
        v.size() == 6 ? std::array<double, 3>{v[3], v[4], v[5]} : std::array<double, 3>{0.1, 0.7, 0.0};
    return lissajous_knot(f, phase, n ? n : 40 * (f[0] + f[1] + f[2]));
  }
  if (name == "chain" || name == "necklace") {  // chain:RINGS[:N], N vertices per ring
    if (parts.size() < 2 || parts.size() > 3)
      throw std::invalid_argument("builtin:" + spec + ": expected " + name + ":RINGS[:N]");
    const int rings = as_int(spec, numbers(spec, parts[1], 1)[0]);
    const int n = parts.size() == 3 ? vertex_count(spec, parts[2]) : 40;
    return name == "chain" ? ring_chain(rings, n) : ring_necklace(rings, n);
  }
  if (parts.size() > 2)
    throw std::invalid_argument("builtin:" + spec + ": expected NAME or NAME:VERTICES");
  const int n = parts.size() == 2 ? vertex_count(spec, parts[1]) : 0;
  if (name == "trefoil") return parametric_trefoil(n ? n : 300);
  if (name == "figure-eight") return parametric_figure_eight(n ? n : 360);
  if (name == "circle" || name == "unknot") return circle(n ? n : 100);
  if (name == "hopf") return hopf_link(n ? n : 100, 0.0);
  if (name == "hopf-loose") return hopf_link(n ? n : 100, 0.1);
  if (name == "borromean") return borromean_rings(n ? n : 130);
  throw std::invalid_argument(
      "builtin:" + spec +
      ": unknown curve (expected trefoil, figure-eight, circle, unknot, hopf, hopf-loose, "
      "borromean, torus:P,Q, lissajous:NX,NY,NZ[,PX,PY,PZ], chain:RINGS or necklace:RINGS)");
}

}  // namespace taut::catalog
