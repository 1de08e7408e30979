#pragma once
// A triangle mesh of an implicit surface, for pictures (the report's 3D view): marching
// tetrahedra on a regular grid over a box, with the vertices on the grid edges where the
// surface's value changes sign (linear interpolation). Triangles are oriented with their normals
// toward increasing value (outward for the built-in surfaces).

#include "taut/geom/tube.hpp"
#include "taut/surface/surface.hpp"

namespace taut::surface {

struct Box {
  Vec3 lo = Vec3::Constant(-1), hi = Vec3::Constant(1);
};

struct TriangulateOptions {
  int cells = 48;  ///< grid cells along the longest side of the box
  /// Grow the box (by a quarter on each side, at most this many times) while the surface
  /// crosses its boundary, so that a box around part of the surface finds all of it.
  int max_growth = 4;
  void validate() const;
};

geom::TriangleMesh triangulate(const Surface& surface, Box box,
                               const TriangulateOptions& options = {});

}  // namespace taut::surface
