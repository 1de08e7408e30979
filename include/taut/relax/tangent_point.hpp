#pragma once
// The tangent-point energy of a polygon (Yu, Schumacher, Crane, "Repulsive Curves", ACM TOG
// 40(2), 2021, §4): the first piece of `taut relax` (issue 31).
//
//   E = sum over edges I and edges J sharing no vertex with I of
//         l_I l_J / 4 * sum_{i in I, j in J} k(x_i, x_j, T_I),
//   k(x, y, T) = |T x (x - y)|^alpha / |x - y|^beta,
//
// with T_I the unit tangent and l_I the length of edge I. E grows without bound as strands
// approach (it samples edge ends: edges crossing inside are not seen, so callers check the
// clearance), scales as lambda^(2 + alpha - beta) and is invariant under rigid motions; its fractional Sobolev order is s = (beta - 1) / alpha. The sum is over ordered pairs
// (T_I makes it asymmetric), dense: O(E^2).

#include <Eigen/Core>
#include <string>

#include "taut/geom/link.hpp"

namespace taut::relax {

struct TangentPointOptions {
  /// The exponents (alpha, beta): (2, 4.5) by default (s = 1.75), as in the paper's examples.
  double alpha = 2.0;
  double beta = 4.5;
  /// Throws std::invalid_argument naming the bad field (alpha > 0, beta > alpha + 1 so that the
  /// energy repels: beta - alpha > 1).
  void validate() const;
  std::string to_string() const;
};

/// The energy; +inf where vertices of two non-adjacent edges coincide.
double tangent_point_energy(const geom::Link& link, const TangentPointOptions& options = {});

/// The energy and its exact gradient with respect to the vertices, stacked component after
/// component as (x0, y0, z0, x1, ...).
double tangent_point_energy(const geom::Link& link, Eigen::VectorXd& gradient,
                            const TangentPointOptions& options = {});

}  // namespace taut::relax
