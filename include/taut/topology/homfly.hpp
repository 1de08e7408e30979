#pragma once
// The HOMFLY-PT polynomial of an oriented diagram, through Debian's libhomfly (R. J. Jenkins'
// program as a library), in the variables (v, z) of KnotInfo and LinkInfo:
//   v^-1 P(L+) - v P(L-) = z P(L0),   P(unknot) = 1.
// In this convention the Jones polynomial is V(t) = P(v = t, z = t^(1/2) - t^(-1/2)), the Conway
// polynomial is P(v = 1, z), and the mirror image has P(-1/v, z).

#include <cstddef>
#include <optional>
#include <string>

#include "taut/topology/diagram.hpp"
#include "taut/topology/polynomial.hpp"

namespace taut::topology {

/// Thread-safe (libhomfly keeps global state; calls are serialised). Unbounded in time and
/// memory: Jenkins' algorithm is exponential on some large diagrams.
Laurent2 homfly_polynomial(const Diagram& d);

/// Limits of homfly_polynomial_limited.
struct HomflyLimits {
  /// Diagrams with at most this many crossings are computed in this process (Jenkins' bound
  /// on the intermediate links, ceil(sqrt(n))!, keeps them cheap).
  int in_process_crossings = 60;
  /// Diagrams with more crossings are not attempted (identification then uses the Alexander and
  /// Jones polynomials).
  int max_crossings = 100000;
  /// Larger ones run in a child process with these limits and are abandoned beyond them.
  double cpu_seconds = 10;
  std::size_t memory_bytes = std::size_t{1} << 30;
  void validate() const;
  std::string to_string() const;
};

/// The HOMFLY-PT polynomial, or nothing (and the reason in `error`) when the computation
/// exceeded the limits. Large diagrams are computed in a forked child process, so a run-away
/// computation cannot take the caller down.
std::optional<Laurent2> homfly_polynomial_limited(const Diagram& d, const HomflyLimits& limits,
                                                  std::string* error = nullptr);

/// P(-1/v, z).
Laurent2 homfly_mirror(const Laurent2& p);

/// Jones polynomial from the HOMFLY-PT polynomial, in doubled exponents of t (divide by 2 when
/// printing: V.to_string("q", 2)).
Laurent jones_from_homfly(const Laurent2& p);

/// Conway polynomial P(1, z).
Laurent conway_from_homfly(const Laurent2& p);

}  // namespace taut::topology
