#pragma once
// Sparse LU of the SQP trial systems a + β b (66): many matrices, one sparsity pattern (the mesh
// does not change), solved for a few right sides each. SuiteSparse's KLU orders and analyses the
// pattern once; later matrices of the same pattern are refactorized with the last pivot sequence,
// and factorized afresh (with partial pivoting) when the first solve with such a refactorization
// is not backward stable (that sequence let the pivots grow).

#include <Eigen/Dense>
#include <Eigen/Sparse>
#include <memory>
#include <vector>

namespace taut::sqp {

class TrialLU {
 public:
  TrialLU();
  ~TrialLU();
  TrialLU(const TrialLU&) = delete;
  TrialLU& operator=(const TrialLU&) = delete;

  /// The pair (a, b) of the following factorizations; a and b are not kept.
  void set_matrices(const Eigen::SparseMatrix<double>& a, const Eigen::SparseMatrix<double>& b);
  /// Factorizes a + beta b. False when the matrix is singular (or not finite).
  bool factorize(double beta);
  bool factorize(const Eigen::SparseMatrix<double>& a, const Eigen::SparseMatrix<double>& b, double beta) {
    set_matrices(a, b);
    return factorize(beta);
  }
  /// Solves (a + beta b) X = B with the last factorization. The first solve after a
  /// refactorization checks its backward error and factorizes with pivoting when it is large.
  /// NaN when that factorization fails.
  Eigen::MatrixXd solve(const Eigen::MatrixXd& b);
  /// The same, overwriting the right sides with the solutions.
  void solve_in_place(Eigen::MatrixXd& x);

  /// How the factorizations were made: pattern analyses, factorizations with pivoting, and
  /// refactorizations that kept the last pivot sequence.
  long analyses() const { return analyses_; }
  long pivoting_factorizations() const { return pivoting_; }
  long refactorizations() const { return refactorizations_; }
  /// Refactorizations whose first solve was not backward stable (then factorized with pivoting).
  long rejected_refactorizations() const { return rejected_refactorizations_; }
  /// Off-diagonal pivots chosen by the last factorization with pivoting (each one may fill in).
  long off_diagonal_pivots() const { return off_diagonal_pivots_; }

 private:
  struct Klu;
  // A matrix's pattern (compressed columns) and the position of each of its entries in matrix_.
  struct Scatter {
    std::vector<int> outer, inner, position;
    // Writes m's values at their places in the union pattern's values v (the rest untouched).
    void values(const Eigen::SparseMatrix<double>& m, Eigen::VectorXd& v) const;
  };
  static Scatter scatter_into(const Eigen::SparseMatrix<double>& m, const Eigen::SparseMatrix<double>& u);
  bool factor_with_pivoting();
  // |a x − b|∞ / (max |a_ij| |x|∞ + |b|∞) for the first column, with the current matrix.
  double backward_error(const Eigen::MatrixXd& x, const Eigen::MatrixXd& b) const;
  std::unique_ptr<Klu> klu_;
  Eigen::SparseMatrix<double> matrix_;  // a + beta b; its pattern is that of a + b
  Eigen::VectorXd a_values_, b_values_;  // a and b on that pattern
  Scatter a_scatter_, b_scatter_;
  bool verified_ = true;  // the factorization has passed a backward-error check (or pivoted)
  long analyses_ = 0, pivoting_ = 0, refactorizations_ = 0, rejected_refactorizations_ = 0, off_diagonal_pivots_ = 0;
};

}  // namespace taut::sqp
