#include "taut/tighten/correction.hpp"

#include <cmath>
#include <stdexcept>

#include "taut/geom/segment_distance.hpp"
#include "taut/thickness/minrad.hpp"
#include "taut/tighten/rigidity.hpp"
#include "quiet_cholesky.hpp"

namespace taut::tighten {
namespace {

using SpMat = Eigen::SparseMatrix<double>;

// Wanted increase of each constraint, in the units of the rigidity matrix columns (-grad d/2
// and -grad MinRad): those below the target go up to it, the rest stay (A^T W = -increase).
Eigen::VectorXd wanted_increase(const thickness::ThicknessReport& r, double tau, double target) {
  Eigen::VectorXd c(static_cast<long>(r.struts.size() + r.kinks.size()));
  long i = 0;
  for (const auto& s : r.struts) c[i++] = std::max(target - s.distance / 2, 0.0);
  for (const auto& k : r.kinks) c[i++] = std::max(tau * target - k.minrad, 0.0);
  return c;
}

// Flattened-layout indices of the vertices the constraint in column `column` depends on.
std::vector<int> constraint_vertices(const geom::Link& link, const std::vector<int>& offsets,
                                     const thickness::ThicknessReport& r, size_t column) {
  if (column < r.struts.size()) {
    const auto v = strut_vertices(link, offsets, r.struts[column]);
    return {v.begin(), v.end()};
  }
  const auto v = kink_vertices(link, offsets, r.kinks[column - r.struts.size()]);
  return {v.begin(), v.end()};
}

// The constraints below the target and every constraint sharing a vertex with one of them (held
// in place): the only ones a minimum-norm correction of the short ones can disturb at first order.
// Far-away contacts stay out of the system, which keeps it small.
thickness::ThicknessReport local_system(const geom::Link& link, const thickness::ThicknessReport& r,
                                        const Eigen::VectorXd& increase) {
  const std::vector<int> offsets = vertex_offsets(link);
  std::vector<char> touched(static_cast<size_t>(offsets.back()), 0);
  const size_t columns = r.struts.size() + r.kinks.size();
  for (size_t c = 0; c < columns; ++c)
    if (increase[static_cast<long>(c)] > 0)
      for (const int v : constraint_vertices(link, offsets, r, c)) touched[v] = 1;
  thickness::ThicknessReport local;
  for (size_t c = 0; c < columns; ++c) {
    bool near = false;
    for (const int v : constraint_vertices(link, offsets, r, c)) near = near || touched[v];
    if (!near) continue;
    if (c < r.struts.size())
      local.struts.push_back(r.struts[c]);
    else
      local.kinks.push_back(r.kinks[c - r.struts.size()]);
  }
  return local;
}

double shortfall(const thickness::ThicknessReport& r, double tau, double target) {
  return std::max(target - thickness::stiff_thickness(r, tau), 0.0) / target;
}

// Minimum-norm W with A^T W = rhs, through the regularised normal equations of unit columns.
bool minimum_norm_solution(const SpMat& A, const Eigen::VectorXd& rhs, double mu,
                           Eigen::VectorXd& W) {
  const Eigen::VectorXd inverse_norm = unit_column_scale(A);
  const SpMat unit = A * inverse_norm.asDiagonal();
  SpMat M = SpMat(unit.transpose()) * unit;
  for (int c = 0; c < M.cols(); ++c) M.coeffRef(c, c) += mu;
  QuietCholesky chol;
  chol.compute(M);
  if (chol.info() != Eigen::Success) return false;
  const Eigen::VectorXd y = chol.solve(inverse_norm.cwiseProduct(rhs));
  if (chol.info() != Eigen::Success || !y.allFinite()) return false;
  W = unit * y;
  return W.allFinite();
}

// How far a loaded constraint is below the target on `link` (value - target, at most 0): those
// above it are held where they are, so that pulling them in does not push their neighbours out.
double drift(const geom::Link& link, const StepSystem& sys, int column, double tau,
             double target) {
  const int strut_count = static_cast<int>(sys.struts->size());
  if (column < strut_count) {
    const auto& s = (*sys.struts)[column];
    const auto& a = link.components[s.comp_a];
    const auto& b = link.components[s.comp_b];
    const auto sp = geom::closest_points(a.vertex(s.edge_a), a.vertex(a.edge_end(s.edge_a)),
                                         b.vertex(s.edge_b), b.vertex(b.edge_end(s.edge_b)));
    return std::min(sp.distance / 2 - target, 0.0);
  }
  const auto& k = (*sys.kinks)[column - strut_count];
  const auto& c = link.components[k.component];
  const int n = c.vertex_count();
  const auto prev = c.vertex((k.vertex + n - 1) % n);
  const auto next = c.vertex((k.vertex + 1) % n);
  const double m = k.side > 0 ? thickness::minrad_plus(prev, c.vertex(k.vertex), next)
                              : thickness::minrad_minus(prev, c.vertex(k.vertex), next);
  return std::min(m - tau * target, 0.0);
}

}  // namespace

int chord_correction(geom::Link& link, const StepSystem& system, double tau, double target,
                     int max_iterations, double tolerance) {
  if (!system.nnls || !system.nnls->factor) return 0;
  const auto& F = system.nnls->factor->free();
  const auto& D = system.nnls->column_scale;
  const Eigen::SparseMatrix<double>& A = *system.A;
  int done = 0;
  for (int it = 0; it < max_iterations; ++it) {
    // A^T W = drift moves each constraint by -drift; in unit columns (A D)^T W = D drift.
    Eigen::VectorXd rhs(static_cast<long>(F.size()));
    double worst = 0;
    for (size_t k = 0; k < F.size(); ++k) {
      const double d = drift(link, system, F[k], tau, target);
      worst = std::max(worst, std::abs(d));
      rhs[static_cast<long>(k)] = D[F[k]] * d;
    }
    if (worst <= tolerance * target) break;
    Eigen::VectorXd y;
    if (!system.nnls->factor->solve(rhs, y)) break;
    Eigen::VectorXd W = Eigen::VectorXd::Zero(A.rows());
    for (size_t k = 0; k < F.size(); ++k) W += A.col(F[k]) * (D[F[k]] * y[static_cast<long>(k)]);
    unflatten(flatten(link) + W, link);
    ++done;
  }
  return done;
}

void CorrectionOptions::validate() const {
  if (!(target > 0) || !std::isfinite(target))
    throw std::invalid_argument("CorrectionOptions.target must be positive");
  if (!(contact_tolerance >= 0) || !(contact_tolerance < 0.1))
    throw std::invalid_argument("CorrectionOptions.contact_tolerance must be in [0, 0.1)");
  if (!(kink_tolerance < 1) || std::isnan(kink_tolerance))
    throw std::invalid_argument("CorrectionOptions.kink_tolerance must be below 1 (negative: contact_tolerance)");
  if (max_iterations < 1) throw std::invalid_argument("CorrectionOptions.max_iterations >= 1");
  if (!(tolerance >= 0)) throw std::invalid_argument("CorrectionOptions.tolerance must be >= 0");
  if (!(regularization > 0) || !(regularization < 1))
    throw std::invalid_argument("CorrectionOptions.regularization must be in (0, 1)");
}

CorrectionResult newton_correction(geom::Link& link, double tau, const CorrectionOptions& options,
                                   const thickness::ThicknessReport* measured) {
  options.validate();
  thickness::ThicknessOptions measure;
  measure.tau = tau;
  measure.tolerance = options.contact_tolerance;
  measure.kink_tolerance = options.kink_tolerance;
  measure.contact_radius = options.target;
  measure.rho_g = false;
  CorrectionResult result;
  result.report = measured ? *measured : thickness::measure_thickness(link, measure);
  result.error_before = result.error_after = shortfall(result.report, tau, options.target);
  geom::Link best = link;
  for (int it = 0; it < options.max_iterations; ++it) {
    if (result.error_after <= options.tolerance || result.report.self_intersection) break;
    const auto local =
        local_system(link, result.report, wanted_increase(result.report, tau, options.target));
    const SpMat A = rigidity_matrix(link, local.struts, local.kinks);
    Eigen::VectorXd W;
    if (!minimum_norm_solution(A, -wanted_increase(local, tau, options.target),
                               options.regularization, W)) {
      result.failure = "the sparse Cholesky factorisation of A^T A failed";
      break;
    }
    unflatten(flatten(link) + W, link);
    ++result.iterations;
    auto report = thickness::measure_thickness(link, measure);
    const double error = shortfall(report, tau, options.target);
    if (!(error < result.error_after)) {
      if (it == 0) result.failure = "the Newton step did not reduce the error";
      break;  // rounding level reached, or a bad step: keep the best polygon so far
    }
    result.error_after = error;
    result.report = std::move(report);
    best = link;
  }
  link = std::move(best);
  result.ok = result.error_after < result.error_before || result.error_before <= options.tolerance;
  return result;
}

}  // namespace taut::tighten
