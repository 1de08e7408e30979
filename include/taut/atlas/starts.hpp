#pragma once
// The curve an atlas row tightens for its input (the atlas's strategy for starts, in the library
// so that the CLI, MPI ranks and Python make the same ones).

#include "taut/geom/link.hpp"

namespace taut::atlas {

/// A component with fewer vertices is a stick polygon (a minimal stick knot).
constexpr int kStickVertices = 20;

/// The input itself, or, when a component is a stick polygon, a start redrawn from its own
/// diagram: a minimal stick knot nearly touches itself (Rop_p in the thousands), its diagram
/// drawn with 6 vertices per crossing is the same type with Rop_p in the hundreds (coarse
/// polygons tighten fastest: 10_100 converged in 15 s at 72 vertices, Rop_p 148 after 30 s at
/// 96); where the redraw fails, its corners rounded (geom::round_corners keeps the type too). The
/// tightening pipeline then relaxes it where it is rough. Throws std::invalid_argument when the
/// polygon meets itself.
geom::Link atlas_start(const geom::Link& input);

}  // namespace taut::atlas
