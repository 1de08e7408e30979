#pragma once
// A tube of given radius around each component of a link, as a closed triangle mesh (for
// rendering and 3D printing): a ring of `sides` points around every vertex, in the plane normal
// to the bisecting tangent, with rotation-minimising (parallel-transport) frames; on closed
// components the frame's holonomy is spread evenly along the loop so that the last ring meets the
// first; open components are capped with a fan at each end. Triangles are oriented with outward
// normals, every edge is shared by exactly two of them.

#include <array>
#include <string>
#include <vector>

#include "taut/geom/link.hpp"

namespace taut::geom {

struct TriangleMesh {
  std::vector<Vec3> vertices;
  std::vector<std::array<int, 3>> triangles;
};

struct TubeOptions {
  double radius = 0.5;
  int sides = 16;
  void validate() const;
  std::string to_string() const;
};

TriangleMesh tube_mesh(const Link& link, const TubeOptions& options = {});

/// Signed volume enclosed by a closed, consistently oriented mesh (positive for outward normals).
double enclosed_volume(const TriangleMesh& mesh);

}  // namespace taut::geom
