#pragma once
// Reidemeister I and II moves that remove crossings, applied until none applies. Each move is
// read off the Gauss code: a crossing passed twice in a row is a kink (I); two crossings passed
// in a row over by one strand and in a row under by another, with opposite signs, bound a bigon
// (II). Nothing crosses the loop or the bigon's sides, so the move is an isotopy of the link.

#include "taut/topology/diagram.hpp"

namespace taut::topology {

struct SimplifyStats {
  int reidemeister_1 = 0;
  int reidemeister_2 = 0;
};

/// The simplified diagram; crossings are renumbered 0.. in their old order.
Diagram simplify(const Diagram& d, SimplifyStats* stats = nullptr);

}  // namespace taut::topology
