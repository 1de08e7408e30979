#include "taut/tighten/inequality_qp.hpp"

#include <algorithm>
#include <cmath>

#include "quiet_cholesky.hpp"
#include "weighted_gram.hpp"

namespace taut::tighten {

InequalityQpResult solve_inequality_qp(const Eigen::SparseMatrix<double>& H, const Eigen::VectorXd& g,
                                       const Eigen::SparseMatrix<double>& G, const Eigen::VectorXd& r,
                                       const InequalityQpOptions& options) {
  using SpMat = Eigen::SparseMatrix<double>;
  InequalityQpResult out;
  const long n = G.rows(), m = G.cols();
  const SpMat Gt = G.transpose();
  WeightedGram gram(G, H);
  QuietCholesky chol;
  chol.analyzePattern(gram.matrix());
  const double g_scale = std::max(g.lpNorm<Eigen::Infinity>(), 1e-300);
  const double r_scale = std::max(r.size() > 0 ? r.lpNorm<Eigen::Infinity>() : 0.0, 1e-300);
  // Start: slacks and multipliers of the size of the data, d = 0.
  const double start = std::sqrt(g_scale * std::max(r_scale, 1e-6 * g_scale));
  Eigen::VectorXd d = Eigen::VectorXd::Zero(n);
  Eigen::VectorXd s = Eigen::VectorXd::Constant(m, start), lambda = Eigen::VectorXd::Constant(m, start);
  // Met to `factor` times the tolerance. Near the end W = Λ/S spans many orders of magnitude
  // and the factorization can fail; an iterate met to 1000 times the tolerance is then kept.
  auto met = [&](const Eigen::VectorXd& r1, const Eigen::VectorXd& r2, double mu, double factor) {
    const double tol = factor * options.tolerance;
    const double d_scale = std::max(d.lpNorm<Eigen::Infinity>(), r_scale);
    return mu <= tol * g_scale * d_scale && r1.lpNorm<Eigen::Infinity>() <= tol * g_scale &&
           (m == 0 || r2.lpNorm<Eigen::Infinity>() <= tol * d_scale);
  };
  constexpr double kUsable = 1e3;
  auto finish = [&](QpStatus status) {
    out.ok = status == QpStatus::converged;
    out.status = status;
    out.d = d;
    out.lambda = lambda;
    return out;
  };
  for (int it = 0; it <= options.max_iterations; ++it) {
    const Eigen::VectorXd r1 = H.selfadjointView<Eigen::Lower>() * d + g - G * lambda;
    const Eigen::VectorXd r2 = Gt * d - s - r;
    const double mu = m > 0 ? lambda.dot(s) / static_cast<double>(m) : 0.0;
    if (met(r1, r2, mu, 1)) return finish(QpStatus::converged);
    if (it == options.max_iterations) return finish(QpStatus::not_converged);
    ++out.iterations;
    const Eigen::VectorXd w = lambda.cwiseQuotient(s);
    chol.factorize(gram.set_weights(w));
    if (chol.info() != Eigen::Success)
      return finish(met(r1, r2, mu, kUsable) ? QpStatus::converged : QpStatus::not_positive_definite);
    // One Newton solve for the complementarity target r3 (λ∘s → r3 + λ∘s).
    auto newton = [&](const Eigen::VectorXd& r3, Eigen::VectorXd& dd, Eigen::VectorXd& dl, Eigen::VectorXd& ds) {
      dd = chol.solve(-r1 + G * (r3.cwiseQuotient(s) - w.cwiseProduct(r2)));
      ds = Gt * dd + r2;
      dl = (r3 - lambda.cwiseProduct(ds)).cwiseQuotient(s);
    };
    Eigen::VectorXd dd, dl, ds;
    newton(-lambda.cwiseProduct(s), dd, dl, ds);  // predictor (affine scaling)
    const double a_aff = std::min(boundary_step(lambda, dl), boundary_step(s, ds));
    const double mu_aff = m > 0 ? (lambda + a_aff * dl).dot(s + a_aff * ds) / static_cast<double>(m) : 0.0;
    const double sigma = mu > 0 ? std::pow(mu_aff / mu, 3) : 0.0;
    newton(Eigen::VectorXd::Constant(m, sigma * mu) - lambda.cwiseProduct(s) - dl.cwiseProduct(ds), dd, dl,
           ds);  // corrector with Mehrotra's centring
    if (!dd.allFinite() || !dl.allFinite() || !ds.allFinite())
      return finish(met(r1, r2, mu, kUsable) ? QpStatus::converged : QpStatus::not_converged);
    const double a = std::min(1.0, 0.995 * std::min(boundary_step(lambda, dl), boundary_step(s, ds)));
    d += a * dd;
    lambda += a * dl;
    s += a * ds;
  }
  return finish(QpStatus::not_converged);
}

}  // namespace taut::tighten
