#pragma once
// Finite element matrices of a P2 curve (Walker §4.4): m(u, v) = ∫ u·v ds, the stiffness
// ∫ ∂s u · ∂s v ds and the tangential stiffness ∫ (τ·∂s u)(τ·∂s v) ds of the bending form (66).
// Vector unknowns are laid out node by node: entry 3 i + c is component c of node i.

#include <Eigen/Sparse>
#include <vector>

#include "taut/fem/p2_curve.hpp"

namespace taut::fem {

using SparseMatrix = Eigen::SparseMatrix<double>;
/// Matrix entries in assembly order (what TripletAssembler and setFromTriplets take).
using Triplets = std::vector<Eigen::Triplet<double>>;

/// n x n scalar mass matrix ∫ φ_i φ_j ds.
SparseMatrix scalar_mass(const P2Curve& curve);
/// n x n scalar stiffness matrix ∫ ∂s φ_i ∂s φ_j ds.
SparseMatrix scalar_stiffness(const P2Curve& curve);
/// 3n x 3n matrix ∫ (τ·∂s U)(τ·∂s W) ds over vector basis functions.
SparseMatrix tangential_stiffness(const P2Curve& curve);
/// The element contributions of scalar_stiffness and tangential_stiffness, in assembly order.
Triplets scalar_stiffness_triplets(const P2Curve& curve);
Triplets tangential_stiffness_triplets(const P2Curve& curve);
/// 3n x 3n matrix I_3 ⊗ A for an n x n scalar matrix A.
SparseMatrix vector_form(const SparseMatrix& scalar);

/// setFromTriplets that remembers the pattern. Every iteration of a run assembles the same
/// sequence of (row, column) pairs; a call with the sequence of the last one writes the values
/// into that matrix's places, summing repeated entries in the same order as setFromTriplets (the
/// same matrix bit for bit, without the sort). Any other sequence is assembled afresh.
class TripletAssembler {
 public:
  const SparseMatrix& assemble(int rows, int cols, const Triplets& triplets);
  /// Whether the last call assembled a new pattern (the matrix's entries may have moved).
  bool rebuilt() const { return rebuilt_; }

 private:
  bool same_sequence(int rows, int cols, const std::vector<Eigen::Triplet<double>>& triplets) const;
  std::vector<int> keys_;    // row and column of each triplet of the last sequence
  std::vector<int> slot_;    // where each triplet's value goes in matrix_'s values
  std::vector<char> first_;  // whether it is the first triplet there (assigned, not added)
  SparseMatrix matrix_;
  bool rebuilt_ = false;
};

/// The vector ∫ τ · ∂s W ds over vector basis functions W (the right side of (65)).
Eigen::VectorXd tangent_load(const P2Curve& curve);

/// ∫ φ_i ds for each node: the weights of a nodal function integrated along the curve.
Eigen::VectorXd node_weights(const P2Curve& curve);

/// Index of node i among the curvature unknowns (the nodes that are not ends of an open curve),
/// or -1 for an end node, where the curvature is zero (64).
inline int curvature_index(const P2Curve& curve, int i) {
  if (curve.closed) return i;
  return curve.is_boundary_node(i) ? -1 : i - 1;
}
inline int curvature_node_count(const P2Curve& curve) {
  return curve.closed ? curve.node_count() : curve.node_count() - 2;
}

}  // namespace taut::fem
