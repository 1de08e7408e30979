#pragma once
// A link: one or more polygonal components, each open or closed. Data only.

#include <Eigen/Core>
#include <Eigen/Geometry>
#include <string>
#include <vector>

namespace taut::geom {

using Vec3 = Eigen::Vector3d;
/// Vertices of one component, one row per vertex.
using Vertices = Eigen::Matrix<double, Eigen::Dynamic, 3, Eigen::RowMajor>;

/// RGBA colour as stored in VECT files.
struct Color {
  double r = 0, g = 0, b = 0, a = 1;
  bool operator==(const Color&) const = default;
};

struct Component {
  Vertices vertices;
  bool closed = true;
  /// Colours as read: empty, one for the component, or one per vertex.
  std::vector<Color> colors;

  int vertex_count() const { return static_cast<int>(vertices.rows()); }
  /// Closed: one edge per vertex; open: one fewer.
  int edge_count() const;
  Vec3 vertex(int i) const { return vertices.row(i).transpose(); }
  /// Edge e runs from vertex e to vertex e + 1 (wrapping on closed components).
  int edge_end(int e) const;
};

struct Link {
  std::vector<Component> components;
  /// ridgerunner "# Constraint ..." comment lines, kept verbatim so they can be written back.
  std::vector<std::string> constraint_lines;
  /// What a reader passed over without refusing the file ("FILE:LINE: ..."), for the caller to
  /// show as warnings: e.g. VECT colour lists of a length Geomview does not define.
  std::vector<std::string> reading_notes;

  int component_count() const { return static_cast<int>(components.size()); }
  int vertex_count() const;
  int edge_count() const;
  double length() const;
};

/// Length of one component (sum of its edge lengths).
double component_length(const Component& c);

/// The range of sizes taut computes with: coordinates at most kLargestCoordinate, edges at least
/// kSmallestEdge long (beyond, squared distances and the isotopy check's cubics leave double's
/// range). Ropelength is scale-free, so a curve outside is refused with that advice.
constexpr double kLargestCoordinate = 1e30;
constexpr double kSmallestEdge = 1e-30;

/// Throws std::invalid_argument naming the component and vertex at fault when a component has
/// too few vertices (closed < 3, open < 2), a non-finite coordinate, a zero-length edge or a size outside that range.
void validate_link(const Link& link);

/// A closed polygon with n vertices on the circle of the given radius in the xy-plane.
Component regular_polygon(int n, double radius = 1.0);

}  // namespace taut::geom
