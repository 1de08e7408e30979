#pragma once
// System (66) of Walker's SQP method, shared by the schedules of src/sqp/adsorb.cpp: its
// assembly at the current curve (split as base + β · beta_block, so that each trial step β only
// combines two matrices of one pattern) and its solution for a trial step with the sparse LU
// kept across iterations.

#include <Eigen/Core>
#include <Eigen/SparseCore>
#include <optional>
#include <vector>

#include "taut/fem/assembly.hpp"
#include "taut/fem/bending.hpp"
#include "taut/fem/p2_curve.hpp"
#include "taut/sqp/trial_lu.hpp"

namespace taut::sqp {

// The velocity prescribed at one node (the pulled far end of step (1)).
struct Dirichlet {
  int node = -1;
  fem::Vec3 velocity = fem::Vec3::Zero();
};

// System (66) at the current curve, split as base + β · beta_block. Unknowns: V (3n), κ at the
// curvature nodes (3 nk), p (N), and λ (N) when the surface rows are present.
struct Linearization {
  int n = 0, nk = 0, ne = 0;
  int fixed_node = -1;  // the node with a prescribed velocity (Dirichlet), or -1
  bool surface_rows = false;
  // The run's assemblers hold the matrices (valid until their next assembly): not copied.
  const fem::SparseMatrix* base = nullptr;
  const fem::SparseMatrix* beta_block = nullptr;
  Eigen::VectorXd rhs;
  int kappa_offset() const { return 3 * n; }
  int p_offset() const { return 3 * n + 3 * nk; }
  int lambda_offset() const { return p_offset() + ne; }
  int size() const { return lambda_offset() + (surface_rows ? ne : 0); }
};

// The explicit forcing of system (66) and the gradient the line search predicts with. (66)
// keeps the bending force D κ^{k+1} on the left (semi-implicit). With exact_bending_gradient
// the difference between the exact gradient of the discrete J_b and D κ^k joins the explicit
// forcing, so that the step at β → 0 descends the energy the line search evaluates; with (42)
// alone the two disagree node by node and the search crawls at tiny steps near an equilibrium.
struct Forcing {
  Eigen::VectorXd explicit_part, gradient;
  const fem::SparseMatrix* bending_operator = nullptr;  // D of (66), held by the run's assembler
};

// The assemblers of (66)'s two matrices, kept across the iterations of a run (same pattern).
struct SystemAssembly {
  fem::TripletAssembler base, beta_block;
  fem::BendingOperatorAssembler bending;
  fem::Triplets base_triplets, beta_triplets;  // kept: on long curves a fresh buffer faults in its pages each time
};

// System (66) with the right side −F.explicit_part on the velocity rows.
Linearization linearize(const fem::P2Curve& curve, const Forcing& F, const fem::SparseMatrix& length_rows,
                        const Eigen::VectorXd& length_residual, const fem::SparseMatrix* surface_rows,
                        const Eigen::VectorXd* surface_residual, const Dirichlet& dirichlet, SystemAssembly& assembly);

// The solution of (66) for one trial step β, in two parts: the energy part (the right side of
// the velocity and curvature rows, constraint rows zero) and the correction part (constraint rows
// −B, −C only). Walker's step is V = V_e + V_c; a Newton step is V = V_e + V_c / β.
struct Solution {
  Eigen::VectorXd energy_velocity, correction_velocity;
  Eigen::VectorXd p, lambda;                        // multipliers of the energy part
  Eigen::VectorXd correction_p, correction_lambda;  // and of the correction part
};

// Solves (66) for one trial step with the sparse LU kept across iterations (the pattern of (66)
// is the mesh's, so the ordering and, while the pivots stay small, the pivot sequence are reused).
class TrialSolver {
 public:
  TrialSolver(const Linearization& L, TrialLU& lu) : L_(L), lu_(lu) { lu_.set_matrices(*L.base, *L.beta_block); }

  /// Factorizes (66) at β (counting it in `factorizations`) and solves for both parts; nullopt
  /// when the system is singular or the solution not finite.
  std::optional<Solution> solve(double beta, long& factorizations);

  /// The node with a prescribed velocity, or -1.
  int fixed_node() const { return L_.fixed_node; }

  /// The velocities K⁻¹ [f; 0] for forces f on the nodes (columns of `force`, 3n rows), with the
  /// last factorization; a node with a prescribed velocity does not move.
  Eigen::MatrixXd velocity_response(const Eigen::MatrixXd& force) const {
    Eigen::MatrixXd rhs = Eigen::MatrixXd::Zero(L_.size(), force.cols());
    rhs.topRows(3 * L_.n) = force;
    if (L_.fixed_node >= 0) rhs.middleRows(3 * L_.fixed_node, 3).setZero();
    return velocities(std::move(rhs));
  }

  /// The velocity of the correction part for other constraint residuals, with the last
  /// factorization (a second-order correction).
  Eigen::VectorXd correction(const Eigen::VectorXd& length_residual, const Eigen::VectorXd* surface_residual) const {
    Eigen::MatrixXd rhs = Eigen::MatrixXd::Zero(L_.size(), 1);
    rhs.col(0).segment(L_.p_offset(), L_.ne) = -length_residual;
    if (L_.surface_rows) rhs.col(0).segment(L_.lambda_offset(), L_.ne) = -*surface_residual;
    return velocities(std::move(rhs)).col(0);
  }

 private:
  // The velocity rows of the last factorization's solution.
  Eigen::MatrixXd velocities(Eigen::MatrixXd rhs) const {
    lu_.solve_in_place(rhs);
    rhs.conservativeResize(3 * L_.n, Eigen::NoChange);
    return rhs;
  }

  const Linearization& L_;
  TrialLU& lu_;  // kept across iterations: its analysis and pivot sequence are reused
};

}  // namespace taut::sqp
