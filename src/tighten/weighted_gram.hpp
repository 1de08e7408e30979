#pragma once
// What the interior-point methods (nnls.cpp, inequality_qp.cpp) share. The lower triangle of B + A W Aᵀ for a fixed symmetric B and diagonal weights W, refilled in
// place for each W: the pattern (and where each column's outer products land in it) is found
// once. The interior-point methods factorize it at every iteration with one symbolic analysis.

#include <Eigen/Core>
#include <Eigen/SparseCore>
#include <algorithm>
#include <vector>

namespace taut::tighten {

// Largest a ≤ 1 with v + a dv ≥ 0 (componentwise).
inline double boundary_step(const Eigen::VectorXd& v, const Eigen::VectorXd& dv) {
  double a = 1;
  for (long i = 0; i < v.size(); ++i)
    if (dv[i] < 0) a = std::min(a, -v[i] / dv[i]);
  return a;
}

class WeightedGram {
 public:
  using SpMat = Eigen::SparseMatrix<double>;
  // `base` is symmetric (both triangles stored or not: only its lower triangle is read).
  WeightedGram(const SpMat& A, const SpMat& base) {
    const SpMat base_lower = SpMat(base.triangularView<Eigen::Lower>());
    SpMat pattern = A * SpMat(A.transpose());
    pattern = SpMat(pattern.triangularView<Eigen::Lower>());
    lower_ = pattern + base_lower;  // the union of both patterns
    lower_.makeCompressed();
    for (int j = 0; j < base_lower.outerSize(); ++j)
      for (SpMat::InnerIterator p(base_lower, j); p; ++p)
        base_.push_back({slot(static_cast<int>(p.row()), j), p.value()});
    for (int j = 0; j < A.outerSize(); ++j)
      for (SpMat::InnerIterator p(A, j); p; ++p)
        for (SpMat::InnerIterator q(A, j); q; ++q)
          if (p.row() >= q.row())
            terms_.push_back({slot(static_cast<int>(p.row()), static_cast<int>(q.row())), j,
                              p.value() * q.value()});
  }
  // I + A W Aᵀ.
  static WeightedGram with_identity(const SpMat& A) {
    SpMat identity(A.rows(), A.rows());
    identity.setIdentity();
    return WeightedGram(A, identity);
  }
  const SpMat& matrix() const { return lower_; }
  const SpMat& set_weights(const Eigen::VectorXd& w) {
    double* v = lower_.valuePtr();
    std::fill(v, v + lower_.nonZeros(), 0.0);
    for (const auto& b : base_) v[b.slot] += b.value;
    for (const auto& t : terms_) v[t.slot] += w[t.column] * t.product;
    return lower_;
  }

 private:
  struct Base {
    long slot;
    double value;
  };
  struct Term {
    long slot;
    int column;
    double product;
  };
  // Position of entry (row, col), row >= col, in the compressed storage.
  long slot(int row, int col) const {
    const int* begin = lower_.innerIndexPtr() + lower_.outerIndexPtr()[col];
    const int* end = lower_.innerIndexPtr() + lower_.outerIndexPtr()[col + 1];
    return std::lower_bound(begin, end, row) - lower_.innerIndexPtr();
  }
  SpMat lower_;
  std::vector<Base> base_;
  std::vector<Term> terms_;
};

}  // namespace taut::tighten
