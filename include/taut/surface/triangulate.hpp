#pragma once
// A triangle mesh of an implicit surface, for pictures (the report's 3D view): marching
// tetrahedra on a regular grid over a box, with the vertices on the grid edges where the
// surface's value changes sign (linear interpolation). Triangles are oriented with their normals
// toward increasing value (outward for the built-in surfaces).

#include <vector>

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

/// The connected pieces of a mesh (triangles sharing vertices) that come within `distance` of one
/// of the points, with their vertices renumbered: a level set may have pieces far from where a
/// curve lies (Walker's genus-2 polynomial has unbounded sheets beyond |z| = 1).
geom::TriangleMesh pieces_near(const geom::TriangleMesh& mesh, const std::vector<Vec3>& points, double distance);

/// The smallest box around a mesh's vertices.
Box bounding_box(const geom::TriangleMesh& mesh);

}  // namespace taut::surface
