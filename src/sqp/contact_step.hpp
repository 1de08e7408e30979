#pragma once
// Hard self-contact in the SQP steps of `taut adsorb` (AdsorbOptions::hard_contact): the element
// pairs that may come within the tube's diameter during one iteration's trial steps, and the
// pair forces that keep a trial step's linearized distances at least 2d (src/sqp/adsorb.cpp).

#include <Eigen/Core>
#include <Eigen/SparseCore>
#include <functional>
#include <optional>
#include <vector>

#include "taut/fem/contacts.hpp"

namespace taut::sqp {

// The pairs, linearized at the current curve.
struct ContactRows {
  std::vector<fem::ElementContact> pairs;
  Eigen::SparseMatrix<double, Eigen::RowMajor> jacobian;  // pairs × 3n: d distance / dX
  std::vector<std::vector<int>> neighbours;              // of each pair (fem::neighbouring_contacts)
  double target = 0;                                      // 2d
  bool empty() const { return pairs.empty(); }
  // Σ max(0, target − distance) over the pairs, measured on `curve`.
  double violation(const fem::P2Curve& curve) const;
  // Row i of the jacobian times v (a Ref: matrix columns are not copied).
  double row_dot(int i, const Eigen::Ref<const Eigen::VectorXd>& v) const;
};

// The pairs at least πd apart along the curve within 2d + 2 step_bound (two nodes approach each
// other by at most twice the step bound per trial step).
ContactRows contact_rows(const fem::P2Curve& curve, double thickness, double step_bound);

// K⁻¹ [f; 0] of the trial step's system (66) for forces f on the nodes (columns, 3n rows).
using VelocityResponse = std::function<Eigen::MatrixXd(const Eigen::MatrixXd&)>;

// U's columns β K⁻¹ Cᵀ e_i for one trial system (one factorization and β) and one iteration's
// pairs, solved for each pair when first needed (the holding and the pushing forces mostly
// involve the same pairs, and a trial retried at the same β all of them), and the pair matrix's
// columns C U e_i. Kept as separate vectors: the active set adds and drops them without copying
// the others.
class PairResponses {
 public:
  PairResponses(const ContactRows& c, VelocityResponse respond, double beta, int n3);
  // Solves for the pairs that have no column yet.
  void solve(const std::vector<int>& pairs);
  const Eigen::VectorXd& response(int i) const { return response_[column_[i]]; }  // U e_i
  double pair(int row, int i) const { return pair_[column_[i]][row]; }              // (C U)_{row, i}
  double beta() const { return beta_; }
  const ContactRows& rows() const { return c_; }

 private:
  const ContactRows& c_;
  VelocityResponse respond_;
  double beta_;
  int n3_;
  std::vector<int> column_;
  std::vector<Eigen::VectorXd> response_, pair_;
};

// A trial step's contact part: the displacement the pair forces add, the merit weight of the
// violation (above the forces that hold the energy part: an exact penalty), and the violation the
// step removes to first order. Nothing when the conditions cannot be met at this β.
struct ContactStep {
  Eigen::VectorXd displacement;
  double weight = 0, removed = 0;
};
// The element pairs (e1, e2) whose forces pushed at the end of earlier trials, for the holding
// and the pushing solve: the next trial's active set starts from them. Trials of one line search,
// and successive iterations, press mostly the same pairs; started empty, a dense coil's active set
// grew over ten rounds, each factorizing the grown block afresh.
struct ActivePairs {
  std::vector<std::pair<int, int>> held, pushed;
};

std::optional<ContactStep> contact_step(const ContactRows& c, const VelocityResponse& respond, double beta,
                                        const Eigen::VectorXd& step, double max_correction,
                                        ActivePairs* warm = nullptr);
// The same with the responses of this trial system (kept by the caller for later trials at the
// same β: the results are those of fresh responses, bit for bit).
std::optional<ContactStep> contact_step(PairResponses& responses, const Eigen::VectorXd& step, double max_correction,
                                        ActivePairs* warm = nullptr);

}  // namespace taut::sqp
