#include "taut/sqp/trial_lu.hpp"

#include <klu.h>

#include <algorithm>
#include <limits>
#include <vector>

namespace taut::sqp {

struct TrialLU::Klu {
  klu_common common;
  klu_symbolic* symbolic = nullptr;
  klu_numeric* numeric = nullptr;
  // A factorization with pivoting scales the rows (KLU's default): without it the threshold
  // pivoting compares unscaled entries of rows of different size (velocity, curvature,
  // multipliers), and on a 2000-element curve the factors filled in more with each
  // factorization (2× after two, gigabytes after a few iterations). A refactorization keeps the
  // pivot sequence, which scaling cannot change, so it skips the scaling pass (3.5 % of a
  // sphere-coil run); its first solve's backward-error check still guards it.
  static constexpr int kPivotingScale = 2, kRefactorScale = -1;
  Klu() { klu_defaults(&common); }
  ~Klu() { clear(); }
  void clear() {
    if (numeric) klu_free_numeric(&numeric, &common);
    if (symbolic) klu_free_symbolic(&symbolic, &common);
  }
};

namespace {

// A refactorization reuses the last pivot sequence; its first solve is kept when its backward
// error (the residual relative to max |A_ij| |x| + |b|, in the max norm) is at most this, and redone
// after a factorization with pivoting otherwise. Checking the solve costs one product with the
// matrix, where KLU's pivot-growth estimate cost as much as a third of the refactorization.
constexpr double kAllowedBackwardError = 1e-10;

bool same_pattern(const Eigen::SparseMatrix<double>& m, const std::vector<int>& outer, const std::vector<int>& inner) {
  const size_t n = static_cast<size_t>(m.outerSize()) + 1, nnz = static_cast<size_t>(m.nonZeros());
  // std::equal, not memcmp: an empty vector's data() may be null, which memcmp must not see.
  return outer.size() == n && inner.size() == nnz && std::equal(outer.begin(), outer.end(), m.outerIndexPtr()) &&
         std::equal(inner.begin(), inner.end(), m.innerIndexPtr());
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

void TrialLU::Scatter::values(const Eigen::SparseMatrix<double>& m, Eigen::VectorXd& v) const {
  for (size_t e = 0; e < position.size(); ++e) v[position[e]] = m.valuePtr()[e];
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
    // Entries outside a matrix's own pattern stay zero while the pattern does.
    a_values_ = Eigen::VectorXd::Zero(matrix_.nonZeros());
    b_values_ = Eigen::VectorXd::Zero(matrix_.nonZeros());
  }
  a_scatter_.values(*pa, a_values_);
  b_scatter_.values(*pb, b_values_);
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
  k.common.scale = Klu::kRefactorScale;
  const bool refactored = k.numeric && klu_refactor(outer, inner, matrix_.valuePtr(), k.symbolic, k.numeric, &k.common) &&
                          k.common.status == KLU_OK;
  if (refactored) {
    ++refactorizations_;
    verified_ = false;
    return true;
  }
  return factor_with_pivoting();
}

bool TrialLU::factor_with_pivoting() {
  Klu& k = *klu_;
  if (k.numeric) klu_free_numeric(&k.numeric, &k.common);
  int* outer = matrix_.outerIndexPtr();
  int* inner = matrix_.innerIndexPtr();
  k.common.scale = Klu::kPivotingScale;
  k.numeric = klu_factor(outer, inner, matrix_.valuePtr(), k.symbolic, &k.common);
  ++pivoting_;
  off_diagonal_pivots_ = k.common.noffdiag;
  verified_ = true;
  return k.numeric && k.common.status == KLU_OK;
}

double TrialLU::backward_error(const Eigen::MatrixXd& x, const Eigen::MatrixXd& b) const {
  // One column suffices: the check is of the factorization, not of the right sides.
  const Eigen::VectorXd residual = matrix_ * x.col(0) - b.col(0);
  const double entry = Eigen::Map<const Eigen::VectorXd>(matrix_.valuePtr(), matrix_.nonZeros()).cwiseAbs().maxCoeff();
  const double size = entry * x.col(0).lpNorm<Eigen::Infinity>() + b.col(0).lpNorm<Eigen::Infinity>();
  return size > 0 ? residual.lpNorm<Eigen::Infinity>() / size : 0.0;
}

Eigen::MatrixXd TrialLU::solve(const Eigen::MatrixXd& b) {
  Eigen::MatrixXd x = b;
  solve_in_place(x);
  return x;
}

void TrialLU::solve_in_place(Eigen::MatrixXd& x) {
  Klu& k = *klu_;
  if (!k.numeric || x.size() == 0) return;
  auto klu = [&] {
    klu_solve(k.symbolic, k.numeric, static_cast<int>(x.rows()), static_cast<int>(x.cols()), x.data(), &k.common);
  };
  if (verified_) {
    klu();
    return;
  }
  const Eigen::MatrixXd b = x;
  klu();
  verified_ = true;
  if (backward_error(x, b) <= kAllowedBackwardError) return;
  // The reused pivot sequence let the pivots grow: factorize with pivoting and solve again.
  if (!factor_with_pivoting()) {
    x.setConstant(std::numeric_limits<double>::quiet_NaN());
    return;
  }
  ++rejected_refactorizations_;
  x = b;
  klu();
}

}  // namespace taut::sqp
