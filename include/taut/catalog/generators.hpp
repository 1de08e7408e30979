#pragma once
// Parametric families of start curves: torus knots and links, Lissajous knots.

#include <array>

#include "taut/geom/link.hpp"

namespace taut::catalog {

/// The torus knot or link T(p, q) on the torus of radii 2 (core) and 1 (tube): the curves
/// q' phi - p' theta = 2 pi k / d (d = gcd(p, q), p' = p/d, q' = q/d, k = 0 .. d-1), winding p'
/// times around the core axis and q' times around the tube; d components of `vertices` vertices
/// each. T(2,3) is the trefoil, T(2,4) the (2,4) torus link 4^2_1. Throws std::invalid_argument
/// unless p, q >= 1, the curve is knotted or linked (p, q >= 2) and vertices >= 3.
geom::Link torus_link(int p, int q, int vertices_per_component);

/// The Lissajous knot (cos(n_x t + phi_x), cos(n_y t + phi_y), cos(n_z t + phi_z)), t in [0, 2pi).
/// The frequencies must be pairwise coprime and the phases generic, else the curve meets itself
/// (the knot reader then refuses it).
geom::Link lissajous_knot(const std::array<int, 3>& frequencies,
                          const std::array<double, 3>& phases, int vertices);

/// A chain of `rings` round unit rings (`vertices` each): ring k centred 1.5 k along x, in the
/// plane of x and y (k even) or x and z (k odd), so each passes through its neighbours' disks
/// once (linking number +-1) and misses the others. Throws std::invalid_argument unless rings >= 2
/// and vertices >= 3.
geom::Link ring_chain(int rings, int vertices);

/// A closed chain (necklace) of `rings` >= 5 unit rings (fewer do not fit round the circle): centred on a circle with 1.5 between
/// neighbours, each ring's plane holding that circle's tangent and turned about it by m pi / rings
/// from its predecessor's (m the odd number nearest rings / 2, so the last ring is turned from the
/// first by the same angle): every ring linked once with each neighbour, the last with the first.
geom::Link ring_necklace(int rings, int vertices);

}  // namespace taut::catalog
