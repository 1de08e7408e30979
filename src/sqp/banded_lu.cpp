#include "taut/sqp/banded_lu.hpp"

#include <algorithm>
#include <cmath>

extern "C" {
void dgbtrf_(const int* m, const int* n, const int* kl, const int* ku, double* ab, const int* ldab,
             int* ipiv, int* info);
void dgbtrs_(const char* trans, const int* n, const int* kl, const int* ku, const int* nrhs,
             const double* ab, const int* ldab, const int* ipiv, double* b, const int* ldb, int* info,
             size_t trans_len);
}

namespace taut::sqp {

bool BorderedBandedLU::factorize(const Eigen::SparseMatrix<double>& a, const Eigen::SparseMatrix<double>& b,
                                 double beta, const std::vector<int>& order, int border) {
  const int n = static_cast<int>(a.rows());
  m_ = n - border;
  border_ = border;
  auto for_each = [&](auto&& f) {
    for (const auto* mat : {&a, &b}) {
      const double scale = mat == &a ? 1.0 : beta;
      for (int j = 0; j < mat->outerSize(); ++j)
        for (Eigen::SparseMatrix<double>::InnerIterator it(*mat, j); it; ++it)
          f(order[it.row()], order[it.col()], scale * it.value());
    }
  };
  kl_ = ku_ = 0;
  for_each([&](int i, int c, double) {
    if (i >= m_ || c >= m_) return;
    kl_ = std::max(kl_, i - c);
    ku_ = std::max(ku_, c - i);
  });
  ldab_ = 2 * kl_ + ku_ + 1;
  ab_.assign(static_cast<size_t>(ldab_) * m_, 0.0);
  ipiv_.assign(m_, 0);
  a12_.setZero(m_, border);
  a21_.setZero(border, m_);
  Eigen::MatrixXd a22 = Eigen::MatrixXd::Zero(border, border);
  for_each([&](int i, int c, double v) {
    if (i < m_ && c < m_)
      ab_[static_cast<size_t>(c) * ldab_ + kl_ + ku_ + i - c] += v;
    else if (i < m_)
      a12_(i, c - m_) += v;
    else if (c < m_)
      a21_(i - m_, c) += v;
    else
      a22(i - m_, c - m_) += v;
  });
  int info = 0;
  dgbtrf_(&m_, &m_, &kl_, &ku_, ab_.data(), &ldab_, ipiv_.data(), &info);
  if (info != 0) return false;
  if (border > 0) {
    x12_ = band_solve(a12_);
    schur_.compute(a22 - a21_ * x12_);
    if (!(schur_.rcond() > 1e-14)) return false;
  }
  return true;
}

Eigen::MatrixXd BorderedBandedLU::band_solve(const Eigen::MatrixXd& b) const {
  Eigen::MatrixXd x = b;
  const int nrhs = static_cast<int>(b.cols());
  int info = 0;
  const char trans = 'N';
  if (m_ > 0 && nrhs > 0)
    dgbtrs_(&trans, &m_, &kl_, &ku_, &nrhs, ab_.data(), &ldab_, ipiv_.data(), x.data(), &m_, &info, 1);
  return x;
}

Eigen::MatrixXd BorderedBandedLU::solve(const Eigen::MatrixXd& b) const {
  Eigen::MatrixXd y1 = band_solve(b.topRows(m_));
  if (border_ == 0) return y1;
  const Eigen::MatrixXd x2 = schur_.solve(b.bottomRows(border_) - a21_ * y1);
  Eigen::MatrixXd x(b.rows(), b.cols());
  x.topRows(m_) = y1 - x12_ * x2;
  x.bottomRows(border_) = x2;
  return x;
}

}  // namespace taut::sqp
