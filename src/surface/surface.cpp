#include "taut/surface/surface.hpp"

#include <Eigen/LU>
#include <muParser.h>

#include <algorithm>
#include <cmath>
#include <fmt/format.h>
#include <sstream>
#include <stdexcept>

namespace taut::surface {

Sphere::Sphere(Vec3 center, double radius) : center_(std::move(center)), radius_(radius) {
  if (!(radius > 0) || !std::isfinite(radius) || !center_.allFinite())
    throw std::invalid_argument("sphere: the radius must be positive and finite");
}

std::string Sphere::name() const {
  return fmt::format("sphere:{},{},{},{}", radius_, center_.x(), center_.y(), center_.z());
}

DistanceSample Sphere::distance(const Vec3& x) const {
  const Vec3 a = x - center_;
  const double r = a.norm();
  return {r - radius_, r > 0 ? Vec3(a / r) : Vec3(Vec3::UnitZ())};
}

Vec3 Sphere::project(const Vec3& x) const {
  const Vec3 a = x - center_;
  const double r = a.norm();
  return center_ + radius_ * (r > 0 ? Vec3(a / r) : Vec3(Vec3::UnitZ()));
}

Torus::Torus(double major_radius, double minor_radius) : major_(major_radius), minor_(minor_radius) {
  if (!(minor_radius > 0) || !(major_radius > minor_radius) || !std::isfinite(major_radius))
    throw std::invalid_argument("torus: need finite radii R > r > 0");
}

std::string Torus::name() const { return fmt::format("torus:{},{}", major_, minor_); }

namespace {
// The point of the core circle nearest to x and the unit vector from it toward x.
std::pair<Vec3, Vec3> torus_core(const Vec3& x, double major) {
  const double rho = std::hypot(x.x(), x.y());
  const Vec3 radial = rho > 0 ? Vec3(x.x() / rho, x.y() / rho, 0) : Vec3(Vec3::UnitX());
  const Vec3 core = major * radial;
  const Vec3 a = x - core;
  const double n = a.norm();
  return {core, n > 0 ? Vec3(a / n) : radial};
}
}  // namespace

DistanceSample Torus::distance(const Vec3& x) const {
  const auto [core, dir] = torus_core(x, major_);
  return {(x - core).norm() - minor_, dir};
}

Vec3 Torus::project(const Vec3& x) const {
  const auto [core, dir] = torus_core(x, major_);
  return core + minor_ * dir;
}

LevelSetSurface::LevelSetSurface(std::string name, Function f, Gradient gradient)
    : name_(std::move(name)), f_(std::move(f)), grad_(std::move(gradient)) {}

// The root of F along the ray from p in the direction that lowers |F| (along ±∇F): march out
// by doubling until F changes sign, then bisect. Robust where Newton steps are not (F = x⁸ far
// out, nearly vanishing gradients inside).
bool LevelSetSurface::onto_surface(Vec3& p, double scale) const {
  const double f0 = f_(p);
  if (f0 == 0) return true;
  const Vec3 g = grad_(p);
  const double gn = g.norm();
  if (!(gn > 0) || !std::isfinite(gn)) return false;
  const Vec3 dir = (f0 > 0 ? -1.0 : 1.0) * g / gn;
  double lo = 0, hi = std::clamp(std::abs(f0) / gn, 1e-9 * scale, scale);
  int grow = 0;
  while ((f_(p + hi * dir) > 0) == (f0 > 0)) {
    lo = hi;
    hi *= 2;
    if (++grow > 60 || hi > 1e3 * scale) return false;
  }
  for (int it = 0; it < 200 && hi - lo > 1e-15 * scale; ++it) {
    const double mid = 0.5 * (lo + hi);
    if ((f_(p + mid * dir) > 0) == (f0 > 0)) lo = mid; else hi = mid;
  }
  p += 0.5 * (lo + hi) * dir;
  return p.allFinite();
}

// Newton's method on the closest-point conditions p − x + λ ∇F(p) = 0, F(p) = 0, from p; the
// Hessian is a central difference of ∇F. False when it does not settle in `iterations` steps.
bool LevelSetSurface::newton_closest_point(const Vec3& x, Vec3& p, int iterations) const {
  const double scale = 1 + x.norm();
  Vec3 g = grad_(p);
  if (!(g.squaredNorm() > 0)) return false;
  double lambda = (x - p).dot(g) / g.squaredNorm();
  for (int it = 0; it < iterations; ++it) {
    g = grad_(p);
    Eigen::Vector4d residual;
    residual << p - x + lambda * g, f_(p);
    if (residual.norm() <= 1e-12 * scale) return p.allFinite();
    Eigen::Matrix3d hessian;
    const double h = 1e-5 * scale;
    for (int c = 0; c < 3; ++c) {
      Vec3 a = p, b = p;
      a[c] += h;
      b[c] -= h;
      hessian.col(c) = (grad_(a) - grad_(b)) / (2 * h);
    }
    Eigen::Matrix4d jac = Eigen::Matrix4d::Zero();
    jac.topLeftCorner<3, 3>() = Eigen::Matrix3d::Identity() + lambda * 0.5 * (hessian + hessian.transpose());
    jac.topRightCorner<3, 1>() = g;
    jac.bottomLeftCorner<1, 3>() = g.transpose();
    const Eigen::Vector4d step = jac.fullPivLu().solve(-residual);
    if (!step.allFinite()) return false;
    p += step.head<3>();
    lambda += step[3];
  }
  return false;
}

bool LevelSetSurface::closest_point(const Vec3& x, Vec3& p) const {
  // Very near Γ, Newton from the first-order foot point x − φ ∇φ converges in a few steps to
  // the closest point (farther out it may find another critical point of the distance).
  const Vec3 g0 = grad_(x);
  if (g0.squaredNorm() > 0) {
    const double first_order = std::abs(f_(x)) / g0.norm();
    p = x - (f_(x) / g0.squaredNorm()) * g0;
    if (first_order < 0.02 && newton_closest_point(x, p, 8) && (x - p).norm() <= 1.5 * first_order + 1e-12 * (1 + x.norm()))
      return true;
  }
  // Otherwise: onto Γ along the gradient, a few slides along the tangent plane toward the foot of
  // the perpendicular from x (halved until the distance drops), then Newton (the slides alone
  // zig-zag where Γ is sharply curved).
  p = x;
  const double scale = 1 + x.norm();
  if (!onto_surface(p, scale)) return false;
  for (int outer = 0; outer < 20; ++outer) {
    const Vec3 n = grad_(p).normalized();
    const Vec3 a = x - p;
    const Vec3 t = a - a.dot(n) * n;
    if (t.norm() <= 1e-9 * scale) return true;
    bool moved = false;
    for (double step = 1; step > 1e-4 && !moved; step *= 0.5) {
      Vec3 q = p + step * t;
      if (onto_surface(q, scale) && (x - q).norm() < a.norm()) {
        p = q;
        moved = true;
      }
    }
    if (!moved) break;
  }
  return newton_closest_point(x, p, 40);
}

DistanceSample LevelSetSurface::signed_distance(const Vec3& x) const {
  Vec3 p;
  if (closest_point(x, p)) {
    const Vec3 n = grad_(p).normalized();
    return {(x - p).dot(n), n};
  }
  return distance(x);
}

DistanceSample LevelSetSurface::distance(const Vec3& x) const {
  // φ = F / |∇F|, ∇φ = ∇F / |∇F| − F H ∇F / |∇F|³ with H a central difference of ∇F.
  const Vec3 g = grad_(x);
  const double gn = g.norm();
  if (!(gn > 0) || !std::isfinite(gn)) return {f_(x), Vec3::UnitZ()};
  const double f = f_(x);
  const double h = 1e-5 * (1 + x.norm());
  Eigen::Matrix3d hessian;
  for (int c = 0; c < 3; ++c) {
    Vec3 a = x, b = x;
    a[c] += h;
    b[c] -= h;
    hessian.col(c) = (grad_(a) - grad_(b)) / (2 * h);
  }
  const Eigen::Matrix3d sym = 0.5 * (hessian + hessian.transpose());
  return {f / gn, g / gn - (f / (gn * gn * gn)) * (sym * g)};
}

Vec3 LevelSetSurface::project(const Vec3& x) const {
  Vec3 p;
  if (closest_point(x, p)) return p;
  p = x;
  if (onto_surface(p, 1 + x.norm())) return p;
  const DistanceSample s = distance(x);
  return x - s.value * s.gradient;
}

std::unique_ptr<Surface> rounded_cube() {
  const double c = std::pow(0.8, 8);
  return std::make_unique<LevelSetSurface>(
      "rounded-cube",
      [c](const Vec3& x) {
        const Vec3 x2 = x.cwiseProduct(x), x4 = x2.cwiseProduct(x2);
        return x4.dot(x4) - c;
      },
      [](const Vec3& x) {
        const Vec3 x2 = x.cwiseProduct(x), x4 = x2.cwiseProduct(x2);
        return Vec3(8 * x4.cwiseProduct(x2).cwiseProduct(x));
      });
}

namespace {
const std::array<Vec3, 4>& charges() {
  static const std::array<Vec3, 4> q = {Vec3(1, 1, 0), Vec3(-1, 1, 0), Vec3(-1, -1, 0),
                                        Vec3(1, -1, 0)};
  return q;
}
}  // namespace

std::unique_ptr<Surface> equipotential() {
  return std::make_unique<LevelSetSurface>(
      "equipotential",
      [](const Vec3& x) {
        double s = 0;
        for (const Vec3& q : charges()) s += 1 / (x - q).norm();
        return 2.8 - s;
      },
      [](const Vec3& x) {
        Vec3 g = Vec3::Zero();
        for (const Vec3& q : charges()) {
          const Vec3 a = x - q;
          g += a / std::pow(a.norm(), 3);
        }
        return g;
      });
}

std::unique_ptr<Surface> genus2() {
  return std::make_unique<LevelSetSurface>(
      "genus2",
      [](const Vec3& p) {
        const double x = p.x(), y = p.y(), z = p.z(), u = 1 - z * z, r2 = x * x + y * y;
        return 2 * y * (y * y - 3 * x * x) * u + r2 * r2 - (9 * z * z - 1) * u - 0.2;
      },
      [](const Vec3& p) {
        const double x = p.x(), y = p.y(), z = p.z(), u = 1 - z * z, r2 = x * x + y * y;
        const double g1 = 2 * y * (y * y - 3 * x * x);
        return Vec3(-12 * x * y * u + 4 * x * r2, (6 * y * y - 6 * x * x) * u + 4 * y * r2,
                    -2 * z * g1 - (20 * z - 36 * z * z * z));
      });
}

namespace {

// muparser evaluates F(x, y, z); the parser keeps pointers to the variables, so both live
// together behind a shared pointer.
struct Expression {
  mu::Parser parser;
  double x = 0, y = 0, z = 0;
  double operator()(const Vec3& p) {
    x = p.x();
    y = p.y();
    z = p.z();
    return parser.Eval();
  }
};

std::unique_ptr<Surface> expression_surface(const std::string& text) {
  auto e = std::make_shared<Expression>();
  try {
    e->parser.DefineVar("x", &e->x);
    e->parser.DefineVar("y", &e->y);
    e->parser.DefineVar("z", &e->z);
    e->parser.SetExpr(text);
    (*e)(Vec3(0.1234, 0.2345, 0.3456));  // parses now, so errors surface here
  } catch (const mu::Parser::exception_type& ex) {
    throw std::invalid_argument(fmt::format("surface expression '{}': {}", text, ex.GetMsg()));
  }
  auto f = [e](const Vec3& p) { return (*e)(p); };
  auto g = [e](const Vec3& p) {
    Vec3 grad;
    for (int c = 0; c < 3; ++c) {
      const double h = 1e-6 * std::max(1.0, std::abs(p[c]));
      Vec3 a = p, b = p;
      a[c] += h;
      b[c] -= h;
      grad[c] = ((*e)(a) - (*e)(b)) / (2 * h);
    }
    return grad;
  };
  return std::make_unique<LevelSetSurface>("expr:" + text, f, g);
}

std::vector<double> parse_numbers(const std::string& spec, const std::string& text) {
  std::vector<double> out;
  std::stringstream ss(text);
  std::string item;
  while (std::getline(ss, item, ',')) {
    try {
      size_t used = 0;
      const double v = std::stod(item, &used);
      if (used != item.size() || !std::isfinite(v)) throw std::invalid_argument("");
      out.push_back(v);
    } catch (const std::exception&) {
      throw std::invalid_argument(fmt::format("surface '{}': '{}' is not a finite number", spec, item));
    }
  }
  return out;
}

}  // namespace

std::vector<std::string> surface_kinds() {
  return {"sphere[:R[,cx,cy,cz]]", "torus[:R,r]", "rounded-cube", "equipotential", "genus2",
          "expr:F(x,y,z)"};
}

std::unique_ptr<Surface> make_surface(const std::string& spec) {
  const auto colon = spec.find(':');
  const std::string kind = spec.substr(0, colon);
  const std::string rest = colon == std::string::npos ? "" : spec.substr(colon + 1);
  if (kind == "expr") {
    if (rest.empty()) throw std::invalid_argument("surface 'expr:': the expression is empty");
    return expression_surface(rest);
  }
  const std::vector<double> v = rest.empty() ? std::vector<double>{} : parse_numbers(spec, rest);
  if (kind == "sphere") {
    if (v.size() != 0 && v.size() != 1 && v.size() != 4)
      throw std::invalid_argument(fmt::format("surface '{}': expected sphere:R or sphere:R,cx,cy,cz", spec));
    const double r = v.empty() ? 1.0 : v[0];
    const Vec3 c = v.size() == 4 ? Vec3(v[1], v[2], v[3]) : Vec3::Zero();
    if (!(r > 0)) throw std::invalid_argument(fmt::format("surface '{}': the radius must be positive", spec));
    return std::make_unique<Sphere>(c, r);
  }
  if (kind == "torus") {
    if (v.size() != 0 && v.size() != 2)
      throw std::invalid_argument(fmt::format("surface '{}': expected torus:R,r", spec));
    const double big = v.empty() ? 2.0 : v[0], small = v.empty() ? 0.5 : v[1];
    if (!(small > 0) || !(big > small))
      throw std::invalid_argument(fmt::format("surface '{}': need R > r > 0", spec));
    return std::make_unique<Torus>(big, small);
  }
  if (!v.empty() || colon != std::string::npos)
    if (kind == "rounded-cube" || kind == "equipotential" || kind == "genus2")
      throw std::invalid_argument(fmt::format("surface '{}': '{}' takes no parameters", spec, kind));
  if (kind == "rounded-cube") return rounded_cube();
  if (kind == "equipotential") return equipotential();
  if (kind == "genus2") return genus2();
  throw std::invalid_argument(fmt::format("unknown surface '{}' (expected one of: sphere, torus, "
                                          "rounded-cube, equipotential, genus2, expr:...)", spec));
}

}  // namespace taut::surface
