#pragma once
// Vertex constraints of open (or closed) curves, Ashton et al. §4.8: a vertex fixed at a point,
// kept on a plane, or kept on a line. They are read from the curve's "# Constraint" lines (VECT):
//
//   # Constraint fixed X Y Z  COMP VERT [COUNT]
//   # Constraint plane NX NY NZ D  COMP VERT [COUNT]      (the plane n . x = d)
//   # Constraint line PX PY PZ DX DY DZ  COMP VERT [COUNT] (the line p + s d)
//
// COUNT consecutive vertices from VERT (default 1) of component COMP share the constraint. The
// tightener moves constrained vertices only within their sets: the gradient and the rigidity
// matrix rows of a constrained vertex are projected onto the directions it may move in (all, a
// plane, a line, none), so the step direction respects the constraints exactly; corrections and
// rescalings are followed by putting the vertices back on their sets.

#include <Eigen/Core>
#include <Eigen/SparseCore>
#include <string>
#include <vector>

#include "taut/geom/link.hpp"

namespace taut::tighten {

struct VertexConstraint {
  enum class Kind { fixed, plane, line };
  Kind kind = Kind::fixed;
  int component = 0, vertex = 0;
  geom::Vec3 point = geom::Vec3::Zero();  ///< fixed: the point; line: a point of the line
  geom::Vec3 axis = geom::Vec3::Zero();   ///< plane: unit normal; line: unit direction
  double offset = 0;                      ///< plane: n . x = offset
};

/// The constraints of link.constraint_lines. Throws std::invalid_argument naming the line and
/// what was expected (unknown kind, wrong count of numbers, a vertex that does not exist, a zero
/// normal or direction).
std::vector<VertexConstraint> parse_vertex_constraints(const geom::Link& link);

/// The constraint line for one constraint (the inverse of parsing).
std::string constraint_line(const VertexConstraint& c);

/// Replaces link.constraint_lines by one line per constraint.
void write_constraint_lines(const std::vector<VertexConstraint>& cons, geom::Link& link);

/// Projects each constrained vertex's 3-block of a flattened vector (tighten::flatten layout)
/// onto the directions the vertex may move in.
void project_motion(const std::vector<VertexConstraint>& cons, const geom::Link& link,
                    Eigen::VectorXd& flat);

/// The same projection applied to every column of A (rows are flattened coordinates).
Eigen::SparseMatrix<double> project_rows(const std::vector<VertexConstraint>& cons,
                                         const geom::Link& link,
                                         const Eigen::SparseMatrix<double>& A);

/// Puts every constrained vertex on its set (closest point). Returns the largest move.
double impose(const std::vector<VertexConstraint>& cons, geom::Link& link);

/// The constraints of a curve scaled by `factor` about the origin (points and plane offsets
/// scale; directions do not).
void scale_constraints(std::vector<VertexConstraint>& cons, double factor);

/// Scales a link about the origin together with its constraint lines (rewritten one line per
/// constrained vertex), so that scaled files stay consistent. Throws like
/// parse_vertex_constraints.
void scale_link(geom::Link& link, double factor);

}  // namespace taut::tighten
