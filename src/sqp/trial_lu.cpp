#include "taut/sqp/trial_lu.hpp"

#include <klu.h>

#include <algorithm>
#include <cstring>
#include <vector>

namespace taut::sqp {

struct TrialLU::Klu {
  klu_common common;
  klu_symbolic* symbolic = nullptr;
  klu_numeric* numeric = nullptr;
  Klu() { klu_defaults(&common); }
  ~Klu() { clear(); }
  void clear() {
    if (numeric) klu_free_numeric(&numeric, &common);
    if (symbolic) klu_free_symbolic(&symbolic, &common);
  }
};

namespace {

// A refactorization is kept while its pivots grow at most this much more than those of the
// pivoting factorization whose sequence it reuses.
constexpr double kAllowedGrowth = 1e3;

bool same_pattern(const Eigen::SparseMatrix<double>& m, const std::vector<int>& outer, const std::vector<int>& inner) {
  const size_t n = static_cast<size_t>(m.outerSize()) + 1, nnz = static_cast<size_t>(m.nonZeros());
  return outer.size() == n && inner.size() == nnz &&
         std::memcmp(outer.data(), m.outerIndexPtr(), n * sizeof(int)) == 0 &&
         std::memcmp(inner.data(), m.innerIndexPtr(), nnz * sizeof(int)) == 0;
}

}  // namespace

TrialLU::Scatter TrialLU::scatter_into(const Eigen::SparseMatrix<double>& m, const Eigen::SparseMatrix<double>& u) {
  Scatter s;
  s.outer.assign(m.outerIndexPtr(), m.outerIndexPtr() + m.outerSize() + 1);
  s.inner.assign(m.innerIndexPtr(), m.innerIndexPtr() + m.nonZeros());
  s.position.resize(m.nonZeros());
  for (int j = 0; j < m.outerSize(); ++j) {
    int k = u.outerIndexPtr()[j];
    for (int e = m.outerIndexPtr()[j]; e < m.outerIndexPtr()[j + 1]; ++e) {
      while (u.innerIndexPtr()[k] != m.innerIndexPtr()[e]) ++k;  // rows sorted, m's within u's
      s.position[e] = k;
    }
  }
  return s;
}

Eigen::VectorXd TrialLU::Scatter::values(const Eigen::SparseMatrix<double>& m, long size) const {
  Eigen::VectorXd v = Eigen::VectorXd::Zero(size);
  for (size_t e = 0; e < position.size(); ++e) v[position[e]] = m.valuePtr()[e];
  return v;
}

TrialLU::TrialLU() : klu_(std::make_unique<Klu>()) {}
TrialLU::~TrialLU() = default;

void TrialLU::set_matrices(const Eigen::SparseMatrix<double>& a, const Eigen::SparseMatrix<double>& b) {
  const Eigen::SparseMatrix<double>* pa = &a;
  const Eigen::SparseMatrix<double>* pb = &b;
  Eigen::SparseMatrix<double> ca, cb;  // compressed copies, only when needed
  if (!a.isCompressed()) {
    ca = a;
    ca.makeCompressed();
    pa = &ca;
  }
  if (!b.isCompressed()) {
    cb = b;
    cb.makeCompressed();
    pb = &cb;
  }
  // The union pattern and where each matrix's entries go in it, once per pattern (every
  // iteration of a run assembles the same one); a new pattern is analysed again.
  if (!same_pattern(*pa, a_scatter_.outer, a_scatter_.inner) || !same_pattern(*pb, b_scatter_.outer, b_scatter_.inner)) {
    matrix_ = *pa + 0.0 * *pb;
    matrix_.makeCompressed();
    a_scatter_ = scatter_into(*pa, matrix_);
    b_scatter_ = scatter_into(*pb, matrix_);
    klu_->clear();
  }
  a_values_ = a_scatter_.values(*pa, matrix_.nonZeros());
  b_values_ = b_scatter_.values(*pb, matrix_.nonZeros());
}

bool TrialLU::factorize(double beta) {
  const int n = static_cast<int>(matrix_.rows());
  Eigen::Map<Eigen::VectorXd> values(matrix_.valuePtr(), matrix_.nonZeros());
  values = a_values_ + beta * b_values_;
  if (n != matrix_.cols() || !values.allFinite()) return false;
  Klu& k = *klu_;
  int* outer = matrix_.outerIndexPtr();
  int* inner = matrix_.innerIndexPtr();
  if (!k.symbolic) {
    k.symbolic = klu_analyze(n, outer, inner, &k.common);
    ++analyses_;
    if (!k.symbolic) return false;
    return factor_with_pivoting();
  }
  const bool refactored =
      k.numeric && klu_refactor(outer, inner, matrix_.valuePtr(), k.symbolic, k.numeric, &k.common) &&
      k.common.status == KLU_OK && klu_rgrowth(outer, inner, matrix_.valuePtr(), k.symbolic, k.numeric, &k.common) &&
      k.common.rgrowth * kAllowedGrowth >= pivot_growth_;
  if (refactored) {
    ++refactorizations_;
    return true;
  }
  return factor_with_pivoting();
}

bool TrialLU::factor_with_pivoting() {
  Klu& k = *klu_;
  if (k.numeric) klu_free_numeric(&k.numeric, &k.common);
  int* outer = matrix_.outerIndexPtr();
  int* inner = matrix_.innerIndexPtr();
  k.numeric = klu_factor(outer, inner, matrix_.valuePtr(), k.symbolic, &k.common);
  ++pivoting_;
  if (!k.numeric || k.common.status != KLU_OK) return false;
  if (!klu_rgrowth(outer, inner, matrix_.valuePtr(), k.symbolic, k.numeric, &k.common)) return false;
  pivot_growth_ = k.common.rgrowth;
  return true;
}

Eigen::MatrixXd TrialLU::solve(const Eigen::MatrixXd& b) const {
  Eigen::MatrixXd x = b;
  Klu& k = *klu_;
  if (k.numeric && x.size() > 0)
    klu_solve(k.symbolic, k.numeric, static_cast<int>(x.rows()), static_cast<int>(x.cols()), x.data(), &k.common);
  return x;
}

}  // namespace taut::sqp
