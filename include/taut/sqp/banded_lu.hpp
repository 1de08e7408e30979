#pragma once
// LU factorization of a sparse matrix that is banded except for a few trailing rows and columns
// (the "border"): the system (66) of a curve numbered along the curve is banded, and a closed
// curve adds the coupling of its last element to node 0, which goes into the border. The banded
// block is factorized by LAPACK (dgbtrf, partial pivoting), the border by a dense Schur complement.

#include <Eigen/Dense>
#include <Eigen/Sparse>
#include <vector>

namespace taut::sqp {

class BorderedBandedLU {
 public:
  /// Factorizes P (a + beta b) Pᵀ with P the renumbering new = order[old], whose last `border`
  /// rows and columns are the border. False when the banded block or the Schur complement is
  /// singular. Storage is kept between calls.
  bool factorize(const Eigen::SparseMatrix<double>& a, const Eigen::SparseMatrix<double>& b, double beta,
                 const std::vector<int>& order, int border);
  /// Solves P (a + beta b) Pᵀ X = B.
  Eigen::MatrixXd solve(const Eigen::MatrixXd& b) const;
  int lower_bandwidth() const { return kl_; }
  int upper_bandwidth() const { return ku_; }

 private:
  Eigen::MatrixXd band_solve(const Eigen::MatrixXd& b) const;
  int m_ = 0, border_ = 0, kl_ = 0, ku_ = 0, ldab_ = 0;
  std::vector<double> ab_;
  std::vector<int> ipiv_;
  Eigen::MatrixXd a12_, a21_, x12_;
  Eigen::PartialPivLU<Eigen::MatrixXd> schur_;
};

}  // namespace taut::sqp
