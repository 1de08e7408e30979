#include "taut/sqp/adsorb.hpp"

#include <Eigen/UmfPackSupport>

#include <cmath>
#include <algorithm>
#include <deque>
#include <limits>
#include <fmt/format.h>
#include <optional>
#include <stdexcept>

#include "taut/fem/bending.hpp"
#include "taut/fem/constraints.hpp"
#include "taut/fem/proximity.hpp"
#include "taut/sqp/trial_lu.hpp"
#include "contact_step.hpp"
#include "saddle_system.hpp"
#include "taut/thickness/critical_pairs.hpp"
#include "taut/topology/isotopy.hpp"

namespace taut::sqp {

using fem::P2Curve;
using fem::SparseMatrix;
using Eigen::VectorXd;

void AdsorbOptions::validate() const {
  auto positive = [](double v, const char* name) {
    if (!(v > 0) || !std::isfinite(v)) throw std::invalid_argument(fmt::format("AdsorbOptions.{} must be positive and finite", name));
  };
  auto non_negative = [](double v, const char* name) {
    if (!(v >= 0) || !std::isfinite(v)) throw std::invalid_argument(fmt::format("AdsorbOptions.{} must be non-negative and finite", name));
  };
  positive(thickness, "thickness");
  non_negative(eta_pre, "eta_pre");
  non_negative(eta, "eta");
  non_negative(eta_phi, "eta_phi");
  positive(eps0, "eps0");
  positive(beta_max, "beta_max");
  positive(beta_min, "beta_min");
  positive(pre_tolerance, "pre_tolerance");
  positive(max_displacement, "max_displacement");
  positive(max_start_distance, "max_start_distance");
  if (!(max_overlap >= 0 && max_overlap < 1)) throw std::invalid_argument("AdsorbOptions.max_overlap must lie in [0, 1)");
  if (!(guard_contact >= 0 && guard_contact < 1)) throw std::invalid_argument("AdsorbOptions.guard_contact must lie in [0, 1)");
  if (!(momentum >= 0 && momentum < 1)) throw std::invalid_argument("AdsorbOptions.momentum must lie in [0, 1)");
  non_negative(max_margin, "max_margin");
  non_negative(stall_tolerance, "stall_tolerance");
  non_negative(pre_stall_tolerance, "pre_stall_tolerance");
  positive(constraint_tolerance, "constraint_tolerance");
  if (!(xi > 0 && xi < 1)) throw std::invalid_argument("AdsorbOptions.xi must lie in (0, 1)");
  non_negative(pre_beta_max, "pre_beta_max");
  if (beta_min > beta_max || (pre_beta_max > 0 && beta_min > pre_beta_max)) throw std::invalid_argument("AdsorbOptions.beta_min must not exceed beta_max");
  if (max_pre_iterations < 0) throw std::invalid_argument("AdsorbOptions.max_pre_iterations must be >= 0");
  if (max_iterations < 0) throw std::invalid_argument("AdsorbOptions.max_iterations must be >= 0");
  if (zeta_reset < 1) throw std::invalid_argument("AdsorbOptions.zeta_reset must be >= 1");
  if (stall_window < 1) throw std::invalid_argument("AdsorbOptions.stall_window must be >= 1");
  if (isotopy_samples < 0) throw std::invalid_argument("AdsorbOptions.isotopy_samples must be >= 0");
  if (crawl_window < 0) throw std::invalid_argument("AdsorbOptions.crawl_window must be >= 0");
  if (!(crawl_step_ratio >= 1) || !std::isfinite(crawl_step_ratio))
    throw std::invalid_argument("AdsorbOptions.crawl_step_ratio must be finite and >= 1");
}

std::string AdsorbOptions::to_string() const {
  return fmt::format(
      "thickness={} eta_pre={} eta={} eta_phi={} eps0={} xi={} beta_max={} pre_beta_max={} beta_min={} "
      "walker_sensitivity={} exact_bending_gradient={} max_displacement={} newton_constraints={} pre_tolerance={} pull_far_end={} max_pre_iterations={} max_iterations={} zeta_reset={} "
      "stall_tolerance={} pre_stall_tolerance={} stall_window={} crawl_window={} crawl_step_ratio={} constraint_tolerance={} max_overlap={} max_margin={} "
      "final_projection={} hard_contact={} contact_after_penalty={} guard_contact={} momentum={} isotopy_samples={}",
      thickness, eta_pre, eta, eta_phi, eps0, xi, beta_max, pre_beta_max, beta_min, walker_sensitivity, exact_bending_gradient, max_displacement, newton_constraints, pre_tolerance, pull_far_end,
      max_pre_iterations, max_iterations, zeta_reset, stall_tolerance, pre_stall_tolerance, stall_window,
      crawl_window, crawl_step_ratio, constraint_tolerance, max_overlap, max_margin, final_projection, hard_contact, contact_after_penalty, guard_contact, momentum, isotopy_samples);
}

const char* termination_name(AdsorbTermination t) {
  switch (t) {
    case AdsorbTermination::converged: return "converged";
    case AdsorbTermination::step_too_small: return "step_too_small";
    case AdsorbTermination::max_iterations: return "max_iterations";
    case AdsorbTermination::interrupted: return "interrupted";
    case AdsorbTermination::solver_failed: return "solver_failed";
    case AdsorbTermination::not_near_surface: return "not_near_surface";
  }
  return "unknown";
}

namespace {

// The energies and constraint residuals of one curve.
struct State {
  double bending = 0, proximity = 0, attraction = 0;
  VectorXd kappa, proximity_gradient, attraction_gradient;
  VectorXd b, c;  // residuals per element
};

// Stage 0: no surface (knot inflation); 1: pre-adsorption with J_φ; 2: attached to Γ.
State evaluate(const P2Curve& curve, const surface::Surface* surface, const AdsorbOptions& o,
               const VectorXd& reference, int stage, bool gradients, double penalty_thickness = 0,
               const VectorXd* weights = nullptr) {
  State s;
  const SparseMatrix mass = fem::scalar_mass(curve);
  s.kappa = fem::weak_curvature(curve, mass);
  s.bending = fem::bending_energy(mass, s.kappa);
  fem::ProximityResult prox =
      fem::proximity(curve, penalty_thickness > 0 ? penalty_thickness : o.thickness, gradients, weights,
                     o.walker_sensitivity ? fem::ProximityGradient::walker : fem::ProximityGradient::exact);
  s.proximity = prox.energy;
  if (gradients) s.proximity_gradient = std::move(prox.gradient);
  if (stage == 1) {
    if (gradients) s.attraction_gradient = VectorXd::Zero(curve.x.size());
    s.attraction = fem::surface_attraction(curve, *surface, o.eps0, gradients ? &s.attraction_gradient : nullptr);
  } else if (stage == 2) {
    s.c = fem::surface_constraint(curve, *surface, false).values;
  }
  s.b = fem::element_lengths(curve) - reference;
  return s;
}

double max_node_speed(const VectorXd& v) {
  double m = 0;
  for (int i = 0; i < v.size() / 3; ++i) m = std::max(m, v.segment<3>(3 * i).norm());
  return m;
}

double max_node_distance(const P2Curve& curve, const surface::Surface& surface) {
  double m = 0;
  for (int i = 0; i < curve.node_count(); ++i) m = std::max(m, std::abs(surface.signed_distance(curve.node(i)).value));
  return m;
}

// Whether every node lies within `tolerance` of the surface. The exact distance is a projection
// per node, so the scan stops at the first node outside, and starts at the last one found (the
// nodes still off the surface change little from one iteration to the next).
bool nodes_within(const P2Curve& curve, const surface::Surface& surface, double tolerance, int& start) {
  const int n = curve.node_count();
  for (int k = 0; k < n; ++k) {
    const int i = (start + k) % n;
    if (!(std::abs(surface.signed_distance(curve.node(i)).value) <= tolerance)) {
      start = i;
      return false;
    }
  }
  return true;
}

AdsorbIteration report(int stage, int iteration, const State& s, double step, double zeta, const P2Curve& curve) {
  AdsorbIteration r;
  r.curve = &curve;
  r.stage = stage;
  r.iteration = iteration;
  r.bending = s.bending;
  r.proximity = s.proximity;
  r.attraction = s.attraction;
  r.b_inf = fem::linf_norm(s.b);
  r.c_inf = s.c.size() ? fem::linf_norm(s.c) : 0.0;
  r.step = step;
  r.zeta = zeta;
  return r;
}

// Heavy-ball memory of one schedule step (AdsorbOptions::momentum): `fraction` times the last
// accepted displacement, with the node of a prescribed velocity left out (it moves as prescribed).
struct Momentum {
  double fraction = 0;
  VectorXd term;  // empty until a step has been accepted
};

// One iteration's merit line search (Algorithm 2), shared by both steps. The merit is
// energy + ζ ‖residuals‖₁; the predicted change of a step with displacement β V_e + t V_c
// (t = 1 for Newton steps, β for Walker's) is β δE(V_e) + t δE(V_c) − ζ ‖residuals‖₁ (60), and ζ
// is raised to the multipliers' size (Algorithm 2, line 6). Where the prediction is not a decrease
// (δE uses the explicit curvature, the step the semi-implicit one), plain decrease is asked for.
// The pairs of one iteration and the pairs that pushed in the last trial (where the next starts).
struct Contacts {
  ContactRows rows;
  ActivePairs active;
};

struct LineSearch {
  const AdsorbOptions& o;
  int stage;
  const surface::Surface* surface;
  const VectorXd& reference;
  double step_bound;
  std::function<double(const State&)> energy;
  double penalty_thickness = 0;
  const VectorXd* weights = nullptr;
  Contacts* contacts = nullptr;  // hard self-contact (or the guard), when on
  const std::atomic<bool>* stop = nullptr;  // checked before every trial step
  Momentum* momentum = nullptr;  // with momentum: added to the first trial, updated on acceptance
  double residual_l1(const State& s) const {
    return fem::l1_norm(s.b) + (stage == 2 ? fem::l1_norm(s.c) : 0.0);
  }
};

enum class SearchResult { accepted, step_too_small, solver_failed, interrupted };

Forcing forcing(const P2Curve& curve, const State& s, const AdsorbOptions& o, VectorXd explicit_part,
                SystemAssembly& assembly) {
  const SparseMatrix& bend = assembly.bending.assemble(curve);
  const VectorXd semi_implicit = bend * s.kappa;
  if (o.exact_bending_gradient) explicit_part += fem::bending_gradient(curve, s.kappa) - semi_implicit;
  VectorXd gradient = semi_implicit + explicit_part;
  return {std::move(explicit_part), std::move(gradient), &bend};
}

// "The energy no longer moves": over the last `window` accepted iterations it varied by at most
// `tolerance` relative to its size.
class StallDetector {
 public:
  StallDetector(double tolerance, int window) : tolerance_(tolerance), window_(window) {}
  bool stalled(double energy) {
    values_.push_back(energy);
    if (static_cast<int>(values_.size()) > window_) values_.pop_front();
    if (tolerance_ <= 0 || static_cast<int>(values_.size()) < window_) return false;
    const auto [lo, hi] = std::minmax_element(values_.begin(), values_.end());
    return *hi - *lo <= tolerance_ * std::abs(*hi);
  }
  void clear() { values_.clear(); }

 private:
  double tolerance_;
  int window_;
  std::deque<double> values_;
};

// Whether the linear motion from one curve to the other is certified free of strand passages:
// the curves themselves, not only their polygons through `per_element` samples per element. The
// samples and each element's x'' move linearly with the nodes, so along the way every arc stays
// within eps (the larger chord_deviation_bound of the two ends) of its chord; the polygon's motion
// keeping non-adjacent chords (and the fold distances) more than 2 eps apart keeps their arcs
// apart.
bool isotopic(const P2Curve& from, const P2Curve& to, int per_element) {
  geom::Link a, b;
  a.components.push_back(fem::sample(from, per_element));
  b.components.push_back(fem::sample(to, per_element));
  topology::IsotopyOptions options;
  options.margin =
      2 * std::max(fem::chord_deviation_bound(from, per_element), fem::chord_deviation_bound(to, per_element));
  return topology::certify_isotopy(a, b, options).certified;
}

SearchResult search(const LineSearch& ls, P2Curve& curve, State& s, TrialSolver& solver,
                    const VectorXd& gradient, double& beta, double& zeta, long& factorizations) {
  const double e0 = ls.energy(s), l0 = ls.residual_l1(s);
  const double first_beta = beta;
  const bool with_contacts = ls.contacts && !ls.contacts->rows.empty();
  const double violation0 = with_contacts ? ls.contacts->rows.violation(curve) : 0.0;
  // A trial with momentum that is refused is tried again at the same β without it (the
  // factorization is reused) before β is halved.
  bool momentum_trial = ls.momentum && ls.momentum->term.size() == curve.x.size();
  std::optional<Solution> sol;
  double solved_beta = -1;
  std::optional<PairResponses> responses;  // of the factorization at solved_beta
  for (bool first = true;; first = false) {
    if (!first) {
      if (momentum_trial) momentum_trial = false;
      else beta /= 2;
    }
    if (ls.stop && ls.stop->load(std::memory_order_relaxed)) return SearchResult::interrupted;
    if (beta < ls.o.beta_min) return SearchResult::step_too_small;
    if (beta != solved_beta) {
      sol = solver.solve(beta, factorizations);
      solved_beta = beta;
    }
    if (!sol) return SearchResult::solver_failed;
    // Newton steps take the whole correction unless it alone would exceed the step bound (near
    // dependent constraints make it large): then a fraction of it.
    double t = ls.o.newton_constraints
                   ? std::min(1.0, 0.5 * ls.step_bound / std::max(max_node_speed(sol->correction_velocity), 1e-300))
                   : beta;
    // With hard contacts a rejected step also shortens the correction (damped Newton): pressed
    // strands cannot follow a whole correction that drives them into each other.
    if (ls.o.newton_constraints && with_contacts) t *= beta / first_beta;
    VectorXd displacement = beta * sol->energy_velocity + t * sol->correction_velocity;
    if (momentum_trial) displacement += ls.momentum->term;
    std::optional<ContactStep> contact;
    if (with_contacts) {
      if (!responses || responses->beta() != beta)
        responses.emplace(ls.contacts->rows, [&solver](const Eigen::MatrixXd& f) { return solver.velocity_response(f); },
                          beta, static_cast<int>(curve.x.size()));
      contact = contact_step(*responses, displacement, 0.25 * ls.step_bound, &ls.contacts->active);
      if (!contact) continue;
      displacement += contact->displacement;
    }
    if (max_node_speed(displacement) > ls.step_bound) continue;
    const double predicted_energy = gradient.dot(displacement);
    // Walker's ζ: the multipliers of the solved system (66); for Newton steps those of its energy
    // part (the correction part's grow like 1/β).
    const VectorXd p = ls.o.newton_constraints ? sol->p : VectorXd(sol->p + sol->correction_p);
    const VectorXd lambda = ls.o.newton_constraints || sol->lambda.size() == 0
                                ? sol->lambda : VectorXd(sol->lambda + sol->correction_lambda);
    double z = std::max({zeta, fem::linf_norm(p), fem::linf_norm(lambda)});
    // A Newton correction must pay for itself: ζ at least ten times the energy it costs per unit
    // of constraint error it removes (t l0; its linear prediction, the true cost is often twice).
    const double correction_cost = t * gradient.dot(sol->correction_velocity);
    if (l0 > 0 && correction_cost > 0) z = std::max(z, 10 * correction_cost / (t * l0));
    double predicted = predicted_energy - z * t * l0;  // the correction removes t of the error
    const double zc = contact ? std::max(z, contact->weight) : 0.0;
    if (contact) predicted -= zc * contact->removed;
    P2Curve trial = curve;
    trial.x += displacement;
    if (ls.o.newton_constraints && t == 1.0) {
      // Second-order correction: the constraint error the step left, removed with the same
      // factorization (otherwise the merit rejects long steps across curved constraint sets).
      const VectorXd b = fem::element_lengths(trial) - ls.reference;
      if (ls.stage == 2) {
        const VectorXd c = fem::surface_constraint(trial, *ls.surface, false).values;
        trial.x += solver.correction(b, &c);
      } else {
        trial.x += solver.correction(b, nullptr);
      }
    }
    State ts = evaluate(trial, ls.surface, ls.o, ls.reference, ls.stage, true, ls.penalty_thickness, ls.weights);
    const double contact_terms = contact ? zc * (ls.contacts->rows.violation(trial) - violation0) : 0.0;
    if (ls.energy(ts) + z * ls.residual_l1(ts) + contact_terms <= e0 + z * l0 + ls.o.xi * std::min(predicted, 0.0)) {
      // A step the merit accepts but whose motion may pass strands through each other is refused.
      if (ls.o.isotopy_samples > 0 && !isotopic(curve, trial, ls.o.isotopy_samples)) continue;
      if (ls.momentum) {
        ls.momentum->term = ls.momentum->fraction * (trial.x - curve.x);
        if (const int fixed = solver.fixed_node(); fixed >= 0) ls.momentum->term.segment(3 * fixed, 3).setZero();
      }
      curve = std::move(trial);
      s = std::move(ts);
      zeta = z;
      return SearchResult::accepted;
    }
  }
}

// The radius of the hard contacts (0: none): the tube's, or the guard's during the penalty stage.
double contact_radius(const AdsorbOptions& o) { return (o.hard_contact ? 1.0 : o.guard_contact) * o.thickness; }

AdsorbTermination termination_of(SearchResult r) {
  switch (r) {
    case SearchResult::solver_failed: return AdsorbTermination::solver_failed;
    case SearchResult::interrupted: return AdsorbTermination::interrupted;
    default: return AdsorbTermination::step_too_small;
  }
}

// Step (1): descent on J_b + η₁ J_p + η_φ J_φ with the length constraint (and the pulled far
// end). Its line search is the merit search with ‖B‖₁ only: an energy-only search accepts large
// steps that wreck the element lengths when η_φ is large.
AdsorbTermination pre_adsorb(P2Curve& curve, const surface::Surface& surface, const AdsorbOptions& o,
                             const VectorXd& reference, const AdsorbProgress& progress,
                             const std::atomic<bool>* stop, AdsorbSummary& sum) {
  LineSearch ls{o, 1, &surface, reference, o.max_displacement * o.thickness,
                [&o](const State& s) { return s.bending + o.eta_pre * s.proximity + o.eta_phi * s.attraction; }};
  ls.stop = stop;
  Contacts contacts;
  if (contact_radius(o) > 0) ls.contacts = &contacts;
  State s = evaluate(curve, &surface, o, reference, 1, true);
  TrialLU lu;
  SystemAssembly assembly;
  StallDetector stall(o.pre_stall_tolerance, o.stall_window);
  double beta = o.beta_max / 2, zeta = 0;
  Momentum momentum{o.momentum, {}};
  if (o.momentum > 0 && o.hard_contact) ls.momentum = &momentum;
  bool pulling = false;  // the far end is being pulled: the energy may stall while it travels
  int jammed = 0;        // consecutive iterations with crawling steps
  int outside = 0;  // a node not yet within the tolerance (where the next check starts)
  for (int it = 0;; ++it) {
    if (nodes_within(curve, surface, o.pre_tolerance, outside)) return AdsorbTermination::converged;
    if (it > 0 && !pulling && stall.stalled(ls.energy(s))) return AdsorbTermination::step_too_small;
    if (it >= o.max_pre_iterations) return AdsorbTermination::max_iterations;
    if (it % o.zeta_reset == 0) zeta = 0;
    const Forcing F = forcing(curve, s, o, o.eta_pre * s.proximity_gradient + o.eta_phi * s.attraction_gradient, assembly);
    Dirichlet dir;
    if (o.pull_far_end && !curve.closed) {
      const int last = curve.node_count() - 1;
      const double d0 = surface.value(curve.node(0)), d1 = surface.value(curve.node(last));
      const int far = std::abs(d0) >= std::abs(d1) ? 0 : last;
      const double d = far == 0 ? d0 : d1;
      pulling = std::abs(d) > o.pre_tolerance;
      if (pulling) {
        dir.node = far;
        dir.velocity = -(d > 0 ? 1.0 : -1.0) * surface.gradient(curve.node(far));
      }
    }
    const Linearization L = linearize(curve, F, fem::length_jacobian(curve), s.b, nullptr, nullptr, dir, assembly);
    TrialSolver solver(L, lu);
    if (ls.contacts) contacts.rows = contact_rows(curve, contact_radius(o), ls.step_bound);
    beta = std::min(2 * beta, o.beta_max);
    const SearchResult r = search(ls, curve, s, solver, F.gradient, beta, zeta, sum.factorizations);
    if (r != SearchResult::accepted) return termination_of(r);
    sum.iterations_step1 = it + 1;
    if (progress && !progress(report(1, it + 1, s, beta, zeta, curve))) return AdsorbTermination::interrupted;
    // A pulled end that only crawls is blocked (guard contacts hold it above the coil): the
    // crawl rule of step (2).
    jammed = beta <= o.beta_max / o.crawl_step_ratio ? jammed + 1 : 0;
    if (pulling && jammed >= (o.crawl_window > 0 ? o.crawl_window : o.stall_window)) return AdsorbTermination::step_too_small;
  }
}

// Step (2): Algorithm 1 with the merit line search of Algorithm 2, then overlap control. `done`
// iterations of step (2) came before (their numbering and the iteration limit go on).
AdsorbTermination merit_sqp(P2Curve& curve, const surface::Surface& surface, const AdsorbOptions& o,
                            const VectorXd& reference, const AdsorbProgress& progress,
                            const std::atomic<bool>* stop, AdsorbSummary& sum, int done = 0) {
  LineSearch ls{o, 2, &surface, reference, o.max_displacement * o.thickness,
                [&o](const State& s) { return s.bending + o.eta * s.proximity; }, o.thickness};
  sum.penalty_thickness = ls.penalty_thickness;
  ls.stop = stop;
  Contacts contacts;
  if (contact_radius(o) > 0) ls.contacts = &contacts;
  State s = evaluate(curve, &surface, o, reference, 2, true, ls.penalty_thickness);
  TrialLU lu;
  SystemAssembly assembly;
  double beta = o.beta_max / 2, zeta = 0;
  StallDetector stall(o.stall_tolerance, o.stall_window);
  StallDetector crawl(o.stall_tolerance, o.crawl_window);
  Momentum momentum{o.momentum, {}};
  if (o.momentum > 0 && o.hard_contact) ls.momentum = &momentum;
  double previous_margin = -1, previous_distance = 0;
  for (int it = 0;; ++it) {
    if (done + it >= o.max_iterations) return AdsorbTermination::max_iterations;
    if (it % o.zeta_reset == 0) zeta = 0;
    const Forcing F = forcing(curve, s, o, o.eta * s.proximity_gradient, assembly);
    const fem::ElementConstraint sc = fem::surface_constraint(curve, surface, true);
    const Linearization L = linearize(curve, F, fem::length_jacobian(curve), s.b, &sc.jacobian, &sc.values, Dirichlet{}, assembly);
    TrialSolver solver(L, lu);
    if (ls.contacts) contacts.rows = contact_rows(curve, contact_radius(o), ls.step_bound);
    beta = std::min(2 * beta, o.beta_max);
    const SearchResult r = search(ls, curve, s, solver, F.gradient, beta, zeta, sum.factorizations);
    if (r == SearchResult::solver_failed || r == SearchResult::interrupted) return termination_of(r);
    bool converged = r == SearchResult::step_too_small;
    if (!converged) {
      sum.iterations_step2 = done + it + 1;
      if (progress && !progress(report(2, done + it + 1, s, beta, zeta, curve))) return AdsorbTermination::interrupted;
      // Stalled: the energy no longer moves and the constraints hold; a crawl of tiny steps is
      // judged over a shorter window.
      const double energy = ls.energy(s);
      const bool stalled = stall.stalled(energy);
      const bool tiny = beta <= o.beta_max / o.crawl_step_ratio;
      if (!tiny) crawl.clear();
      const bool crawled = o.crawl_window > 0 && tiny && crawl.stalled(energy);
      converged = (stalled || crawled) && std::max(fem::linf_norm(s.b), fem::linf_norm(s.c)) <= o.constraint_tolerance;
    }
    if (!converged) continue;
    const double allowed = (1 - o.max_overlap) * 2 * o.thickness;
    const double distance = min_self_distance(curve);
    const double margin = ls.penalty_thickness - o.thickness;
    if (o.max_overlap == 0 || distance >= allowed || margin >= o.max_margin * o.thickness)
      return r == SearchResult::step_too_small ? AdsorbTermination::step_too_small : AdsorbTermination::converged;
    // Aim at half the allowed overlap. The rest distance grows by about 1.2 x the margin (less
    // than 2: the pressed tubes overlap more when thicker); after the first raise the measured
    // slope (secant) is used.
    const double aim = (1 - 0.5 * o.max_overlap) * 2 * o.thickness;
    double slope = 1.2;
    if (previous_margin >= 0 && margin > previous_margin && distance > previous_distance)
      slope = std::clamp((distance - previous_distance) / (margin - previous_margin), 0.3, 2.0);
    previous_margin = margin;
    previous_distance = distance;
    ls.penalty_thickness = o.thickness + std::min(o.max_margin * o.thickness, margin + (aim - distance) / slope);
    sum.penalty_thickness = ls.penalty_thickness;
    s = evaluate(curve, &surface, o, reference, 2, true, ls.penalty_thickness);
    stall.clear();
    crawl.clear();
    beta = o.beta_max / 2;
  }
}

// Minimum-norm Newton corrections onto B = 0, C = 0.
void project_onto_constraints(P2Curve& curve, const surface::Surface& surface, const VectorXd& reference,
                              AdsorbSummary& sum) {
  for (int k = 0; k < 8; ++k) {
    const VectorXd b = fem::element_lengths(curve) - reference;
    const fem::ElementConstraint sc = fem::surface_constraint(curve, surface, true);
    if (std::max(fem::linf_norm(b), fem::linf_norm(sc.values)) < 1e-14) return;
    const SparseMatrix lrows = fem::length_jacobian(curve);
    const int n3 = static_cast<int>(curve.x.size()), ne = curve.element_count();
    fem::Triplets t;
    const SparseMatrix mass = fem::vector_form(fem::scalar_mass(curve));
    for (int j = 0; j < mass.outerSize(); ++j)
      for (SparseMatrix::InnerIterator it(mass, j); it; ++it) t.emplace_back(it.row(), it.col(), it.value());
    auto rows = [&](const SparseMatrix& g, int offset) {
      for (int j = 0; j < g.outerSize(); ++j)
        for (SparseMatrix::InnerIterator it(g, j); it; ++it) {
          t.emplace_back(offset + it.row(), it.col(), it.value());
          t.emplace_back(it.col(), offset + it.row(), it.value());
        }
    };
    rows(lrows, n3);
    rows(sc.jacobian, n3 + ne);
    SparseMatrix kkt(n3 + 2 * ne, n3 + 2 * ne);
    kkt.setFromTriplets(t.begin(), t.end());
    VectorXd rhs = VectorXd::Zero(n3 + 2 * ne);
    rhs.segment(n3, ne) = -b;
    rhs.segment(n3 + ne, ne) = -sc.values;
    Eigen::UmfPackLU<SparseMatrix> lu(kkt);
    ++sum.factorizations;
    if (lu.info() != Eigen::Success) return;
    const VectorXd z = lu.solve(rhs);
    if (!z.allFinite()) return;
    curve.x += z.head(n3);
  }
}

}  // namespace

RelaxSummary relax(P2Curve& curve, const VectorXd& reference, const AdsorbOptions& o, double eta,
                   const VectorXd* weights, const AdsorbProgress& progress) {
  o.validate();
  if (reference.size() != curve.element_count())
    throw std::invalid_argument("relax: one reference length per element");
  RelaxSummary sum;
  LineSearch ls{o, 0, nullptr, reference, o.max_displacement * o.thickness,
                [eta](const State& s) { return s.bending + eta * s.proximity; }};
  ls.weights = weights;
  State s = evaluate(curve, nullptr, o, reference, 0, true, 0, weights);
  TrialLU lu;
  SystemAssembly assembly;
  StallDetector stall(o.stall_tolerance, o.stall_window);
  double beta = o.beta_max / 2, zeta = 0;
  for (int it = 0;; ++it) {
    if (it > 0 && stall.stalled(ls.energy(s))) {
      sum.termination = AdsorbTermination::converged;
      break;
    }
    if (it >= o.max_iterations) {
      sum.termination = AdsorbTermination::max_iterations;
      break;
    }
    if (it % o.zeta_reset == 0) zeta = 0;
    const Forcing F = forcing(curve, s, o, eta * s.proximity_gradient, assembly);
    const Linearization L = linearize(curve, F, fem::length_jacobian(curve), s.b, nullptr, nullptr, Dirichlet{}, assembly);
    TrialSolver solver(L, lu);
    beta = std::min(2 * beta, o.beta_max);
    const SearchResult r = search(ls, curve, s, solver, F.gradient, beta, zeta, sum.factorizations);
    if (r != SearchResult::accepted) {
      sum.termination = termination_of(r);
      break;
    }
    sum.iterations = it + 1;
    if (progress && !progress(report(0, it + 1, s, beta, zeta, curve))) {
      sum.termination = AdsorbTermination::interrupted;
      break;
    }
  }
  sum.energy = ls.energy(s);
  sum.b_inf = fem::linf_norm(s.b);
  return sum;
}

double min_self_distance(const P2Curve& curve) {
  geom::Link link;
  // 8 samples per element on coarse meshes, fewer on fine ones (about 4000 points at least).
  link.components.push_back(fem::sample(curve, std::clamp(4000 / std::max(curve.element_count(), 1), 2, 8)));
  const geom::EdgeTree tree(link);
  const thickness::ArcData arcs(link);
  const auto pair = thickness::shortest_critical_pair(link, tree, arcs);
  return pair ? pair->distance : std::numeric_limits<double>::infinity();
}

AdsorbSummary adsorb(P2Curve& curve, const surface::Surface& surface, const AdsorbOptions& options,
                     const AdsorbProgress& progress, const std::atomic<bool>* stop) {
  options.validate();
  if (!curve.x.allFinite()) throw std::invalid_argument("adsorb: the curve has non-finite coordinates");
  AdsorbSummary sum;
  const VectorXd reference = fem::element_lengths(curve);
  AdsorbOptions pre = options;
  if (options.pre_beta_max > 0) pre.beta_max = options.pre_beta_max;
  sum.pre_termination = pre_adsorb(curve, surface, pre, reference, progress, stop, sum);
  sum.pre_phi_max = max_node_distance(curve, surface);
  if (sum.pre_termination == AdsorbTermination::interrupted || sum.pre_termination == AdsorbTermination::solver_failed) {
    sum.termination = sum.pre_termination;
  } else if (!(sum.pre_phi_max <= options.max_start_distance)) {
    sum.termination = AdsorbTermination::not_near_surface;
    return sum;
  } else {
    sum.termination = merit_sqp(curve, surface, options, reference, progress, stop, sum);
    const bool ended = sum.termination == AdsorbTermination::converged || sum.termination == AdsorbTermination::step_too_small;
    if (options.contact_after_penalty && !options.hard_contact && ended) {
      AdsorbOptions hard = options;
      hard.hard_contact = true;
      const int soft = sum.iterations_step2;
      sum.termination = merit_sqp(curve, surface, hard, reference, progress, stop, sum, soft);
      sum.iterations_step2_hard = sum.iterations_step2 - soft;
    }
  }
  State s = evaluate(curve, &surface, options, reference, 2, false);
  sum.b_inf_sqp = fem::linf_norm(s.b);
  sum.c_inf_sqp = fem::linf_norm(s.c);
  if (options.final_projection && sum.termination != AdsorbTermination::interrupted &&
      sum.termination != AdsorbTermination::solver_failed) {
    // Kept only when it lowers the constraint error (far from the constraint set Newton's
    // method can diverge).
    const P2Curve before = curve;
    project_onto_constraints(curve, surface, reference, sum);
    State projected = evaluate(curve, &surface, options, reference, 2, false);
    const double error_before = std::max(sum.b_inf_sqp, sum.c_inf_sqp);
    if (std::max(fem::linf_norm(projected.b), fem::linf_norm(projected.c)) < error_before &&
        max_node_speed(curve.x - before.x) <= 0.5 * reference.minCoeff()) {
      s = std::move(projected);
    } else {
      curve = before;
    }
  }
  sum.b_inf = fem::linf_norm(s.b);
  sum.c_inf = fem::linf_norm(s.c);
  sum.min_self_distance = min_self_distance(curve);
  sum.bending_energy = s.bending;
  sum.proximity_energy = s.proximity;
  return sum;
}

}  // namespace taut::sqp
