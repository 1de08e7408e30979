#include "saddle_system.hpp"

namespace taut::sqp {

using fem::P2Curve;
using fem::SparseMatrix;
using Eigen::VectorXd;

// System (66) with the right side −F.explicit_part on the velocity rows.
Linearization linearize(const P2Curve& curve, const Forcing& F, const SparseMatrix& length_rows,
                        const VectorXd& length_residual, const SparseMatrix* surface_rows,
                        const VectorXd* surface_residual, const Dirichlet& dirichlet, SystemAssembly& assembly) {
  Linearization L;
  L.n = curve.node_count();
  L.nk = fem::curvature_node_count(curve);
  L.ne = curve.element_count();
  L.surface_rows = surface_rows != nullptr;
  L.fixed_node = dirichlet.node;
  const int ok = L.kappa_offset(), op = L.p_offset(), ol = L.lambda_offset();
  auto fixed_row = [&](int row) { return dirichlet.node >= 0 && row / 3 == dirichlet.node && row < 3 * L.n; };

  const SparseMatrix mass = fem::scalar_mass(curve);
  const SparseMatrix stiff = fem::scalar_stiffness(curve);
  const SparseMatrix& bend = *F.bending_operator;
  fem::Triplets& t = assembly.base_triplets;
  fem::Triplets& tb = assembly.beta_triplets;
  t.clear();
  tb.clear();
  t.reserve(static_cast<size_t>(mass.nonZeros() * 6 + bend.nonZeros() + length_rows.nonZeros() * 4));
  for (int k = 0; k < mass.outerSize(); ++k)
    for (SparseMatrix::InnerIterator it(mass, k); it; ++it) {
      const int i = static_cast<int>(it.row()), j = static_cast<int>(it.col());
      const int ci = fem::curvature_index(curve, i), cj = fem::curvature_index(curve, j);
      for (int c = 0; c < 3; ++c) {
        if (!fixed_row(3 * i + c)) t.emplace_back(3 * i + c, 3 * j + c, it.value());  // a(V, Y)
        if (ci >= 0 && cj >= 0) t.emplace_back(ok + 3 * ci + c, ok + 3 * cj + c, it.value());  // m(κ, W)
      }
    }
  for (int k = 0; k < stiff.outerSize(); ++k)
    for (SparseMatrix::InnerIterator it(stiff, k); it; ++it) {
      const int ci = fem::curvature_index(curve, static_cast<int>(it.row()));
      if (ci < 0) continue;
      for (int c = 0; c < 3; ++c)  // −β m(∂s V, ∂s W)
        tb.emplace_back(ok + 3 * ci + c, 3 * static_cast<int>(it.col()) + c, -it.value());
    }
  for (int k = 0; k < bend.outerSize(); ++k)
    for (SparseMatrix::InnerIterator it(bend, k); it; ++it) {
      const int row = static_cast<int>(it.row()), col = static_cast<int>(it.col());
      const int cj = fem::curvature_index(curve, col / 3);
      if (cj >= 0 && !fixed_row(row)) t.emplace_back(row, ok + 3 * cj + col % 3, it.value());
    }
  auto multiplier_block = [&](const SparseMatrix& rows, int offset) {
    for (int k = 0; k < rows.outerSize(); ++k)
      for (SparseMatrix::InnerIterator it(rows, k); it; ++it) {
        const int e = static_cast<int>(it.row()), col = static_cast<int>(it.col());
        if (!fixed_row(col)) t.emplace_back(col, offset + e, it.value());
        t.emplace_back(offset + e, col, it.value());
      }
  };
  multiplier_block(length_rows, op);
  if (surface_rows) multiplier_block(*surface_rows, ol);
  if (dirichlet.node >= 0)
    for (int c = 0; c < 3; ++c) t.emplace_back(3 * dirichlet.node + c, 3 * dirichlet.node + c, 1.0);

  L.base = &assembly.base.assemble(L.size(), L.size(), t);
  L.beta_block = &assembly.beta_block.assemble(L.size(), L.size(), tb);

  L.rhs = VectorXd::Zero(L.size());
  L.rhs.head(3 * L.n) = -F.explicit_part;
  if (dirichlet.node >= 0) L.rhs.segment<3>(3 * dirichlet.node) = dirichlet.velocity;
  const VectorXd load = fem::tangent_load(curve);
  for (int i = 0; i < L.n; ++i) {
    const int ci = fem::curvature_index(curve, i);
    if (ci >= 0) L.rhs.segment<3>(ok + 3 * ci) = load.segment<3>(3 * i);
  }
  L.rhs.segment(op, L.ne) = -length_residual;
  if (surface_rows) L.rhs.segment(ol, L.ne) = -*surface_residual;
  return L;
}

std::optional<Solution> TrialSolver::solve(double beta, long& factorizations) {
  ++factorizations;
  if (!lu_.factorize(beta)) return std::nullopt;
  // Column 0: the energy part of the right side; column 1: the constraint part.
  Eigen::MatrixXd rhs = Eigen::MatrixXd::Zero(L_.size(), 2);
  rhs.col(0).head(L_.p_offset()) = L_.rhs.head(L_.p_offset());
  rhs.col(1).tail(L_.size() - L_.p_offset()) = L_.rhs.tail(L_.size() - L_.p_offset());
  const Eigen::MatrixXd z = lu_.solve(rhs);
  if (!z.allFinite()) return std::nullopt;
  Solution s;
  s.energy_velocity = z.col(0).head(3 * L_.n);
  s.correction_velocity = z.col(1).head(3 * L_.n);
  s.p = z.col(0).segment(L_.p_offset(), L_.ne);
  s.correction_p = z.col(1).segment(L_.p_offset(), L_.ne);
  if (L_.surface_rows) {
    s.lambda = z.col(0).segment(L_.lambda_offset(), L_.ne);
    s.correction_lambda = z.col(1).segment(L_.lambda_offset(), L_.ne);
  }
  return s;
}

}  // namespace taut::sqp
