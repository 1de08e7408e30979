#pragma once
// Building the invariant table from the reference data (`taut identify-table`): the named PD
// codes of the Knot Atlas are the source; their Jones polynomials, the KnotInfo PD codes and the
// curves of known type (minimal stick knots, the CC0 tight knots) are checks.

#include <string>
#include <vector>

#include "taut/topology/invariant_table.hpp"

namespace taut::topology {

struct TableBuildReport {
  int knots = 0;
  int links = 0;
  int rows = 0;
  int jones_checked = 0;      ///< Atlas Jones polynomials reproduced
  int knotinfo_checked = 0;   ///< KnotInfo PD codes that match their Atlas type
  int curves_checked = 0;     ///< known-type curves identified as their type
  std::vector<std::string> problems;  ///< checks that failed (empty on success)
};

/// `data_dir` is shared/data. Throws io::ParseError when a source file is missing or malformed;
/// failed checks go to report.problems.
InvariantTable build_invariant_table(const std::string& data_dir, TableBuildReport& report);

/// A named PD code of the Atlas files: "PD[Knot[3,1]]= PD[X[...], ...]" or
/// "PD[Link[6,Alternating,4]]= ...".
struct NamedCode {
  std::string name;  ///< "3_1", "L6a4"
  std::string code;  ///< the right-hand side, KnotTheory syntax
  int crossings = 0;
};

/// Every named code of `kind` ("Knot" or "Link") in an Atlas file's text, in file order.
std::vector<NamedCode> named_pd_codes(const std::string& text, const std::string& kind);

/// A Mathematica Laurent polynomial in q as in the Atlas files ("-q^(-4) + 2/q^3 + Sqrt[q]"),
/// in doubled exponents. Throws std::invalid_argument.
Laurent parse_mathematica_polynomial(const std::string& text);

}  // namespace taut::topology
