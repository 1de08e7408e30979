#pragma once
// Sparse nonnegative least squares min_{x >= 0} |A x - b| (Ashton et al. eq. 3-1): block
// principal pivoting (Portugal, Judice, Vicente 1994) on the normal equations, factorised with
// CHOLMOD, inside proximal-point iterations so that rank-deficient A (dependent or more columns
// than rows) keeps positive definite normal matrices; a primal-dual interior-point method in the
// coordinate space for the large degenerate problems the pivoting cycles on (thousands of nearly
// dependent struts of a finely resolved tight curve); a Lawson-Hanson active-set solver with a
// complete orthogonal decomposition (minimum norm) as the dense reference and small fallback.

#include <Eigen/Core>
#include <Eigen/SparseCore>
#include <memory>
#include <string>
#include <vector>

namespace taut::tighten {

struct NnlsOptions {
  /// Pivoting iterations per proximal step before handing over to the interior-point method (or,
  /// without it, raising the regularization and at last the active-set method).
  int max_iterations = 25;
  /// Relative tolerance of the complementarity test (scaled by |A^T b|).
  double tolerance = 1e-12;
  /// Proximal weight mu, for A with its columns scaled to unit length: each step solves
  /// min |A x - b|^2 + mu |x - x_k|^2, positive definite whatever the rank of A (more struts than
  /// coordinates, dependent struts). The default makes one step a Tikhonov-regularised NNLS whose
  /// A x differs from the exact one by O(mu); the block pivoting converges fast at this size.
  double regularization = 1e-6;
  /// Proximal steps (warm-started block-pivoting solves). 1 = Tikhonov-regularised NNLS; more
  /// steps with a smaller regularization converge to the exact NNLS solution. When the pivoting
  /// does not converge, the solve is repeated with 100 times the regularization (up to 1e-2)
  /// and at least 50 proximal steps, which restore the exact NNLS solution.
  int max_proximal_steps = 1;
  /// When the pivoting does not converge at `regularization`, solve by a primal-dual
  /// interior-point method instead (exact to rounding, 20-40 factorisations of one pattern
  /// whatever the degeneracy), before the raised-regularization steps and the dense fallback.
  bool interior_point = true;
  /// Problems with at least this many columns go to the interior-point method first: its
  /// factorisations are of the coordinate-space matrix I + A (X/S) A^T, where the pivoting's
  /// normal matrices of thousands of struts fill in (4400 struts on 632 vertices: 10 ms against
  /// 450 ms per factorisation).
  int interior_point_columns = 1000;
  /// Start the pivoting with every column free (true) or none (false).
  bool start_all_free = true;
  /// The dense active-set fallback is used only below this many matrix entries (it is cubic: a
  /// 1200 x 3000 problem took 30 s); larger failures return the last feasible iterate.
  long max_dense_entries = 250'000;

  /// Settings that solve the NNLS problem exactly (to rounding): tiny mu, many proximal steps.
  static NnlsOptions exact();

  void validate() const;
  std::string to_string() const;
};

enum class NnlsMethod { block_pivoting, interior_point, active_set };

/// The factorisation the block pivoting ended with: (A_F^T A_F + mu I) for the final free set F of
/// the column-scaled matrix A D (D = column_scale), kept so that a caller can solve more systems
/// with the same matrix (the chord Newton correction of the tightener).
class NormalFactor {
 public:
  virtual ~NormalFactor() = default;
  /// Solves (A_F^T A_F + mu I) z = rhs (rhs and z indexed like free()); false on failure.
  virtual bool solve(const Eigen::VectorXd& rhs, Eigen::VectorXd& z) const = 0;
  /// The free columns, increasing.
  virtual const std::vector<int>& free() const = 0;
};

struct NnlsResult {
  Eigen::VectorXd x;
  double residual_norm = 0;  ///< |A x - b|
  int iterations = 0;
  NnlsMethod method = NnlsMethod::block_pivoting;
  /// Why the block pivoting gave up when method == active_set ("" otherwise).
  std::string fallback_reason;
  /// The scale D that made A's columns unit vectors, and the final factorisation of the block
  /// pivoting (null after a fallback).
  Eigen::VectorXd column_scale;
  std::shared_ptr<const NormalFactor> factor;
  /// The proximal weight the pivoting converged with (options.regularization, or larger when
  /// it had to be raised).
  double regularization = 0;
};

/// Solves min_{x >= 0} |A x - b|. Never throws for numerical trouble: it falls back.
/// 1 / |column| for each column of A (1 for a zero column): A D has unit columns.
Eigen::VectorXd unit_column_scale(const Eigen::SparseMatrix<double>& A);

/// `initial_free` (size A.cols(), or empty for options.start_all_free) is the free set the pivoting
/// starts from: the final free set of a similar problem makes it converge in a pivot or two.
NnlsResult solve_nnls(const Eigen::SparseMatrix<double>& A, const Eigen::VectorXd& b,
                      const NnlsOptions& options = {},
                      const std::vector<char>& initial_free = {});

/// Lawson-Hanson active-set NNLS on a dense matrix: the reference, and the fallback.
NnlsResult solve_nnls_dense(const Eigen::MatrixXd& A, const Eigen::VectorXd& b,
                            int max_iterations = 0);

/// Largest violation of the KKT conditions of NNLS at x, relative to |A^T b|: negative x,
/// negative gradient y = A^T (A x - b), and complementarity x_i y_i.
double nnls_kkt_violation(const Eigen::SparseMatrix<double>& A, const Eigen::VectorXd& b,
                          const Eigen::VectorXd& x);

}  // namespace taut::tighten
