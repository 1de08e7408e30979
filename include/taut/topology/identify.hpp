#pragma once
// What a curve or a diagram is: its invariants (Alexander, HOMFLY-PT, Jones, linking numbers,
// determinant) and the table types they match.
//
// A type is named only when exactly one table type matches; when the invariants do not tell
// several apart, all of them are candidates and the type is left unnamed. The table holds prime
// knots up to 10 crossings, prime links up to 11 and the unlinks of 2 and 3 components; a curve
// of another type gets no candidates, except that a knot whose HOMFLY-PT polynomial is the product
// of two or three table knots' is named by those factors ("3_1 # 3_1*", a star marking a mirrored
// chiral factor; several factorizations are candidates). `mirror` says whether the curve is
// the mirror image of the table's diagram (Knot Atlas chirality): null when the invariants do not
// decide it (amphichiral types, and types whose HOMFLY-PT does not see chirality).

#include <optional>
#include <string>
#include <vector>

#include "taut/geom/link.hpp"
#include "taut/topology/diagram.hpp"
#include "taut/topology/homfly.hpp"
#include "taut/topology/invariant_table.hpp"
#include "taut/topology/polynomial.hpp"
#include "taut/topology/projection.hpp"
#include "taut/topology/simplify.hpp"

namespace taut::topology {

struct IdentifyOptions {
  ProjectionOptions projection;
  /// View directions tried (seeds projection.seed, seed + 1, ...); the diagram with the fewest
  /// crossings after simplification is used. More directions give smaller diagrams, which
  /// separate more types (a type whose crossing number exceeds the diagram's is excluded).
  int directions = 6;
  /// While several candidates of different crossing numbers remain, further directions up to
  /// this many in all are tried for a smaller diagram that excludes some of them.
  int max_directions = 200;
  /// Where and how long the HOMFLY-PT polynomial may be computed; beyond the limits the
  /// identification uses the Alexander polynomial and the linking numbers only.
  HomflyLimits homfly;
  void validate() const;
  std::string to_string() const;
};

struct Candidate {
  std::string name;  ///< the display name: Rolfsen for knots and where known for links
  std::string table_name;  ///< the table's name (Thistlethwaite for links)
  int crossings = 0;       ///< crossing number of the type
  std::optional<bool> mirror;
};

struct Identification {
  int components = 0;
  int crossings = 0;            ///< of the simplified diagram the invariants were computed from
  int projected_crossings = 0;  ///< before simplification
  SimplifyStats moves;
  std::optional<std::string> type;
  std::vector<Candidate> candidates;
  std::optional<bool> mirror;
  Laurent alexander;
  std::int64_t determinant = 0;
  bool homfly_known = true;  ///< false when libhomfly exceeded its limits
  std::string homfly_error;
  Laurent2 homfly;           ///< zero when unknown
  Laurent jones;             ///< doubled exponents of t; zero when unknown
  /// From HOMFLY-PT, or where that exceeded its limits from the Kauffman bracket (jones.hpp).
  bool jones_known = true;
  std::string jones_error;  ///< why neither gave it
  std::vector<int> linking_numbers;
  std::string pd;  ///< PD code of the simplified diagram
  Diagram diagram;
};

/// Identifies a diagram (simplified first). Table types with more crossings than the simplified
/// diagram are excluded: the crossing number is at most the crossings of any diagram.
Identification identify(const Diagram& d, const IdentifyOptions& options = {},
                        const InvariantTable& table = InvariantTable::builtin());

/// Projects (see projection.hpp), simplifies and identifies. Throws std::invalid_argument for
/// intersecting strands.
Identification identify(const geom::Link& link, const IdentifyOptions& options = {},
                        const InvariantTable& table = InvariantTable::builtin());

/// True when two identifications of curves with the same components agree in every invariant
/// (HOMFLY-PT, Alexander, linking numbers): what an isotopy must keep.
bool same_type(const Identification& a, const Identification& b);

/// "3_1", "3_1 (mirror)", "one of 5_1, 10_132", "unknown".
std::string describe(const Identification& id);

}  // namespace taut::topology
