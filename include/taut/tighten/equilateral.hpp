#pragma once
// The equilateral penalty of Ashton et al. §4.3: CThi equals Thi_p for equilateral polygons
// (Thm. 2.6), so the tightener minimises Len + Eq with
//   Eq(V) = (w / 2) sum_components sum_i (l_i - lbar)^2 / lbar,   lbar = component length / edges,
// which is zero exactly when every component is equilateral and, like Len, scales linearly with
// the curve (so (Len + Eq) / thickness is scale-free).

#include <Eigen/Core>

#include "taut/geom/link.hpp"

namespace taut::tighten {

/// Eq(V) for weight w.
double equilateral_energy(const geom::Link& link, double weight);

/// Its gradient, flattened like tighten::flatten.
Eigen::VectorXd equilateral_gradient(const geom::Link& link, double weight);

}  // namespace taut::tighten
