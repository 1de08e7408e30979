#include "contact_step.hpp"

#include <Eigen/LU>
#include <algorithm>
#include <cmath>

namespace taut::sqp {

using Eigen::VectorXd;

double ContactRows::violation(const fem::P2Curve& curve) const {
  double v = 0;
  for (const auto& p : pairs)
    if (fem::may_come_within(curve, p.e1, p.e2, target)) v += std::max(0.0, target - fem::closest_points(curve, p.e1, p.e2).distance);
  return v;
}

double ContactRows::row_dot(int i, const Eigen::Ref<const VectorXd>& v) const {
  double sum = 0;
  for (Eigen::SparseMatrix<double, Eigen::RowMajor>::InnerIterator it(jacobian, i); it; ++it) sum += it.value() * v[it.col()];
  return sum;
}

ContactRows contact_rows(const fem::P2Curve& curve, double thickness, double step_bound) {
  ContactRows c;
  c.target = 2 * thickness;
  c.pairs = fem::element_contacts(curve, c.target + 2 * step_bound, M_PI * thickness);
  c.neighbours = fem::neighbouring_contacts(curve, c.pairs);
  c.jacobian = fem::contact_jacobian(curve, c.pairs);
  return c;
}

// Pairs may approach to within (1 + kContactCushion) × the target; nearer ones hold (the
// linearization's second-order error moves them a little either way), and violations are removed.
constexpr double kContactCushion = 1e-3;

// Active-set rounds after which a trial's pair forces count as not found (contact_forces).
constexpr int kMaxRounds = 20;

PairResponses::PairResponses(const ContactRows& c, VelocityResponse respond, double beta, int n3)
    : c_(c), respond_(std::move(respond)), beta_(beta), n3_(n3), column_(c.pairs.size(), -1) {}

void PairResponses::solve(const std::vector<int>& pairs) {
  std::vector<int> missing;
  for (int i : pairs)
    if (column_[i] < 0) missing.push_back(i);
  if (missing.empty()) return;
  Eigen::MatrixXd force = Eigen::MatrixXd::Zero(n3_, static_cast<int>(missing.size()));
  for (size_t a = 0; a < missing.size(); ++a)
    for (Eigen::SparseMatrix<double, Eigen::RowMajor>::InnerIterator it(c_.jacobian, missing[a]); it; ++it)
      force(it.col(), static_cast<int>(a)) = it.value();
  const Eigen::MatrixXd u = beta_ * respond_(force);
  for (size_t a = 0; a < missing.size(); ++a) {
    column_[missing[a]] = static_cast<int>(response_.size());
    response_.push_back(u.col(static_cast<int>(a)));
    pair_.push_back(c_.jacobian * response_.back());
  }
}

namespace {

// The pair forces μ ≥ 0 for a trial step δ: with U = β K⁻¹ Cᵀ the displacement they cause
// through the trial system,
//   C (δ + U μ) ≥ r,  μ ≥ 0,  μ · (C (δ + U μ) − r) = 0.
// Active-set iterations: pairs are added while violated and dropped while their force is
// negative; only the pushing pairs' responses are solved for. Of neighbouring violated pairs
// only the most violated is added in a round (their rows nearly repeat; pushing one usually
// satisfies the others, and nearly dependent rows make the active set churn). Returns U μ and
// max μ, or nothing when the conditions could not be met, or the rounds did not settle.
//
// The scenes settle in at most 5 rounds. In dense coils (a thousand pairs within reach) the
// rounds can cycle, adding and dropping the same pairs: U's pair matrix C U is then indefinite
// (the implicit bending operator of (66) is), so pushing a pair can bring another closer, and the
// conditions may have no solution at all. Such a trial is refused after kMaxRounds, and the line
// search tries a shorter step (k + 10 rounds of a thousand pairs took minutes per trial).
struct ContactForces {
  VectorXd displacement;
  double max_force = 0;
};

// The pair matrix of the active pairs (with a tiny diagonal shift for nearly repeated rows) and
// the right-hand side that brings their linearized slacks to zero.
void active_system(const VectorXd& slack0, const std::vector<int>& active, const PairResponses& responses,
                   Eigen::MatrixXd& s, VectorXd& rhs) {
  const int m = static_cast<int>(active.size());
  s.resize(m, m);
  rhs.resize(m);
  for (int i = 0; i < m; ++i) {
    rhs[i] = -slack0[active[i]];
    for (int j = 0; j < m; ++j) s(i, j) = responses.pair(active[i], active[j]);
  }
  s.diagonal().array() += 1e-12 * s.diagonal().cwiseAbs().maxCoeff();  // repeated rows
}

// Solves the system with the pairs at `dropped` (positions) removed, from the factorization of
// the whole one: μ = S⁻¹ (b + E w) with E the dropped unit columns and w chosen so that μ_D = 0
// (the capacitance system (Eᵀ S⁻¹ E) w = −Eᵀ S⁻¹ b, one more column of S⁻¹ E per drop). Returns
// false when the result does not solve the reduced system to working accuracy (S nearly singular).
bool solve_without(const Eigen::PartialPivLU<Eigen::MatrixXd>& lu, const Eigen::MatrixXd& s, const VectorXd& rhs,
                   const std::vector<int>& dropped, const Eigen::MatrixXd& z, VectorXd& mu) {
  VectorXd b = rhs;
  for (int d : dropped) b[d] = 0;
  mu = lu.solve(b);
  const int k = static_cast<int>(dropped.size());
  Eigen::MatrixXd g(k, k);
  VectorXd h(k);
  for (int a = 0; a < k; ++a) {
    h[a] = -mu[dropped[a]];
    for (int c = 0; c < k; ++c) g(a, c) = z(dropped[a], c);
  }
  mu += z * g.partialPivLu().solve(h);
  for (int d : dropped) mu[d] = 0;
  VectorXd residual = s * mu - rhs;
  for (int d : dropped) residual[d] = 0;
  return mu.allFinite() && residual.lpNorm<Eigen::Infinity>() <= 1e-8 * (rhs.lpNorm<Eigen::Infinity>() + 1e-300);
}

// The forces of the active pairs that bring their linearized slacks to zero, dropping from
// `active` the pair with the most negative force until all push. The active block is factorized
// once; each drop costs one more solve with it (a dense coil drops hundreds of pairs from a block
// of a thousand), and the block is factorized afresh only when that fails.
VectorXd active_forces(const VectorXd& slack0, std::vector<int>& active, const PairResponses& responses) {
  Eigen::MatrixXd s;
  VectorXd rhs, mu;
  for (;;) {
    active_system(slack0, active, responses, s, rhs);
    const int m = static_cast<int>(active.size());
    const Eigen::PartialPivLU<Eigen::MatrixXd> lu(s);
    mu = lu.solve(rhs);
    std::vector<int> dropped;
    std::vector<char> is_dropped(m, 0);
    Eigen::MatrixXd z(m, 0);
    bool fresh = false;  // the reduced system needs its own factorization
    for (;;) {
      int worst = -1;
      for (int i = 0; i < m; ++i)
        if (!is_dropped[i] && mu[i] < 0 && (worst < 0 || mu[i] < mu[worst])) worst = i;
      if (worst < 0 || m - static_cast<int>(dropped.size()) == 1) break;
      dropped.push_back(worst);
      is_dropped[worst] = 1;
      z.conservativeResize(m, z.cols() + 1);
      z.col(z.cols() - 1) = lu.solve(VectorXd::Unit(m, worst));
      if (!solve_without(lu, s, rhs, dropped, z, mu)) {
        fresh = true;
        break;
      }
    }
    std::vector<int> kept;
    VectorXd kept_mu(m - static_cast<int>(dropped.size()));
    for (int i = 0; i < m; ++i)
      if (!is_dropped[i]) {
        kept_mu[static_cast<int>(kept.size())] = mu[i];
        kept.push_back(active[i]);
      }
    active = std::move(kept);
    if (!fresh) return kept_mu.cwiseMax(0.0);
  }
}

// The listed pairs of `c` that are in `warm` (by their elements).
std::vector<int> listed_pairs(const ContactRows& c, const std::vector<std::pair<int, int>>& warm) {
  std::vector<int> found;
  if (warm.empty()) return found;
  std::vector<std::pair<int, int>> sorted = warm;
  std::sort(sorted.begin(), sorted.end());
  for (int i = 0; i < static_cast<int>(c.pairs.size()); ++i)
    if (std::binary_search(sorted.begin(), sorted.end(), std::make_pair(c.pairs[i].e1, c.pairs[i].e2))) found.push_back(i);
  return found;
}

std::optional<ContactForces> contact_forces(const ContactRows& c, PairResponses& responses, const VectorXd& step,
                                            const VectorXd& r, std::vector<std::pair<int, int>>* warm) {
  const int k = static_cast<int>(c.pairs.size());
  const int n3 = static_cast<int>(step.size());
  VectorXd slack0(k);
  for (int i = 0; i < k; ++i) slack0[i] = c.row_dot(i, step) - r[i];
  const double tolerance = 1e-9 * c.target;
  std::vector<int> active = warm ? listed_pairs(c, *warm) : std::vector<int>{};
  VectorXd mu;
  ContactForces out;
  out.displacement = VectorXd::Zero(n3);
  // The forces of the active pairs (responses solved for those that have none yet) and the
  // displacement they cause.
  auto push_active = [&] {
    responses.solve(active);
    mu = active_forces(slack0, active, responses);
    out.displacement.setZero();
    for (size_t j = 0; j < active.size(); ++j) out.displacement += mu[static_cast<int>(j)] * responses.response(active[j]);
  };
  if (!active.empty()) push_active();
  bool settled = false;
  for (int round = 0; round < std::min(k + 10, kMaxRounds); ++round) {
    VectorXd slack(k);
    for (int i = 0; i < k; ++i) slack[i] = slack0[i] + c.row_dot(i, out.displacement);
    std::vector<char> is_active(k, 0);
    for (int i : active) is_active[i] = 1;
    std::vector<int> add;
    for (int i = 0; i < k; ++i) {
      if (!(slack[i] < -tolerance) || is_active[i]) continue;
      bool deepest = true;
      for (int j : c.neighbours[i])
        if (!is_active[j] && (slack[j] < slack[i] || (slack[j] == slack[i] && j < i))) deepest = false;
      if (deepest) add.push_back(i);
    }
    if (add.empty()) {
      settled = true;
      break;
    }
    active.insert(active.end(), add.begin(), add.end());
    push_active();
  }
  // Few pairs: k + 10 rounds bound the loop, and the check below decides as it always has.
  if (!settled && k + 10 > kMaxRounds) return std::nullopt;
  if (!out.displacement.allFinite()) return std::nullopt;
  for (int i = 0; i < k; ++i)
    if (slack0[i] + c.row_dot(i, out.displacement) < -1e-6 * c.target) return std::nullopt;
  out.max_force = mu.size() ? mu.maxCoeff() : 0.0;  // in units of the energy gradient
  if (warm) {
    warm->clear();
    for (size_t j = 0; j < active.size(); ++j)
      if (mu[static_cast<int>(j)] > 0) warm->emplace_back(c.pairs[active[j]].e1, c.pairs[active[j]].e2);
  }
  return out;
}

}  // namespace

std::optional<ContactStep> contact_step(const ContactRows& c, const VelocityResponse& respond, double beta,
                                        const VectorXd& step, double max_correction, ActivePairs* warm) {
  PairResponses responses(c, respond, beta, static_cast<int>(step.size()));
  return contact_step(responses, step, max_correction, warm);
}

std::optional<ContactStep> contact_step(PairResponses& responses, const VectorXd& step, double max_correction,
                                        ActivePairs* warm) {
  const ContactRows& c = responses.rows();
  const int k = static_cast<int>(c.pairs.size());
  VectorXd r(k), hold(k);
  ContactStep out;
  for (int i = 0; i < k; ++i) {
    const double g = c.pairs[i].distance;
    if (g >= c.target) {
      r[i] = std::min((1 + kContactCushion) * c.target - g, 0.0);
    } else {
      r[i] = std::min(c.target - g, max_correction);
      out.removed += r[i];
    }
    hold[i] = std::min(r[i], 0.0);
  }
  // The holding forces of the energy part alone give the multipliers (the removal's grow like 1/β).
  const auto held = contact_forces(c, responses, step, hold, warm ? &warm->held : nullptr);
  if (!held) return std::nullopt;
  out.weight = 2 * held->max_force;
  if (out.removed == 0) {
    out.displacement = held->displacement;
    return out;
  }
  const auto pushed = contact_forces(c, responses, step, r, warm ? &warm->pushed : nullptr);
  if (!pushed) return std::nullopt;
  out.displacement = pushed->displacement;
  return out;
}

}  // namespace taut::sqp
