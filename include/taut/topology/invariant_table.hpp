#pragma once
// The table of invariants that identification looks curves up in. It is taut's own output:
// `taut identify-table` computes it from the named PD codes of the Knot Atlas (shared data),
// checks every entry's Jones polynomial against the Atlas and every KnotInfo PD code against
// it, and writes data/invariants.tsv, which is compiled into the library.
//
// One row per type and orientation class: knots have one; a link with c components has 2^(c-1)
// (component 0 keeps its direction, the others are reversed by the bits of `orientation`).
// Invariants are those of the source diagram's chirality; the mirror is matched by
// identification.

#include <cstdint>
#include <string>
#include <vector>

#include "taut/topology/polynomial.hpp"

namespace taut::topology {

struct TableEntry {
  std::string name;   ///< Rolfsen for knots ("3_1"), Thistlethwaite for links ("L6a4")
  std::string alias;  ///< Rolfsen name of a link where known ("6^3_2"), else ""
  int components = 1;
  int crossings = 0;
  int orientation = 0;
  Laurent2 homfly;
  Laurent alexander;
  std::int64_t determinant = 0;
  std::vector<int> linking_numbers;

  /// The name users see: the alias when there is one.
  const std::string& display_name() const { return alias.empty() ? name : alias; }
};

struct InvariantTable {
  std::vector<TableEntry> entries;

  /// The table compiled into the library (data/invariants.tsv), parsed once.
  static const InvariantTable& builtin();

  /// Tab-separated text with a header line; parse(to_tsv()) == *this.
  std::string to_tsv() const;
  /// Throws io::ParseError naming the line at fault.
  static InvariantTable parse(const std::string& text, const std::string& source);
};

/// Rolfsen names of links where the correspondence is known (the Atlas' SOURCE note): L2a1 ->
/// 2^2_1, L4a1 -> 4^2_1, L5a1 -> 5^2_1, L6a4 -> 6^3_2; "" otherwise.
std::string rolfsen_link_name(const std::string& thistlethwaite);

}  // namespace taut::topology
