#pragma once
// The Alexander polynomial of a diagram, exactly, from its Alexander (Fox/Wirtinger) matrix.
//
// Each crossing gives the relation of its arcs (over arc k, under arcs in i and out j):
// positive crossing (1 - t) x_k + t x_i - x_j, negative (t - 1) x_k + x_i - t x_j. Any first
// minor of the n x n matrix is the Alexander polynomial up to a unit +-t^m. It is computed by
// evaluating the minor at t = 1, 2, ..., n modulo several primes (Gaussian elimination in each
// prime field), interpolating, and recovering the integer coefficients by the Chinese remainder
// theorem; an extra prime checks the result, so the coefficients are exact.
//
// Normalisation: knots: Delta(t) = Delta(1/t) and Delta(1) = 1 (Conway's normalisation).
// Links: the unit is fixed so that the lowest power is t^0 and its coefficient is positive
// (for links the sign is a convention). A split diagram has Delta = 0.

#include "taut/topology/diagram.hpp"
#include "taut/topology/polynomial.hpp"

namespace taut::topology {

Laurent alexander_polynomial(const Diagram& d);

/// |Delta(-1)|; for knots the determinant of the knot.
std::int64_t knot_determinant(const Laurent& alexander);

}  // namespace taut::topology
