#include "taut/tighten/nnls.hpp"

#include <fmt/format.h>

#include <Eigen/Dense>
#include <algorithm>
#include <cmath>
#include <limits>
#include <stdexcept>
#include <vector>

#include "quiet_cholesky.hpp"
#include "weighted_gram.hpp"

namespace taut::tighten {
namespace {

using SpMat = Eigen::SparseMatrix<double>;

// Solves the regularised normal equations of the columns F,
//   (A_F^T A_F + mu I) z = A_F^T b + mu center_F,
// the optimality condition of min |A_F z - b|^2 + mu |z - center_F|^2. For mu > 0 the matrix is
// positive definite whatever the rank of A_F. The factorisation is kept while F stays the same
// (successive proximal steps usually keep it).
class FreeSolver : public NormalFactor {
 public:
  // A^T A and A^T b are formed once; each free set takes its principal submatrix.
  FreeSolver(const SpMat& A, const Eigen::VectorXd& b, double mu)
      : normal_(SpMat(A.transpose()) * A), Atb_(A.transpose() * b), mu_(mu) {
    normal_.prune(0.0);  // exact zeros only
  }

  // Factorises the free set F (unless it is the one factored) and solves its system; false when
  // CHOLMOD fails or the result is not finite.
  bool solve(const std::vector<int>& F, const Eigen::VectorXd& center, Eigen::VectorXd& z) {
    if (F != factored_ || !ready_) {
      factored_ = F;
      if (!F.empty()) chol_.compute(principal_submatrix(F));
      ready_ = F.empty() || chol_.info() == Eigen::Success;
      if (!ready_) return false;
    }
    Eigen::VectorXd rhs(static_cast<long>(F.size()));
    for (size_t k = 0; k < F.size(); ++k)
      rhs[static_cast<long>(k)] = Atb_[F[k]] + mu_ * center[F[k]];
    return solve(rhs, z);
  }

  bool solve(const Eigen::VectorXd& rhs, Eigen::VectorXd& z) const override {
    if (!ready_ || rhs.size() != static_cast<long>(factored_.size())) return false;
    if (factored_.empty()) {
      z.resize(0);
      return true;
    }
    z = chol_.solve(rhs);
    return chol_.info() == Eigen::Success && z.allFinite();
  }
  const std::vector<int>& free() const override { return factored_; }

 private:
  // (A^T A)[F, F] + mu I.
  SpMat principal_submatrix(const std::vector<int>& F) {
    position_.assign(normal_.cols(), -1);
    for (size_t k = 0; k < F.size(); ++k) position_[F[k]] = static_cast<int>(k);
    std::vector<Eigen::Triplet<double>> t;
    for (size_t k = 0; k < F.size(); ++k) {
      for (SpMat::InnerIterator it(normal_, F[k]); it; ++it) {
        const int row = position_[it.row()];
        if (row >= 0) t.emplace_back(row, static_cast<int>(k), it.value());
      }
      if (mu_ > 0) t.emplace_back(static_cast<int>(k), static_cast<int>(k), mu_);
    }
    SpMat M(static_cast<long>(F.size()), static_cast<long>(F.size()));
    M.setFromTriplets(t.begin(), t.end());
    return M;
  }

  SpMat normal_;
  Eigen::VectorXd Atb_;
  double mu_;
  std::vector<int> position_;
  std::vector<int> factored_;
  bool ready_ = false;
  QuietCholesky chol_;
};

// Block principal pivoting for min |A x - b|^2 + mu |x - center|^2 over x >= 0, a strictly
// convex problem (for mu > 0) whose LCP matrix is positive definite, so Murty's backup rule
// makes it terminate. `in_free` is the warm start and returns the final free set.
bool block_pivoting(const SpMat& A, const Eigen::VectorXd& b, double mu, FreeSolver& solver,
                    const Eigen::VectorXd& center, double tol, int max_iterations,
                    std::vector<char>& in_free, Eigen::VectorXd& x, int& iterations,
                    std::string& reason) {
  const int n = static_cast<int>(A.cols());
  int backup = 3, best_infeasible = n + 1;
  for (int iter = 1; iter <= max_iterations; ++iter) {
    ++iterations;
    std::vector<int> F;
    for (int i = 0; i < n; ++i)
      if (in_free[i]) F.push_back(i);
    Eigen::VectorXd z;
    if (!solver.solve(F, center, z)) {
      reason = "the sparse Cholesky factorisation failed";
      return false;
    }
    x.setZero(n);
    for (size_t k = 0; k < F.size(); ++k) x[F[k]] = z[static_cast<long>(k)];
    const Eigen::VectorXd y = A.transpose() * (A * x - b) + mu * (x - center);
    std::vector<int> infeasible;
    for (int i = 0; i < n; ++i)
      if ((in_free[i] && x[i] < -tol) || (!in_free[i] && y[i] < -tol)) infeasible.push_back(i);
    if (infeasible.empty()) {
      x = x.cwiseMax(0.0);
      return true;
    }
    const int count = static_cast<int>(infeasible.size());
    if (count < best_infeasible) {
      best_infeasible = count;
      backup = 3;
    } else if (backup > 0) {
      --backup;
    } else {
      infeasible = {infeasible.back()};  // Murty's rule: exchange the largest index only
    }
    for (const int i : infeasible) in_free[i] = !in_free[i];
  }
  reason = "no convergence in " + std::to_string(max_iterations) + " pivots";
  return false;
}

// Primal-dual interior-point method (Mehrotra predictor-corrector) for the problem whose dual is
// NNLS: the projection d of b onto the polar cone, min 1/2 |d - b|^2 subject to A^T d + s = 0,
// s >= 0, with multipliers x >= 0, so that d = b - A x at the solution. It is the solver for the
// degenerate problems on which pivoting cycles: many nearly dependent struts of a finely resolved
// tight curve. Each iteration factorises I + A (X/S) A^T, a matrix of the curve's coordinates
// (smaller than the normal matrix of the struts, and with the identity as a floor), whose pattern
// never changes, so the ordering is computed once; 20-40 iterations, whatever the degeneracy.
// Returns false when it does not converge.
bool interior_point(const SpMat& A, const Eigen::VectorXd& b, Eigen::VectorXd& x,
                    Eigen::VectorXd& slack, int& iterations) {
  const long m = A.cols();
  const double scale = b.norm();
  x.setZero(m);
  slack.setZero(m);
  if (!(scale > 0)) return true;
  const Eigen::VectorXd bs = b / scale;
  Eigen::VectorXd d = bs;
  x.setOnes();
  slack.setOnes();
  const SpMat At = A.transpose();
  WeightedGram normal = WeightedGram::with_identity(A);
  QuietCholesky chol;
  chol.analyzePattern(normal.matrix());
  // Stop at a duality gap (per constraint) of 1e-14 of |b|^2 with the residuals below 1e-10 of |b|:
  // further on, X/S spans 1e15 and the factorisation loses what it gains (a failed factorisation
  // near the end still returns the iterate when the gap is below 1e-11).
  constexpr double kGap = 1e-14, kResidual = 1e-10, kUsableGap = 1e-11;
  auto finish_at = [&](double mu, const Eigen::VectorXd& r1, const Eigen::VectorXd& r2,
                       double gap, double residual) {
    if (!(mu <= gap) || !(r1.lpNorm<Eigen::Infinity>() <= residual) ||
        !(r2.lpNorm<Eigen::Infinity>() <= residual))
      return false;
    x *= scale;
    slack *= scale;
    return true;
  };
  for (int it = 0; it < 100; ++it) {
    const Eigen::VectorXd r1 = d - bs + A * x;
    const Eigen::VectorXd r2 = At * d + slack;
    const double mu = x.dot(slack) / static_cast<double>(m);
    if (finish_at(mu, r1, r2, kGap, kResidual)) return true;
    ++iterations;
    const Eigen::VectorXd w = x.cwiseQuotient(slack);
    chol.factorize(normal.set_weights(w));
    if (chol.info() != Eigen::Success) return finish_at(mu, r1, r2, kUsableGap, 100 * kResidual);
    // One Newton solve for the complementarity target r3 = target - x s.
    auto newton = [&](const Eigen::VectorXd& r3, Eigen::VectorXd& dd, Eigen::VectorXd& dx,
                      Eigen::VectorXd& ds) {
      dd = chol.solve(-r1 - A * (w.cwiseProduct(r2) + r3.cwiseQuotient(slack)));
      dx = w.cwiseProduct(At * dd + r2) + r3.cwiseQuotient(slack);
      ds = (r3 - slack.cwiseProduct(dx)).cwiseQuotient(x);
    };
    Eigen::VectorXd dd, dx, ds;
    newton(-x.cwiseProduct(slack), dd, dx, ds);  // predictor (affine scaling)
    const double a_aff = std::min(boundary_step(x, dx), boundary_step(slack, ds));
    const double mu_aff = (x + a_aff * dx).dot(slack + a_aff * ds) / static_cast<double>(m);
    const double sigma = std::pow(mu_aff / mu, 3);
    newton(Eigen::VectorXd::Constant(m, sigma * mu) - x.cwiseProduct(slack) - dx.cwiseProduct(ds),
           dd, dx, ds);  // corrector with Mehrotra's centring
    if (chol.info() != Eigen::Success || !dd.allFinite() || !dx.allFinite() || !ds.allFinite())
      return finish_at(mu, r1, r2, kUsableGap, 100 * kResidual);
    const double a = std::min(1.0, 0.995 * std::min(boundary_step(x, dx), boundary_step(slack, ds)));
    d += a * dd;
    x += a * dx;
    slack += a * ds;
  }
  return false;
}

NnlsResult finish(const SpMat& A, const Eigen::VectorXd& b, Eigen::VectorXd x, int iterations,
                  NnlsMethod method, std::string reason) {
  NnlsResult r;
  r.x = std::move(x);
  r.residual_norm = (A * r.x - b).norm();
  r.iterations = iterations;
  r.method = method;
  r.fallback_reason = std::move(reason);
  return r;
}

// (A_F^T A_F + mu I)^-1 through the coordinate-space matrix: with u = (A_F A_F^T + mu I)^-1 A_F r,
// the solution is (r - A_F^T u) / mu (Woodbury). A_F A_F^T + mu I has the size of the curve's
// coordinates and the sparsity of its contacts, where (A^T A)[F, F] of thousands of struts fills in.
class CoordinateFactor : public NormalFactor {
 public:
  CoordinateFactor(const SpMat& A, std::vector<int> F, double mu)
      : free_(std::move(F)), mu_(mu), AF_(A.rows(), static_cast<long>(free_.size())) {
    std::vector<Eigen::Triplet<double>> t;
    for (size_t k = 0; k < free_.size(); ++k)
      for (SpMat::InnerIterator it(A, free_[k]); it; ++it)
        t.emplace_back(static_cast<int>(it.row()), static_cast<int>(k), it.value());
    AF_.setFromTriplets(t.begin(), t.end());
    SpMat M = AF_ * SpMat(AF_.transpose());
    SpMat I(A.rows(), A.rows());
    I.setIdentity();
    M += mu * I;
    chol_.compute(M);
    ok_ = chol_.info() == Eigen::Success;
  }
  bool ok() const { return ok_; }
  bool solve(const Eigen::VectorXd& rhs, Eigen::VectorXd& z) const override {
    if (!ok_ || rhs.size() != static_cast<long>(free_.size())) return false;
    const Eigen::VectorXd u = chol_.solve(AF_ * rhs);
    z = (rhs - AF_.transpose() * u) / mu_;
    return chol_.info() == Eigen::Success && z.allFinite();
  }
  const std::vector<int>& free() const override { return free_; }

 private:
  std::vector<int> free_;
  double mu_;
  SpMat AF_;
  bool ok_ = false;
  QuietCholesky chol_;
};

// The interior-point solution with the multipliers of its unloaded constraints (x_i <= z_i:
// strict complementarity decides) set to zero, and the factorisation of the loaded set for the
// caller (null factor: it failed).
NnlsResult solve_by_interior_point(const SpMat& A, const Eigen::VectorXd& b, double mu,
                                   int& iterations) {
  const int n = static_cast<int>(A.cols());
  Eigen::VectorXd x, z;  // z: the slacks -A^T d, the NNLS gradient A^T (A x - b)
  if (!interior_point(A, b, x, z, iterations)) return {};
  std::vector<int> F;
  for (int i = 0; i < n; ++i) {
    if (x[i] > z[i])
      F.push_back(i);
    else
      x[i] = 0;
  }
  auto factor = std::make_shared<CoordinateFactor>(A, std::move(F), mu > 0 ? mu : 1e-6);
  if (!factor->ok()) return {};
  NnlsResult r = finish(A, b, std::move(x), iterations, NnlsMethod::interior_point, "");
  r.factor = std::move(factor);
  r.regularization = mu;
  return r;
}
}  // namespace

void NnlsOptions::validate() const {
  if (max_iterations < 1) throw std::invalid_argument("NnlsOptions.max_iterations must be >= 1");
  if (interior_point_columns < 0)
    throw std::invalid_argument("NnlsOptions.interior_point_columns must be >= 0");
  if (!(tolerance >= 0) || !(tolerance < 1))
    throw std::invalid_argument("NnlsOptions.tolerance must be in [0, 1)");
  if (!(regularization >= 0) || !(regularization < 1))
    throw std::invalid_argument("NnlsOptions.regularization must be in [0, 1)");
  if (max_proximal_steps < 1)
    throw std::invalid_argument("NnlsOptions.max_proximal_steps must be >= 1");
}

NnlsOptions NnlsOptions::exact() {
  NnlsOptions o;
  o.regularization = 1e-10;
  o.max_proximal_steps = 50;
  o.max_iterations = 200;
  return o;
}

std::string NnlsOptions::to_string() const {
  return fmt::format(
      "max_iterations={} tolerance={} regularization={} max_proximal_steps={} interior_point={} "
      "interior_point_columns={}",
      max_iterations, tolerance, regularization, max_proximal_steps, interior_point,
      interior_point_columns);
}

namespace {
NnlsResult solve_scaled(const SpMat& A, const Eigen::VectorXd& b, const NnlsOptions& options,
                        const std::vector<char>& initial_free);
}  // namespace

Eigen::VectorXd unit_column_scale(const SpMat& A) {
  Eigen::VectorXd scale = Eigen::VectorXd::Ones(A.cols());
  for (int c = 0; c < A.cols(); ++c) {
    const double norm = A.col(c).norm();
    if (norm > 0) scale[c] = 1 / norm;
  }
  return scale;
}

NnlsResult solve_nnls(const SpMat& A, const Eigen::VectorXd& b, const NnlsOptions& options,
                      const std::vector<char>& initial_free) {
  options.validate();
  if (b.size() != A.rows()) throw std::invalid_argument("solve_nnls: b must have A.rows() entries");
  if (!initial_free.empty() && static_cast<long>(initial_free.size()) != A.cols())
    throw std::invalid_argument("solve_nnls: initial_free must have A.cols() entries");
  // NNLS is invariant under positive column scaling; unit columns make one mu fit all of them
  // (kink columns are ~1/l^2 longer than strut columns, Cor. 3.5).
  Eigen::VectorXd scale = unit_column_scale(A);
  const SpMat unit = A * scale.asDiagonal();
  NnlsResult r = solve_scaled(unit, b, options, initial_free);
  r.x = r.x.cwiseProduct(scale);
  r.column_scale = std::move(scale);
  r.residual_norm = (A * r.x - b).norm();
  return r;
}

namespace {
NnlsResult solve_scaled(const SpMat& A, const Eigen::VectorXd& b, const NnlsOptions& options,
                        const std::vector<char>& initial_free) {
  const int n = static_cast<int>(A.cols());
  Eigen::VectorXd x = Eigen::VectorXd::Zero(n);
  if (n == 0) return finish(A, b, x, 0, NnlsMethod::block_pivoting, "");
  const double tol = options.tolerance * ((A.transpose() * b).norm() + 1e-300);
  // Proximal point iterations: each subproblem adds mu |x - x_k|^2, which makes it strictly
  // convex even when A has more columns than rows or dependent columns (many struts), and the
  // iterates converge to a solution of the NNLS problem itself.
  // Start with every column free: at a nearly critical configuration most struts and kinks
  // carry load, so this is close to the final partition.
  const std::vector<char> start_free =
      initial_free.empty() ? std::vector<char>(n, options.start_all_free ? 1 : 0) : initial_free;
  int iterations = 0;
  std::string reason;
  Eigen::VectorXd center = x;
  // The pivoting can need very many exchanges when mu is tiny and the struts nearly dependent
  // (a tight atlas knot after one step). Then mu is raised 100-fold, up to kLargestMu, and
  // proximal steps bring the solution back to that of the exact NNLS problem.
  constexpr double kLargestMu = 1e-2;
  int proximal_steps = options.max_proximal_steps;
  if (options.interior_point && n >= options.interior_point_columns) {
    NnlsResult r = solve_by_interior_point(A, b, options.regularization, iterations);
    if (r.factor) return r;
  }
  for (double mu = options.regularization;; mu = 100 * (mu > 0 ? mu : 1e-8)) {
    std::vector<char> in_free = start_free;
    center.setZero(n);
    reason.clear();
    auto solver = std::make_shared<FreeSolver>(A, b, mu);
    for (int outer = 0; outer < proximal_steps; ++outer) {
      if (!block_pivoting(A, b, mu, *solver, center, tol, options.max_iterations, in_free, x,
                          iterations, reason))
        break;
      // A x (the resolved part of b) is what is unique; stop when it no longer moves.
      const double change = (A * (x - center)).norm();
      center = x;
      if (mu == 0 || change <= 1e-13 * (1 + b.norm()) || outer + 1 == proximal_steps) {
        NnlsResult r = finish(A, b, x, iterations, NnlsMethod::block_pivoting, "");
        r.factor = std::move(solver);
        r.regularization = mu;
        return r;
      }
    }
    if (reason.empty()) return finish(A, b, x, iterations, NnlsMethod::block_pivoting, "");
    if (options.interior_point && mu == options.regularization) {
      NnlsResult r = solve_by_interior_point(A, b, options.regularization, iterations);
      if (r.factor) return r;
    }
    if (100 * mu > kLargestMu) break;
    proximal_steps = std::max(proximal_steps, 50);
  }
  if (static_cast<long>(A.rows()) * n > options.max_dense_entries) {
    // Too large for the dense fallback: return the last feasible iterate.
    return finish(A, b, center.cwiseMax(0.0), iterations, NnlsMethod::block_pivoting, reason);
  }
  NnlsResult r = solve_nnls_dense(Eigen::MatrixXd(A), b);
  r.fallback_reason = reason;
  r.residual_norm = (A * r.x - b).norm();
  return r;
}
}  // namespace

NnlsResult solve_nnls_dense(const Eigen::MatrixXd& A, const Eigen::VectorXd& b,
                            int max_iterations) {
  const int n = static_cast<int>(A.cols());
  if (max_iterations <= 0) max_iterations = 3 * n + 10;
  Eigen::VectorXd x = Eigen::VectorXd::Zero(n);
  std::vector<char> passive(n, 0);
  const double tol = 1e-12 * ((A.transpose() * b).norm() + 1e-300);
  int iter = 0;
  // Least squares on the passive columns, minimum norm (robust to rank deficiency).
  auto passive_solution = [&](Eigen::VectorXd& s) {
    std::vector<int> P;
    for (int i = 0; i < n; ++i)
      if (passive[i]) P.push_back(i);
    Eigen::MatrixXd AP(A.rows(), static_cast<long>(P.size()));
    for (size_t k = 0; k < P.size(); ++k) AP.col(static_cast<long>(k)) = A.col(P[k]);
    const Eigen::VectorXd zP = Eigen::CompleteOrthogonalDecomposition<Eigen::MatrixXd>(AP).solve(b);
    s.setZero(n);
    for (size_t k = 0; k < P.size(); ++k) s[P[k]] = zP[static_cast<long>(k)];
  };
  while (iter < max_iterations) {
    const Eigen::VectorXd w = A.transpose() * (b - A * x);
    int best = -1;
    for (int i = 0; i < n; ++i)
      if (!passive[i] && w[i] > tol && (best < 0 || w[i] > w[best])) best = i;
    if (best < 0) break;
    passive[best] = 1;
    ++iter;
    Eigen::VectorXd s;
    passive_solution(s);
    // Inner loop: step back towards x until the passive solution is nonnegative.
    while (true) {
      double alpha = 1;
      int leaving = -1;
      for (int i = 0; i < n; ++i) {
        if (passive[i] && s[i] <= 0) {
          const double a = x[i] / (x[i] - s[i]);
          if (a < alpha) {
            alpha = a;
            leaving = i;
          }
        }
      }
      if (leaving < 0) break;
      x += alpha * (s - x);
      for (int i = 0; i < n; ++i)
        if (passive[i] && x[i] <= 1e-15 * (1 + std::abs(s[i]))) {
          passive[i] = 0;
          x[i] = 0;
        }
      passive_solution(s);
      if (++iter >= max_iterations) break;
    }
    x = s;
  }
  NnlsResult r;
  r.x = x.cwiseMax(0.0);
  r.residual_norm = (A * r.x - b).norm();
  r.iterations = iter;
  r.method = NnlsMethod::active_set;
  return r;
}

double nnls_kkt_violation(const SpMat& A, const Eigen::VectorXd& b, const Eigen::VectorXd& x) {
  const Eigen::VectorXd y = A.transpose() * (A * x - b);
  const double scale = (A.transpose() * b).norm() + 1e-300;
  double worst = 0;
  for (int i = 0; i < x.size(); ++i) {
    worst = std::max(worst, -x[i] / (1 + std::abs(x[i])));
    worst = std::max(worst, -y[i] / scale);
    worst = std::max(worst, std::abs(x[i] * y[i]) / (scale * (1 + std::abs(x[i]))));
  }
  return worst;
}

}  // namespace taut::tighten
