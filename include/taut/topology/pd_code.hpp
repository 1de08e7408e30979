#pragma once
// PD codes: reading the three spellings users have, checking them, turning them into diagrams.
//
//   pd:[[1,5,2,4],[3,1,4,6],[5,3,6,2]]       inline (JSON-style), KnotTheory convention
//   PD[X[1, 4, 2, 5], X[3, 6, 4, 1], ...]    KnotTheory / Knot Atlas (also "Loop[1]")
//   0 8 1 7 1                                one crossing per line: four labels and optionally
//                                            the handedness (+1/-1), as Knoodle writes them
//
// X[i, j, k, l] lists the four edge labels counter-clockwise, starting from the incoming under-
// strand (so k is the outgoing under-strand). The over strand's direction comes from the
// handedness when it is given, otherwise from the labels (KnotTheory: the over strand runs from
// l to j when j = l + 1 or l > j + 1) and is then propagated along the strands.
//
// A code is accepted when every label occurs exactly twice, the orientations agree, and the
// 4-valent graph with the counter-clockwise orders is planar (V - E + F = 2 per connected piece).

#include <array>
#include <optional>
#include <string>
#include <vector>

#include "taut/topology/diagram.hpp"

namespace taut::topology {

struct PdCrossing {
  std::array<long, 4> labels{};
  std::optional<int> handedness;  ///< +1 or -1 when the code states it
  int line = 0;                   ///< line of the source text (1-based), for messages
};

struct PdCode {
  std::vector<PdCrossing> crossings;
  int loops = 0;  ///< components without crossings ("Loop[1]")
};

/// Recognises the spelling and parses; `source` names the input in errors. Throws
/// io::ParseError "SOURCE:LINE: what was expected".
PdCode parse_pd_code(const std::string& text, const std::string& source);

/// Checks the code (labels, orientation, planarity) and builds the oriented diagram. Throws
/// io::ParseError naming the crossing at fault.
Diagram diagram_from_pd(const PdCode& code, const std::string& source);

/// True when `text` looks like a PD code in one of the spellings above (used to tell PD files
/// from curve files).
bool looks_like_pd_code(const std::string& text);

}  // namespace taut::topology
