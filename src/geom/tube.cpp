#include "taut/geom/tube.hpp"

#include <fmt/format.h>

#include <cmath>
#include <numbers>
#include <stdexcept>

namespace taut::geom {
namespace {

Vec3 any_normal(const Vec3& t) {
  const Vec3 helper = std::abs(t.x()) < 0.6 ? Vec3::UnitX() : Vec3::UnitY();
  return t.cross(helper).normalized();
}

// Rotates u, which is normal to a, to be normal to b (the rotation taking a to b).
Vec3 transport(const Vec3& u, const Vec3& a, const Vec3& b) {
  const Vec3 axis = a.cross(b);
  const double s = axis.norm(), c = a.dot(b);
  if (s < 1e-15) return c > 0 ? u : -u;
  const Vec3 k = axis / s;
  return u * c + k.cross(u) * s + k * k.dot(u) * (1 - c);
}

// Unit tangent at each vertex: the bisector of its edges (the edge at open ends).
std::vector<Vec3> vertex_tangents(const Component& c) {
  const int n = c.vertex_count();
  std::vector<Vec3> t(n);
  for (int i = 0; i < n; ++i) {
    Vec3 sum = Vec3::Zero();
    if (c.closed || i > 0) sum += (c.vertex(i) - c.vertex((i + n - 1) % n)).normalized();
    if (c.closed || i + 1 < n) sum += (c.vertex((i + 1) % n) - c.vertex(i)).normalized();
    t[i] = sum.norm() > 1e-12 ? sum.normalized() : (c.vertex((i + 1) % n) - c.vertex(i)).normalized();
  }
  return t;
}

void add_component(const Component& c, const TubeOptions& o, TriangleMesh& mesh) {
  const int n = c.vertex_count(), k = o.sides;
  const auto t = vertex_tangents(c);
  std::vector<Vec3> u(n);
  u[0] = any_normal(t[0]);
  for (int i = 1; i < n; ++i) u[i] = transport(u[i - 1], t[i - 1], t[i]).normalized();
  double holonomy = 0;
  if (c.closed) {
    // The frame carried once around does not come back to itself: turn it back gradually.
    const Vec3 back = transport(u[n - 1], t[n - 1], t[0]);
    holonomy = std::atan2(t[0].dot(back.cross(u[0])), back.dot(u[0]));
  }
  const int base = static_cast<int>(mesh.vertices.size());
  for (int i = 0; i < n; ++i) {
    const double twist = c.closed ? holonomy * i / n : 0;
    const Vec3 v = t[i].cross(u[i]);
    for (int j = 0; j < k; ++j) {
      const double a = 2 * std::numbers::pi * j / k + twist;
      mesh.vertices.push_back(c.vertex(i) + o.radius * (std::cos(a) * u[i] + std::sin(a) * v));
    }
  }
  auto ring = [&](int i, int j) { return base + (i % n) * k + (j % k); };
  const int segments = c.closed ? n : n - 1;
  for (int i = 0; i < segments; ++i)
    for (int j = 0; j < k; ++j) {
      // The ring runs counter-clockwise about the tangent (u -> v = t x u); for outward normals
      // a quad is walked against it: (i, j) -> (i, j+1) -> (i+1, j+1) -> (i+1, j).
      mesh.triangles.push_back({ring(i, j), ring(i, j + 1), ring(i + 1, j + 1)});
      mesh.triangles.push_back({ring(i, j), ring(i + 1, j + 1), ring(i + 1, j)});
    }
  if (!c.closed) {
    const int start = static_cast<int>(mesh.vertices.size());
    mesh.vertices.push_back(c.vertex(0));
    mesh.vertices.push_back(c.vertex(n - 1));
    for (int j = 0; j < k; ++j) {
      // Each cap walks its ring against the tube's triangles there.
      mesh.triangles.push_back({start, ring(0, j + 1), ring(0, j)});
      mesh.triangles.push_back({start + 1, ring(n - 1, j), ring(n - 1, j + 1)});
    }
  }
}

}  // namespace

void TubeOptions::validate() const {
  if (!(radius > 0) || !std::isfinite(radius)) throw std::invalid_argument("TubeOptions.radius must be > 0");
  if (sides < 3 || sides > 1024) throw std::invalid_argument("TubeOptions.sides must be in [3, 1024]");
}

std::string TubeOptions::to_string() const { return fmt::format("radius={} sides={}", radius, sides); }

TriangleMesh tube_mesh(const Link& link, const TubeOptions& options) {
  options.validate();
  validate_link(link);
  TriangleMesh mesh;
  for (const auto& c : link.components) add_component(c, options, mesh);
  return mesh;
}

double enclosed_volume(const TriangleMesh& mesh) {
  double six_v = 0;
  for (const auto& t : mesh.triangles)
    six_v += mesh.vertices[t[0]].dot(mesh.vertices[t[1]].cross(mesh.vertices[t[2]]));
  return six_v / 6;
}

}  // namespace taut::geom
