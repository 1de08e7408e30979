#pragma once
// Implicit surfaces Γ = {φ = 0} for the surface-attachment constraint (Walker (46)-(48)).
// Walker assumes φ is the signed distance to Γ. The sphere and torus have it in closed form. For
// a surface given by a level-set function F (F = 0 on Γ, ∇F ≠ 0 there) taut uses the first-order
// signed distance φ = F / |∇F| for the attraction of step (1): it vanishes exactly on Γ, |∇φ| = 1
// there, it agrees with the distance to second order, and it is smooth, unlike the true distance,
// which has kinks on the medial axis (inside the handles of the genus-2 surface a curve would sit
// on such a kink and stall). The attachment constraint of step (2), where the curve is near Γ,
// uses the true signed distance to the closest point, found by Newton's method (docs/adsorb.md).

#include <Eigen/Core>
#include <functional>
#include <memory>
#include <string>
#include <vector>

namespace taut::surface {

using Vec3 = Eigen::Vector3d;

/// φ and ∇φ at one point.
struct DistanceSample {
  double value = 0;
  Vec3 gradient = Vec3::Zero();
};

class Surface {
 public:
  virtual ~Surface() = default;
  /// A short description (the spec it was made from, when there is one).
  virtual std::string name() const = 0;
  /// The signed distance φ (negative on the side where the level-set function is negative), or
  /// for level-set surfaces its first-order version, and its gradient (the unit normal on Γ).
  virtual DistanceSample distance(const Vec3& x) const = 0;
  /// The closest point of Γ to x.
  virtual Vec3 project(const Vec3& x) const = 0;
  /// The signed distance to the closest point and its gradient (the unit normal there): what
  /// the attachment constraint C uses, so that its Newton corrections move nodes by their
  /// distance. The same as distance() for the sphere and torus.
  virtual DistanceSample signed_distance(const Vec3& x) const { return distance(x); }

  double value(const Vec3& x) const { return distance(x).value; }
  Vec3 gradient(const Vec3& x) const { return distance(x).gradient; }
};

class Sphere final : public Surface {
 public:
  Sphere(Vec3 center, double radius);
  std::string name() const override;
  DistanceSample distance(const Vec3& x) const override;
  Vec3 project(const Vec3& x) const override;

 private:
  Vec3 center_;
  double radius_;
};

/// The torus around the z-axis with major radius R and tube radius r.
class Torus final : public Surface {
 public:
  Torus(double major_radius, double minor_radius);
  std::string name() const override;
  DistanceSample distance(const Vec3& x) const override;
  Vec3 project(const Vec3& x) const override;

 private:
  double major_, minor_;
};

/// A surface F(x) = 0 given by a level-set function and its gradient. φ = F / |∇F| (its gradient
/// uses a central difference of ∇F for the Hessian); project() finds the closest point.
class LevelSetSurface final : public Surface {
 public:
  using Function = std::function<double(const Vec3&)>;
  using Gradient = std::function<Vec3(const Vec3&)>;
  LevelSetSurface(std::string name, Function f, Gradient gradient);
  std::string name() const override { return name_; }
  DistanceSample distance(const Vec3& x) const override;
  Vec3 project(const Vec3& x) const override;
  /// The distance to the closest point (distance() where that is not found).
  DistanceSample signed_distance(const Vec3& x) const override;
  double level_set(const Vec3& x) const { return f_(x); }

 private:
  bool newton_closest_point(const Vec3& x, Vec3& p, int iterations) const;
  /// The closest point, or false when the iteration did not settle.
  bool closest_point(const Vec3& x, Vec3& p) const;
  /// Moves p onto F = 0 along the gradient direction; false when no sign change is found.
  bool onto_surface(Vec3& p, double scale) const;
  std::string name_;
  Function f_;
  Gradient grad_;
};

/// Walker's surfaces: the rounded cube x⁸ + y⁸ + z⁸ = 0.8⁸ (77), the equipotential surface
/// Σ 1/|x − x_i| = 2.8 of four unit charges at (±1, ±1, 0) (79) and the genus-2 surface (81).
std::unique_ptr<Surface> rounded_cube();
std::unique_ptr<Surface> equipotential();
std::unique_ptr<Surface> genus2();

/// A surface from a spec: "sphere[:R[,cx,cy,cz]]", "torus[:R,r]", "rounded-cube",
/// "equipotential", "genus2", or "expr:F" with F an expression in x, y, z (muparser syntax:
/// ^ sqrt exp log sin cos tan abs ...; the surface is F = 0). Throws std::invalid_argument
/// naming what is wrong.
std::unique_ptr<Surface> make_surface(const std::string& spec);

/// The names make_surface accepts, for help texts.
std::vector<std::string> surface_kinds();

}  // namespace taut::surface
