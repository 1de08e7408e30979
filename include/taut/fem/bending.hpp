#pragma once
// Bending energy J_b = ½ ∫ |κ|² ds (Walker (38)) in the mixed form: the curvature vector κ is a
// P2 function defined weakly by m(κ, W) = m(τ, ∂s W) for all W vanishing at free ends (63)-(65),
// so κ = 0 at the ends of an open curve. Its shape sensitivity is (42):
//   δJ_b(V) = ∫ ∂s κ · ∂s V − (3/2) ∫ (τ·∂s κ)(τ·∂s V)   (end terms vanish with κ = 0 there).

#include "taut/fem/assembly.hpp"

namespace taut::fem {

/// The discrete curvature vector κ_h at every node (3n entries; zero at free ends).
Eigen::VectorXd weak_curvature(const P2Curve& curve);
/// The same with the curve's scalar mass matrix already assembled.
Eigen::VectorXd weak_curvature(const P2Curve& curve, const SparseMatrix& scalar_mass);

/// ½ m(κ_h, κ_h) with κ_h = weak_curvature(curve).
double bending_energy(const P2Curve& curve);
double bending_energy(const P2Curve& curve, const Eigen::VectorXd& kappa);
/// ½ m(κ, κ) with the curve's scalar mass matrix.
double bending_energy(const SparseMatrix& scalar_mass, const Eigen::VectorXd& kappa);

/// The exact gradient (3n entries) of the discrete J_b = ½ m(κ_h, κ_h) with κ_h the weak
/// curvature: ∂J_b/∂x_b = Σ_q w_q φ_b'(ξ_q) [(I − ττᵀ) ∂ξκ_h / |x'| − ½ |κ_h|² τ] (differentiate
/// m(κ_h, W) = m(τ, ∂s W) and m). It agrees with (42) as the mesh is refined but not node by
/// node: near an equilibrium the difference is as large as the force itself.
Eigen::VectorXd bending_gradient(const P2Curve& curve, const Eigen::VectorXd& kappa);

/// The 3n x 3n matrix D with (D κ)·Y = ∫ ∂s κ·∂s Y − (3/2) ∫ (τ·∂s κ)(τ·∂s Y), so that the
/// sensitivity (42) of J_b in direction Y is Y·(D κ).
SparseMatrix bending_operator(const P2Curve& curve);

/// bending_operator for the iterations of one run: the assembly of its two parts and where they
/// combine are kept while the mesh's pattern stays (the same matrix bit for bit).
class BendingOperatorAssembler {
 public:
  const SparseMatrix& assemble(const P2Curve& curve);

 private:
  TripletAssembler stiffness_, tangential_;
  SparseMatrix operator_;
  std::vector<int> stiffness_slot_;  // for each entry of D, its scalar stiffness entry (or -1)
};

}  // namespace taut::fem
