#include "taut/fem/assembly.hpp"

#include <algorithm>
#include <vector>

namespace taut::fem {

namespace {

template <class Local>
Triplets scalar_triplets(const P2Curve& curve, Local&& local) {
  Triplets t;
  t.reserve(static_cast<size_t>(curve.element_count()) * 9);
  for (int e = 0; e < curve.element_count(); ++e) {
    const auto nodes = curve.element_nodes(e);
    double block[3][3] = {};
    for (const auto& q : element_quadrature(curve, e))
      for (int a = 0; a < 3; ++a)
        for (int b = 0; b < 3; ++b) block[a][b] += local(q, a, b);
    for (int a = 0; a < 3; ++a)
      for (int b = 0; b < 3; ++b) t.emplace_back(nodes[a], nodes[b], block[a][b]);
  }
  return t;
}

SparseMatrix from_triplets(int rows, int cols, const Triplets& t) {
  SparseMatrix m(rows, cols);
  m.setFromTriplets(t.begin(), t.end());
  return m;
}

}  // namespace

SparseMatrix scalar_mass(const P2Curve& curve) {
  const Triplets t = scalar_triplets(curve, [](const QuadraturePoint& q, int a, int b) {
    return q.weight * q.phi[a] * q.phi[b];
  });
  return from_triplets(curve.node_count(), curve.node_count(), t);
}

Triplets scalar_stiffness_triplets(const P2Curve& curve) {
  return scalar_triplets(curve, [](const QuadraturePoint& q, int a, int b) {
    return q.weight * q.dphi[a] * q.dphi[b] / (q.jacobian * q.jacobian);
  });
}

SparseMatrix scalar_stiffness(const P2Curve& curve) {
  return from_triplets(curve.node_count(), curve.node_count(), scalar_stiffness_triplets(curve));
}

Triplets tangential_stiffness_triplets(const P2Curve& curve) {
  Triplets t;
  t.reserve(static_cast<size_t>(curve.element_count()) * 81);
  for (int e = 0; e < curve.element_count(); ++e) {
    const auto nodes = curve.element_nodes(e);
    Eigen::Matrix<double, 9, 9> block = Eigen::Matrix<double, 9, 9>::Zero();
    for (const auto& q : element_quadrature(curve, e)) {
      const Eigen::Matrix3d tt = (q.weight / (q.jacobian * q.jacobian)) * q.tangent * q.tangent.transpose();
      for (int a = 0; a < 3; ++a)
        for (int b = 0; b < 3; ++b) block.block<3, 3>(3 * a, 3 * b) += (q.dphi[a] * q.dphi[b]) * tt;
    }
    for (int a = 0; a < 3; ++a)
      for (int b = 0; b < 3; ++b)
        for (int c = 0; c < 3; ++c)
          for (int d = 0; d < 3; ++d) t.emplace_back(3 * nodes[a] + c, 3 * nodes[b] + d, block(3 * a + c, 3 * b + d));
  }
  return t;
}

SparseMatrix tangential_stiffness(const P2Curve& curve) {
  return from_triplets(3 * curve.node_count(), 3 * curve.node_count(), tangential_stiffness_triplets(curve));
}

SparseMatrix vector_form(const SparseMatrix& scalar) {
  Triplets t;
  t.reserve(static_cast<size_t>(scalar.nonZeros()) * 3);
  for (int k = 0; k < scalar.outerSize(); ++k)
    for (SparseMatrix::InnerIterator it(scalar, k); it; ++it)
      for (int c = 0; c < 3; ++c)
        t.emplace_back(3 * static_cast<int>(it.row()) + c, 3 * static_cast<int>(it.col()) + c,
                       it.value());
  SparseMatrix m(3 * scalar.rows(), 3 * scalar.cols());
  m.setFromTriplets(t.begin(), t.end());
  return m;
}

bool TripletAssembler::same_sequence(int rows, int cols, const Triplets& t) const {
  if (matrix_.rows() != rows || matrix_.cols() != cols || keys_.size() != 2 * t.size()) return false;
  for (size_t i = 0; i < t.size(); ++i)
    if (keys_[2 * i] != t[i].row() || keys_[2 * i + 1] != t[i].col()) return false;
  return true;
}

const SparseMatrix& TripletAssembler::assemble(int rows, int cols, const Triplets& t) {
  rebuilt_ = !same_sequence(rows, cols, t);
  if (!rebuilt_) {
    double* values = matrix_.valuePtr();
    for (size_t i = 0; i < t.size(); ++i) {
      if (first_[i]) values[slot_[i]] = t[i].value();
      else values[slot_[i]] += t[i].value();
    }
    return matrix_;
  }
  matrix_.resize(rows, cols);
  matrix_.setFromTriplets(t.begin(), t.end());  // compressed, rows sorted in each column
  keys_.resize(2 * t.size());
  slot_.resize(t.size());
  first_.assign(t.size(), 0);
  std::vector<char> taken(static_cast<size_t>(matrix_.nonZeros()), 0);
  const int* outer = matrix_.outerIndexPtr();
  const int* inner = matrix_.innerIndexPtr();
  for (size_t i = 0; i < t.size(); ++i) {
    keys_[2 * i] = t[i].row();
    keys_[2 * i + 1] = t[i].col();
    const int slot = static_cast<int>(std::lower_bound(inner + outer[t[i].col()], inner + outer[t[i].col() + 1], t[i].row()) - inner);
    slot_[i] = slot;
    if (!taken[slot]) first_[i] = taken[slot] = 1;
  }
  return matrix_;
}

Eigen::VectorXd tangent_load(const P2Curve& curve) {
  Eigen::VectorXd r = Eigen::VectorXd::Zero(curve.x.size());
  for (int e = 0; e < curve.element_count(); ++e) {
    const auto nodes = curve.element_nodes(e);
    for (const auto& q : element_quadrature(curve, e))
      for (int a = 0; a < 3; ++a)
        r.segment<3>(3 * nodes[a]) += (q.weight * q.dphi[a] / q.jacobian) * q.tangent;
  }
  return r;
}

Eigen::VectorXd node_weights(const P2Curve& curve) {
  Eigen::VectorXd w = Eigen::VectorXd::Zero(curve.node_count());
  for (int e = 0; e < curve.element_count(); ++e) {
    const auto nodes = curve.element_nodes(e);
    for (const auto& q : element_quadrature(curve, e))
      for (int a = 0; a < 3; ++a) w[nodes[a]] += q.weight * q.phi[a];
  }
  return w;
}

}  // namespace taut::fem
