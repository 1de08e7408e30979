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
  std::vector<int> outer, inner;  // the analysed pattern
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

TrialLU::TrialLU() : klu_(std::make_unique<Klu>()) {}
TrialLU::~TrialLU() = default;

void TrialLU::set_matrices(const Eigen::SparseMatrix<double>& a, const Eigen::SparseMatrix<double>& b) {
  // The union pattern, once: a + 0 b and 0 a + b keep every stored entry of either.
  matrix_ = a + 0.0 * b;
  matrix_.makeCompressed();
  a_values_ = Eigen::Map<const Eigen::VectorXd>(matrix_.valuePtr(), matrix_.nonZeros());
  Eigen::SparseMatrix<double> b_on_pattern = 0.0 * a + b;
  b_on_pattern.makeCompressed();
  b_values_ = Eigen::Map<const Eigen::VectorXd>(b_on_pattern.valuePtr(), b_on_pattern.nonZeros());
}

bool TrialLU::factorize(double beta) {
  const int n = static_cast<int>(matrix_.rows());
  Eigen::Map<Eigen::VectorXd> values(matrix_.valuePtr(), matrix_.nonZeros());
  values = a_values_ + beta * b_values_;
  if (n != matrix_.cols() || !values.allFinite()) return false;
  Klu& k = *klu_;
  if (!k.symbolic || !same_pattern(matrix_, k.outer, k.inner)) {
    k.clear();
    k.outer.assign(matrix_.outerIndexPtr(), matrix_.outerIndexPtr() + n + 1);
    k.inner.assign(matrix_.innerIndexPtr(), matrix_.innerIndexPtr() + matrix_.nonZeros());
    k.symbolic = klu_analyze(n, k.outer.data(), k.inner.data(), &k.common);
    ++analyses_;
    if (!k.symbolic) return false;
    return factor_with_pivoting();
  }
  const bool refactored =
      k.numeric && klu_refactor(k.outer.data(), k.inner.data(), matrix_.valuePtr(), k.symbolic, k.numeric, &k.common) &&
      k.common.status == KLU_OK &&
      klu_rgrowth(k.outer.data(), k.inner.data(), matrix_.valuePtr(), k.symbolic, k.numeric, &k.common) &&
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
  k.numeric = klu_factor(k.outer.data(), k.inner.data(), matrix_.valuePtr(), k.symbolic, &k.common);
  ++pivoting_;
  if (!k.numeric || k.common.status != KLU_OK) return false;
  if (!klu_rgrowth(k.outer.data(), k.inner.data(), matrix_.valuePtr(), k.symbolic, k.numeric, &k.common)) return false;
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
