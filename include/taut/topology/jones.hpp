#pragma once
// The Jones polynomial from the Kauffman bracket, independently of HOMFLY-PT: where libhomfly
// exceeds its limits (large diagrams of hard unknots, say) the Jones polynomial is still known.
//
// <X[i,j,k,l]> = A <P[i,j] P[k,l]> + A^-1 <P[i,l] P[j,k]> (KnotTheory's convention), a closed
// loop is d = -A^2 - A^-2, and V(t) = (-A^3)^-w <K> at A = t^(-1/4), w the writhe. The crossings
// are added one at a time (the narrowest of a few greedy sweeps: each next crossing the one with
// most edges already open), and the bracket of
// the part added so far is kept as a polynomial per way of pairing its open edges (a planar
// tangle's Temperley-Lieb basis): the cost grows with the number of open edges, not with 2^n.

#include <cstddef>
#include <optional>
#include <string>

#include "taut/topology/diagram.hpp"
#include "taut/topology/polynomial.hpp"

namespace taut::topology {

/// The Jones polynomial in doubled exponents of t (as jones_from_homfly), or nothing (the reason
/// in `error`) when the pairings kept at once would exceed `max_states`.
std::optional<Laurent> jones_polynomial(const Diagram& d, std::size_t max_states = 200'000,
                                        std::string* error = nullptr);

}  // namespace taut::topology
