#include "taut/thickness/minrad.hpp"

#include <cmath>
#include <limits>

namespace taut::thickness {
namespace {

constexpr double kInf = std::numeric_limits<double>::infinity();

// With A = prev - v, B = next - v: tan(theta/2) = |A x B| / (|A||B| - A.B), which has no
// cancellation for small turning angles. MinRad+ = |B| (|A||B| - A.B) / (2 |A x B|).
struct Corner {
  Vec3 a, b, cross;
  double u, w, c, s;
  Corner(const Vec3& prev, const Vec3& v, const Vec3& next)
      : a(prev - v),
        b(next - v),
        cross(a.cross(b)),
        u(a.norm()),
        w(b.norm()),
        c(a.dot(b)),
        s(cross.norm()) {}
  // Returns +inf for a straight corner and 0 for a fold, where |A x B| vanishes.
  double degenerate_value() const { return c > 0 ? 0.0 : kInf; }
};

// Value and gradient of |B| (|A||B| - A.B) / (2 |A x B|) with respect to (A, B).
MinRadValue minrad_from_ab(const Corner& k, bool plus) {
  MinRadValue out;
  if (!(k.s > 0)) {
    out.value = k.degenerate_value();
    return out;
  }
  const double len = plus ? k.w : k.u;  // |B| for MinRad+, |A| for MinRad-
  const double num = k.u * k.w - k.c;
  out.value = len * num / (2 * k.s);
  const Vec3 ds_da = k.b.cross(k.cross) / k.s;
  const Vec3 ds_db = k.cross.cross(k.a) / k.s;
  const Vec3 dnum_da = k.w * k.a / k.u - k.b;
  const Vec3 dnum_db = k.u * k.b / k.w - k.a;
  const Vec3 dlen_da = plus ? Vec3::Zero() : Vec3(k.a / k.u);
  const Vec3 dlen_db = plus ? Vec3(k.b / k.w) : Vec3::Zero();
  const Vec3 ga = (dlen_da * num + len * dnum_da) / (2 * k.s) - out.value * ds_da / k.s;
  const Vec3 gb = (dlen_db * num + len * dnum_db) / (2 * k.s) - out.value * ds_db / k.s;
  out.gradient.segment<3>(0) = ga;
  out.gradient.segment<3>(3) = -ga - gb;
  out.gradient.segment<3>(6) = gb;
  return out;
}

}  // namespace

double turning_angle(const Vec3& prev, const Vec3& v, const Vec3& next) {
  const Vec3 t1 = v - prev;
  const Vec3 t2 = next - v;
  return std::atan2(t1.cross(t2).norm(), t1.dot(t2));
}

// The value alone is computed in extended precision: the thickness of a fine polygon is a
// minimum of these, and double rounding of the small cross product would dominate its error.
double minrad_value(const Vec3& prev, const Vec3& v, const Vec3& next, bool plus) {
  using L = long double;
  L a[3], b[3];
  for (int d = 0; d < 3; ++d) {
    a[d] = L(prev[d]) - L(v[d]);
    b[d] = L(next[d]) - L(v[d]);
  }
  const L cx = a[1] * b[2] - a[2] * b[1], cy = a[2] * b[0] - a[0] * b[2],
          cz = a[0] * b[1] - a[1] * b[0];
  const L u = std::sqrt(a[0] * a[0] + a[1] * a[1] + a[2] * a[2]);
  const L w = std::sqrt(b[0] * b[0] + b[1] * b[1] + b[2] * b[2]);
  const L c = a[0] * b[0] + a[1] * b[1] + a[2] * b[2];
  const L s = std::sqrt(cx * cx + cy * cy + cz * cz);
  if (!(s > 0)) return c > 0 ? 0.0 : kInf;
  return static_cast<double>((plus ? w : u) * (u * w - c) / (2 * s));
}

double minrad_plus(const Vec3& prev, const Vec3& v, const Vec3& next) {
  return minrad_value(prev, v, next, true);
}

double minrad_minus(const Vec3& prev, const Vec3& v, const Vec3& next) {
  return minrad_value(prev, v, next, false);
}

MinRadValue minrad_plus_with_gradient(const Vec3& prev, const Vec3& v, const Vec3& next) {
  return minrad_from_ab(Corner(prev, v, next), true);
}

MinRadValue minrad_minus_with_gradient(const Vec3& prev, const Vec3& v, const Vec3& next) {
  return minrad_from_ab(Corner(prev, v, next), false);
}

std::vector<std::vector<VertexMinRad>> vertex_minrads(const geom::Link& link) {
  std::vector<std::vector<VertexMinRad>> out;
  for (const auto& c : link.components) {
    const int n = c.vertex_count();
    std::vector<VertexMinRad> m(n, VertexMinRad{kInf, kInf});
    for (int i = 0; i < n; ++i) {
      if (!c.closed && (i == 0 || i == n - 1)) continue;
      const Vec3 prev = c.vertex((i + n - 1) % n);
      const Vec3 next = c.vertex((i + 1) % n);
      m[i].minus = minrad_minus(prev, c.vertex(i), next);
      m[i].plus = minrad_plus(prev, c.vertex(i), next);
    }
    out.push_back(std::move(m));
  }
  return out;
}

std::vector<std::vector<double>> turning_angles(const geom::Link& link) {
  std::vector<std::vector<double>> out;
  for (const auto& c : link.components) {
    const int n = c.vertex_count();
    std::vector<double> t(n, 0.0);
    for (int i = 0; i < n; ++i) {
      if (!c.closed && (i == 0 || i == n - 1)) continue;
      t[i] = turning_angle(c.vertex((i + n - 1) % n), c.vertex(i), c.vertex((i + 1) % n));
    }
    out.push_back(std::move(t));
  }
  return out;
}

geom::Vertices length_gradient(const geom::Component& c) {
  const int n = c.vertex_count();
  geom::Vertices g = geom::Vertices::Zero(n, 3);
  for (int e = 0; e < c.edge_count(); ++e) {
    const int j = c.edge_end(e);
    const Vec3 u = (c.vertex(j) - c.vertex(e)).normalized();
    g.row(e) -= u.transpose();
    g.row(j) += u.transpose();
  }
  return g;
}

}  // namespace taut::thickness
