#pragma once
// Walker's knot inflation (§4.7, Algorithm 3): raise the proximity penalty where the global
// radius of curvature ρ_G is smallest, by a nodal weight f in J̃_p = ∫ f Q_p ds (69), and
// re-minimize J_b + η J̃_p (71) at fixed local lengths; a step of f is accepted when min ρ_G grows,
// and halved otherwise, until it falls below a tolerance. Walker's rope-length is |Σ| / min ρ_G.

#include <functional>
#include <string>

#include "taut/fem/p2_curve.hpp"
#include "taut/sqp/adsorb.hpp"

namespace taut::sqp {

struct InflateOptions {
  /// Tube radius d of the penalty and its weight η (Walker §5.2: 0.5 and 10).
  double thickness = 0.5;
  double eta = 10.0;
  /// First step γ₀ of f in each outer iteration, and the tolerance TOL that ends the algorithm
  /// when γ falls below it (Algorithm 3: 0.1 and 1e-5).
  double gamma0 = 0.1;
  double tolerance = 1e-5;
  int max_outer_iterations = 1000;
  /// The inner minimizations (steps, Armijo, stall rule, iteration limit); their thickness is
  /// `thickness`. Inflation presses the tube into itself on purpose (d is above the thickness the
  /// knot can have), so there are no hard contacts: the penalty is the method. Every inner step
  /// is certified free of strand passages (isotopy_samples 4), so the knot type is kept.
  AdsorbOptions inner = [] {
    AdsorbOptions o;
    o.hard_contact = false;
    o.isotopy_samples = 4;
    return o;
  }();

  void validate() const;
  std::string to_string() const;
};

/// One outer iteration of Algorithm 3 (iteration 0: the first minimization with f = 1).
struct InflateIteration {
  int outer = 0;
  int inner_iterations = 0;  ///< of the accepted minimization
  double ropelength = 0;     ///< |Σ| / min ρ_G
  double rho_min = 0, rho_spread = 0;  ///< min ρ_G and max − min ρ_G
  double gamma = 0;          ///< the accepted step of f
  const fem::P2Curve* curve = nullptr;  ///< the accepted curve
};

enum class InflateTermination { converged, max_iterations, interrupted };
const char* termination_name(InflateTermination t);

struct InflateSummary {
  InflateTermination termination = InflateTermination::max_iterations;
  double ropelength_initial = 0, ropelength_final = 0;
  double rho_g_min = 0, rho_g_spread = 0;
  double length = 0;
  int outer_iterations = 0;
  long inner_iterations = 0;  ///< all inner minimizations, accepted or not
  Eigen::VectorXd f;          ///< the final weight at each node
  Eigen::VectorXd rho_g;      ///< ρ_G at each node at the end
};

/// Return false to stop.
using InflateProgress = std::function<bool(const InflateIteration&)>;

/// ω of (72): the C¹ piecewise-cubic Hermite map through (m, 1), (0.9m + 0.1M, 1),
/// (0.7m + 0.3M, 0), (M, 0) with zero slopes (1 below m, 0 above M; 1 when M = m).
double inflation_weight(double rho, double m, double big_m);

/// Runs Algorithm 3 on a closed curve (changed in place). Throws std::invalid_argument for open
/// curves and bad options.
InflateSummary inflate(fem::P2Curve& curve, const InflateOptions& options, const InflateProgress& progress = {});

/// Walker's trefoil (82): 0.5 (sin 2πt + 2 sin 4πt, cos 2πt − 2 cos 4πt, −sin 6πt), with its
/// element ends at t = (k + phase) / elements (phase in [0, 1): where the nodes sit on the curve).
fem::P2Curve walker_trefoil(int elements = 200, double phase = 0);

}  // namespace taut::sqp
