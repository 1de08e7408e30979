#pragma once
// Polygonal thickness Thi_p (Ashton et al. Def. 2.3), constraint thickness CThi(tau, l)
// (Def. 2.5) with its strut and kink sets (Defs. 2.9, 2.10), and polygonal ropelength.

#include <optional>
#include <string>
#include <vector>

#include "taut/geom/link.hpp"
#include "taut/thickness/critical_pairs.hpp"

namespace taut::thickness {

struct ThicknessOptions {
  /// Stiffness tau >= 1 of CThi(tau, l): curvature radius >= tau x tube radius.
  double tau = 1.0;
  /// Edge length l of the VB set (Def. 2.4), in the units of the curve. 0 (the default) takes
  /// theta from the largest turning angle instead, so that VB holds every doubly-critical pair
  /// whether or not the polygon is equilateral (the first half of Lemma 2.7).
  double ell = 0.0;
  /// Relative tolerance of the strut and kink sets: with t = min(Thi_p, min MinRad / tau), a
  /// doubly-critical chord in VB is a strut when d/2 <= t (1 + tol), a vertex side a kink when
  /// MinRad^{+-}/tau <= t (1 + tol). (t = CThi whenever Cor. 2.8 holds, as for the atlas.)
  double tolerance = 1e-4;
  /// If >= 0, the kinks' tolerance instead of `tolerance` (negative: the same). MinRad is stiff
  /// on finely sampled curves (its gradient grows like 1 / edge^2), so a vertex whose MinRad is a
  /// few per cent above t becomes the thickness after a tiny move: a wider kink set keeps such
  /// vertices in the constraints of a step.
  double kink_tolerance = -1.0;
  /// If > 0, t in the rule above is this fixed radius instead of the thickness: the struts and
  /// kinks that are near a wanted thickness rather than the current one (error correction).
  double contact_radius = 0.0;
  /// Compute CThi and the strut and kink sets (off: only Thi_p, Rop_p and their ingredients).
  bool contact_sets = true;
  /// Compute the minimum of the global radius of curvature (rho_g_min).
  bool rho_g = true;
  /// Also compute rho_G at every vertex (quadratic for finely sampled round curves).
  bool rho_g_per_vertex = false;

  /// Throws std::invalid_argument naming the bad field.
  void validate() const;
  std::string to_string() const;
};

struct Kink {
  int component = 0, vertex = 0;
  int side = 1;  ///< +1 for MinRad+, -1 for MinRad-
  double minrad = 0;
};

struct SelfIntersection {
  int comp_a = 0, edge_a = 0, comp_b = 0, edge_b = 0;
  Vec3 point = Vec3::Zero();
};

struct ThicknessReport {
  double length = 0;
  double longest_edge = 0, shortest_edge = 0;
  double minrad_min = 0;
  int minrad_component = 0, minrad_vertex = 0;
  /// Half the shortest doubly-critical chord (+inf when there is none).
  double strut_min_half = 0;
  std::optional<CriticalPair> shortest_chord;
  /// Thi_p = min(minrad_min, strut_min_half); 0 for a self-intersecting polygon.
  double thickness = 0;
  /// length / thickness (+inf when the thickness is 0).
  double ropelength = 0;
  /// CThi(tau, l) in the units of the curve, the VB gap used and its tau, l (0: from turning).
  double constraint_thickness = 0;
  int vb_gap = 0;
  double tau = 1, ell = 0;
  std::vector<CriticalPair> struts;
  std::vector<Kink> kinks;
  /// Global radius of curvature per component per vertex (empty unless rho_g_per_vertex), and its
  /// minimum (+inf unless rho_g).
  std::vector<std::vector<double>> rho_g;
  double rho_g_min = 0;
  std::optional<SelfIntersection> self_intersection;
};

/// min(Thi_p, min MinRad / tau): the thickness at stiffness tau, which sets the stiff ropelength
/// (0 for a self-intersecting polygon, whose Thi_p is 0).
double stiff_thickness(const ThicknessReport& r, double tau);

/// Measures a link. Throws std::invalid_argument for an invalid link (see geom::validate_link).
ThicknessReport measure_thickness(const geom::Link& link, const ThicknessOptions& options = {});

/// Number of edges a pair must be apart to lie in VB(tau, l) at tube radius r:
/// ceil(pi / theta) with theta = 2 atan(l / (2 tau r)), at least 2.
int vb_gap(double tau, double ell, double radius);

/// ceil(pi / largest turning angle), at least 2: every arc turning by pi has that many vertices.
int vb_gap_from_turning(const geom::Link& link);

/// Gradient of d(p,q)/2 for a chord (Prop. 3.3) as 4 x 3 rows for v_a, v_{a+1}, v_b, v_{b+1}.
Eigen::Matrix<double, 4, 3> strut_gradient(const CriticalPair& pair);

}  // namespace taut::thickness
