#pragma once
// Hard self-contact for thick P2 curves: the alternative to the proximity penalty that Walker
// proposes in §5.3.1 ("replace the penalization approach with an inequality constraint").
// A curve of thickness d has |x(s) − x(t)| ≥ 2d whenever the arc between s and t is at least πd
// long; element pairs that far apart along the curve must keep their closest points 2d apart.
// The SQP step (sqp/adsorb.cpp) keeps the linearized distances of the pairs listed here.

#include <vector>

#include "taut/fem/assembly.hpp"
#include "taut/fem/p2_curve.hpp"

namespace taut::fem {

/// The closest points of two elements e1 < e2: x(e1, xi1) and x(e2, xi2), `distance` apart,
/// `normal` the unit vector from the second point to the first.
struct ElementContact {
  int e1 = 0, e2 = 0;
  double xi1 = 0, xi2 = 0;
  double distance = 0;
  Vec3 normal = Vec3::Zero();
};

/// The closest points of elements e1 and e2 (parameters in [0, 1]²; a grid start, then projected
/// Newton steps on the squared distance).
ElementContact closest_points(const P2Curve& curve, int e1, int e2);

/// False when elements e1 and e2 are certainly at least `distance` apart (their control points'
/// boxes are): a test cheaper than closest_points.
bool may_come_within(const P2Curve& curve, int e1, int e2, double distance);

/// Every pair of elements at least `min_arc` apart along the curve (measured between their
/// nearest ends) whose closest points are nearer than `reach`.
std::vector<ElementContact> element_contacts(const P2Curve& curve, double reach, double min_arc);

/// For each contact, the listed contacts of the neighbouring element pairs (e1 ± 1, e2 ± 1):
/// along two strands side by side every pair is near and their rows nearly repeat.
std::vector<std::vector<int>> neighbouring_contacts(const P2Curve& curve, const std::vector<ElementContact>& contacts);

/// Row k: the derivative of contact k's distance with respect to the node coordinates (3n), at
/// the fixed parameters (the first-order change of the closest distance: the parameters are
/// stationary or at a bound).
Eigen::SparseMatrix<double, Eigen::RowMajor> contact_jacobian(const P2Curve& curve, const std::vector<ElementContact>& contacts);

}  // namespace taut::fem
