#include "taut/sqp/inflate.hpp"

#include <cmath>
#include <fmt/format.h>
#include <stdexcept>

#include "taut/fem/global_curvature.hpp"

namespace taut::sqp {

void InflateOptions::validate() const {
  if (!(thickness > 0) || !std::isfinite(thickness)) throw std::invalid_argument("InflateOptions.thickness must be positive and finite");
  if (!(eta > 0) || !std::isfinite(eta)) throw std::invalid_argument("InflateOptions.eta must be positive and finite");
  if (!(gamma0 > 0) || !std::isfinite(gamma0)) throw std::invalid_argument("InflateOptions.gamma0 must be positive and finite");
  if (!(tolerance > 0) || !(tolerance <= gamma0)) throw std::invalid_argument("InflateOptions.tolerance must lie in (0, gamma0]");
  if (max_outer_iterations < 0) throw std::invalid_argument("InflateOptions.max_outer_iterations must be >= 0");
  AdsorbOptions o = inner;
  o.thickness = thickness;
  o.validate();
}

std::string InflateOptions::to_string() const {
  return fmt::format("thickness={} eta={} gamma0={} tolerance={} max_outer_iterations={} inner: {}", thickness, eta,
                     gamma0, tolerance, max_outer_iterations, inner.to_string());
}

const char* termination_name(InflateTermination t) {
  switch (t) {
    case InflateTermination::converged: return "converged";
    case InflateTermination::max_iterations: return "max_iterations";
    case InflateTermination::interrupted: return "interrupted";
  }
  return "unknown";
}

double inflation_weight(double rho, double m, double big_m) {
  if (!(big_m > m)) return 1.0;
  const double xs[4] = {m, 0.9 * m + 0.1 * big_m, 0.7 * m + 0.3 * big_m, big_m};
  const double ys[4] = {1, 1, 0, 0};
  if (rho <= xs[0]) return ys[0];
  if (rho >= xs[3]) return ys[3];
  int k = 0;
  while (rho > xs[k + 1]) ++k;
  const double u = (rho - xs[k]) / (xs[k + 1] - xs[k]);
  // Cubic Hermite with zero end slopes: y_k + (y_{k+1} − y_k)(3u² − 2u³).
  return ys[k] + (ys[k + 1] - ys[k]) * u * u * (3 - 2 * u);
}

fem::P2Curve walker_trefoil(int elements, double phase) {
  if (!(phase >= 0 && phase < 1)) throw std::invalid_argument("walker_trefoil: phase must lie in [0, 1)");
  const double shift = phase / elements;
  return fem::interpolate([shift](double t) {
    const double u = 2 * M_PI * (t + shift);
    return fem::Vec3(0.5 * (std::sin(u) + 2 * std::sin(2 * u)), 0.5 * (std::cos(u) - 2 * std::cos(2 * u)),
                     -0.5 * std::sin(3 * u));
  }, elements, true);
}

namespace {

struct Shape {
  fem::P2Curve curve;
  Eigen::VectorXd rho;
  double min() const { return rho.minCoeff(); }
  double spread() const { return rho.maxCoeff() - rho.minCoeff(); }
};

}  // namespace

InflateSummary inflate(fem::P2Curve& curve, const InflateOptions& options, const InflateProgress& progress) {
  options.validate();
  if (!curve.closed) throw std::invalid_argument("inflate: the curve must be closed (a knot)");
  if (!curve.x.allFinite()) throw std::invalid_argument("inflate: the curve has non-finite coordinates");
  AdsorbOptions inner = options.inner;
  inner.thickness = options.thickness;
  const Eigen::VectorXd reference = fem::element_lengths(curve);
  const double length = reference.sum();
  InflateSummary sum;
  sum.length = length;
  Eigen::VectorXd f = Eigen::VectorXd::Ones(curve.node_count());

  auto minimize = [&](fem::P2Curve& c, const Eigen::VectorXd& weights) {
    const RelaxSummary r = relax(c, reference, inner, options.eta, &weights);
    sum.inner_iterations += r.iterations;
    return r.iterations;
  };
  // Σ⁰ minimizes (71) with f = 1.
  Shape current{curve, {}};
  int inner_iterations = minimize(current.curve, f);
  current.rho = fem::global_radius_of_curvature(current.curve);
  sum.ropelength_initial = length / current.min();
  auto report = [&](int outer, int inner_its, double gamma) {
    const InflateIteration it{outer,          inner_its, length / current.min(), current.min(), current.spread(),
                              gamma,          &current.curve};
    return !progress || progress(it);
  };
  bool stop = !report(0, inner_iterations, 0);
  sum.termination = InflateTermination::converged;
  for (int k = 0; !stop; ++k) {
    if (k >= options.max_outer_iterations) {
      sum.termination = InflateTermination::max_iterations;
      break;
    }
    Eigen::VectorXd delta(f.size());
    const double m = current.min(), big_m = current.rho.maxCoeff();
    for (int i = 0; i < f.size(); ++i) delta[i] = inflation_weight(current.rho[i], m, big_m);
    bool accepted = false;
    for (double gamma = options.gamma0; gamma >= options.tolerance; gamma /= 2) {
      const Eigen::VectorXd trial_f = f + gamma * delta;
      Shape trial{current.curve, {}};
      const int its = minimize(trial.curve, trial_f);
      trial.rho = fem::global_radius_of_curvature(trial.curve);
      if (trial.min() > current.min()) {
        current = std::move(trial);
        f = trial_f;
        accepted = true;
        sum.outer_iterations = k + 1;
        stop = !report(k + 1, its, gamma);
        break;
      }
    }
    if (!accepted) break;  // γ fell below TOL: Algorithm 3's end
    if (stop) sum.termination = InflateTermination::interrupted;
  }
  curve = current.curve;
  sum.ropelength_final = length / current.min();
  sum.rho_g_min = current.min();
  sum.rho_g_spread = current.spread();
  sum.f = f;
  sum.rho_g = current.rho;
  return sum;
}

}  // namespace taut::sqp
