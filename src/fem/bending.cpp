#include "taut/fem/bending.hpp"

#include <Eigen/SparseCholesky>
#include <algorithm>
#include <stdexcept>

namespace taut::fem {

Eigen::VectorXd weak_curvature(const P2Curve& curve) { return weak_curvature(curve, scalar_mass(curve)); }

Eigen::VectorXd weak_curvature(const P2Curve& curve, const SparseMatrix& m) {
  const int n = curve.node_count();
  const int nk = curvature_node_count(curve);
  // The mass matrix restricted to the curvature nodes.
  std::vector<Eigen::Triplet<double>> t;
  t.reserve(static_cast<size_t>(m.nonZeros()));
  for (int k = 0; k < m.outerSize(); ++k)
    for (SparseMatrix::InnerIterator it(m, k); it; ++it) {
      const int i = curvature_index(curve, static_cast<int>(it.row()));
      const int j = curvature_index(curve, static_cast<int>(it.col()));
      if (i >= 0 && j >= 0) t.emplace_back(i, j, it.value());
    }
  SparseMatrix mk(nk, nk);
  mk.setFromTriplets(t.begin(), t.end());
  // The mass matrix is banded in the node order (a closed curve adds one corner): no ordering
  // is needed to keep its factor sparse.
  Eigen::SimplicialLDLT<SparseMatrix, Eigen::Lower, Eigen::NaturalOrdering<int>> solver(mk);
  if (solver.info() != Eigen::Success) throw std::runtime_error("weak_curvature: singular mass matrix");
  const Eigen::VectorXd r = tangent_load(curve);
  Eigen::MatrixXd rhs(nk, 3);
  for (int i = 0; i < n; ++i) {
    const int k = curvature_index(curve, i);
    if (k >= 0) rhs.row(k) = r.segment<3>(3 * i).transpose();
  }
  const Eigen::MatrixXd sol = solver.solve(rhs);
  Eigen::VectorXd kappa = Eigen::VectorXd::Zero(3 * n);
  for (int i = 0; i < n; ++i) {
    const int k = curvature_index(curve, i);
    if (k >= 0) kappa.segment<3>(3 * i) = sol.row(k).transpose();
  }
  return kappa;
}

double bending_energy(const P2Curve& curve, const Eigen::VectorXd& kappa) {
  return bending_energy(scalar_mass(curve), kappa);
}

double bending_energy(const SparseMatrix& m, const Eigen::VectorXd& kappa) {
  // κᵀ M κ with M the vector mass matrix, from the scalar one component by component: the same
  // sums in the same order as the 3n × 3n product, without assembling it.
  const int n = static_cast<int>(m.rows());
  Eigen::VectorXd mk(3 * n);
  for (int c = 0; c < 3; ++c) {
    const Eigen::Map<const Eigen::VectorXd, 0, Eigen::InnerStride<3>> component(kappa.data() + c, n);
    Eigen::Map<Eigen::VectorXd, 0, Eigen::InnerStride<3>>(mk.data() + c, n) = m * component;
  }
  return 0.5 * kappa.dot(mk);
}

double bending_energy(const P2Curve& curve) { return bending_energy(curve, weak_curvature(curve)); }

Eigen::VectorXd bending_gradient(const P2Curve& curve, const Eigen::VectorXd& kappa) {
  Eigen::VectorXd g = Eigen::VectorXd::Zero(curve.x.size());
  for (int e = 0; e < curve.element_count(); ++e) {
    const auto nodes = curve.element_nodes(e);
    const auto quad = element_quadrature(curve, e);
    for (int q = 0; q < kQuadraturePoints; ++q) {
      const QuadraturePoint& p = quad[q];
      Vec3 k = Vec3::Zero(), dk = Vec3::Zero();  // κ_h and ∂ξ κ_h at the point
      for (int a = 0; a < 3; ++a) {
        k += p.phi[a] * kappa.segment<3>(3 * nodes[a]);
        dk += p.dphi[a] * kappa.segment<3>(3 * nodes[a]);
      }
      const Vec3& t = p.tangent;
      const Vec3 force = (dk - t.dot(dk) * t) / p.jacobian - 0.5 * k.squaredNorm() * t;
      for (int b = 0; b < 3; ++b) g.segment<3>(3 * nodes[b]) += (quadrature_weights()[q] * p.dphi[b]) * force;
    }
  }
  return g;
}

SparseMatrix bending_operator(const P2Curve& curve) {
  return SparseMatrix(vector_form(scalar_stiffness(curve)) - 1.5 * tangential_stiffness(curve));
}

// D = I₃ ⊗ S − 1.5 T entry by entry: T's pattern holds every pair of components of the nodes an
// element shares, so it contains I₃ ⊗ S's, and each entry is S − 1.5 T (or 0 − 1.5 T), as the
// sparse difference above computes it.
const SparseMatrix& BendingOperatorAssembler::assemble(const P2Curve& curve) {
  const int n = curve.node_count();
  const SparseMatrix& s = stiffness_.assemble(n, n, scalar_stiffness_triplets(curve));
  const SparseMatrix& t = tangential_.assemble(3 * n, 3 * n, tangential_stiffness_triplets(curve));
  if (stiffness_.rebuilt() || tangential_.rebuilt()) {  // D's pattern is T's; the slots point into S
    operator_ = t;
    stiffness_slot_.assign(static_cast<size_t>(t.nonZeros()), -1);
    for (int col = 0; col < t.outerSize(); ++col)
      for (int k = t.outerIndexPtr()[col]; k < t.outerIndexPtr()[col + 1]; ++k) {
        const int row = t.innerIndexPtr()[k];
        if (row % 3 != col % 3) continue;
        const int* first = s.innerIndexPtr() + s.outerIndexPtr()[col / 3];
        const int* last = s.innerIndexPtr() + s.outerIndexPtr()[col / 3 + 1];
        const int* at = std::lower_bound(first, last, row / 3);
        if (at != last && *at == row / 3) stiffness_slot_[k] = static_cast<int>(at - s.innerIndexPtr());
      }
  }
  double* d = operator_.valuePtr();
  for (int k = 0; k < t.nonZeros(); ++k)
    d[k] = (stiffness_slot_[k] >= 0 ? s.valuePtr()[stiffness_slot_[k]] : 0.0) - 1.5 * t.valuePtr()[k];
  return operator_;
}

}  // namespace taut::fem
