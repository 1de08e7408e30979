#pragma once
// Built-in curves named on the command line as "builtin:NAME[:VERTICES]".

#include <string>
#include <vector>

#include "taut/geom/link.hpp"

namespace taut::catalog {

/// The parametric trefoil (sin t + 2 sin 2t, cos t - 2 cos 2t, -sin 3t), uniform in t.
geom::Link parametric_trefoil(int vertices);
/// The parametric figure-eight ((2 + cos 2t) cos 3t, (2 + cos 2t) sin 3t, sin 4t).
geom::Link parametric_figure_eight(int vertices);
/// A regular polygon of unit circumradius.
geom::Link circle(int vertices);

/// The Hopf link of two regular N-gons inscribed in unit circles, each circle through the other's
/// centre (the tight configuration, Rop -> 8 pi); looseness > 0 enlarges both circles by that
/// fraction about their centres, which stay 1 apart ("hopf-loose" is 10%).
geom::Link hopf_link(int vertices_per_component, double looseness);

/// The Borromean rings as three mutually orthogonal ellipses with semi-axes 2 and 1: ellipse k
/// lies in the plane of coordinate axes k and k + 1, its major axis along axis k (N vertices
/// each; the default 130 is about 6 per unit ropelength).
geom::Link borromean_rings(int vertices_per_component);

/// Names accepted by builtin_curve().
std::vector<std::string> builtin_names();
/// "trefoil", "trefoil:300", "figure-eight", "circle:64", "hopf:100", "borromean:130" (N per component), ... Throws std::invalid_argument.
geom::Link builtin_curve(const std::string& spec);

}  // namespace taut::catalog
