#include "sqp/contact_step.hpp"

#include <gtest/gtest.h>

namespace taut::sqp {
namespace {

// k pairs 0.3 apart (target 2d = 0.4), pair i measured along unknown 3 i alone.
ContactRows separate_pairs(int k) {
  ContactRows c;
  c.target = 0.4;
  c.pairs.resize(k);
  c.neighbours.resize(k);
  std::vector<Eigen::Triplet<double>> t;
  for (int i = 0; i < k; ++i) {
    c.pairs[i].distance = 0.3;
    c.pairs[i].e1 = i;
    c.pairs[i].e2 = i + 100;
    t.emplace_back(i, 3 * i, 1.0);
  }
  c.jacobian.resize(k, 3 * k);
  c.jacobian.setFromTriplets(t.begin(), t.end());
  return c;
}

// A response in which pushing any pair pushes all (the pair matrix β (I + J / 2)).
Eigen::MatrixXd coupled_response(const Eigen::MatrixXd& f, int k) {
  Eigen::MatrixXd u = f;
  for (int col = 0; col < f.cols(); ++col) {
    double sum = 0;
    for (int j = 0; j < k; ++j) sum += f(3 * j, col);
    for (int i = 0; i < k; ++i) u(3 * i, col) = f(3 * i, col) + 0.5 * sum;
  }
  return u;
}

TEST(ContactStep, PushesViolatedPairsApartWhenForcesSeparateThem) {
  const int k = 40;
  const ContactRows c = separate_pairs(k);
  const VelocityResponse respond = [](const Eigen::MatrixXd& f) { return Eigen::MatrixXd(2.0 * f); };
  const auto step = contact_step(c, respond, 0.5, Eigen::VectorXd::Zero(3 * k), 1.0);
  ASSERT_TRUE(step.has_value());
  EXPECT_NEAR(step->removed, 0.1 * k, 1e-12);
  for (int i = 0; i < k; ++i) {
    EXPECT_NEAR(step->displacement[3 * i], 0.1, 1e-12) << "pair " << i;  // to the target distance
    EXPECT_EQ(step->displacement[3 * i + 1], 0.0);
  }
}

TEST(ContactStep, DropsThePairsThatTheOthersPushApart) {
  // Six deep pairs (0.3 apart, need 0.1) and six shallow ones (0.39, need 0.01); pushing any pair
  // pushes all: the pair matrix is β (I + J / 2). With all twelve active the shallow pairs' forces
  // are negative, so the active set drops them one by one (the solves without them reuse the
  // twelve-pair factorization). The deep pairs' forces then move them by exactly 0.1 and the
  // shallow ones by β · ½ · Σμ = 0.075, past their target.
  const int k = 12;
  ContactRows c = separate_pairs(k);
  for (int i = 1; i < k; i += 2) c.pairs[i].distance = 0.39;
  const VelocityResponse respond = [k](const Eigen::MatrixXd& f) { return coupled_response(f, k); };
  const auto step = contact_step(c, respond, 0.5, Eigen::VectorXd::Zero(3 * k), 1.0);
  ASSERT_TRUE(step.has_value());
  for (int i = 0; i < k; ++i) EXPECT_NEAR(step->displacement[3 * i], i % 2 == 0 ? 0.1 : 0.075, 1e-12) << "pair " << i;
}

// Started from the pairs that pushed last time (plus one that is not needed and one no longer
// listed), the active set ends with the same forces; the pushing pairs are recorded by elements.
TEST(ContactStep, StartsFromTheLastPushingPairsWithTheSameResult) {
  const int k = 12;
  ContactRows c = separate_pairs(k);
  for (int i = 1; i < k; i += 2) c.pairs[i].distance = 0.39;
  const VelocityResponse respond = [k](const Eigen::MatrixXd& f) { return coupled_response(f, k); };
  const auto cold = contact_step(c, respond, 0.5, Eigen::VectorXd::Zero(3 * k), 1.0);
  ASSERT_TRUE(cold.has_value());
  ActivePairs warm;
  const auto first = contact_step(c, respond, 0.5, Eigen::VectorXd::Zero(3 * k), 1.0, &warm);
  ASSERT_TRUE(first.has_value());
  ASSERT_EQ(warm.pushed.size(), 6u);  // the deep pairs
  for (const auto& [e1, e2] : warm.pushed) {
    EXPECT_EQ(e1 % 2, 0);
    EXPECT_EQ(e2, e1 + 100);
  }
  EXPECT_TRUE(warm.held.empty());  // nothing presses at zero displacement
  warm.pushed.emplace_back(1, 101);    // shallow: dropped again
  warm.pushed.emplace_back(500, 600);  // not a listed pair
  const auto again = contact_step(c, respond, 0.5, Eigen::VectorXd::Zero(3 * k), 1.0, &warm);
  ASSERT_TRUE(again.has_value());
  EXPECT_EQ(warm.pushed.size(), 6u);
  for (int i = 0; i < k; ++i) {
    EXPECT_NEAR(first->displacement[3 * i], cold->displacement[3 * i], 1e-12) << "pair " << i;
    EXPECT_NEAR(again->displacement[3 * i], cold->displacement[3 * i], 1e-12) << "pair " << i;
  }
  EXPECT_NEAR(again->weight, cold->weight, 1e-12);
}

TEST(ContactStep, RefusesATrialWhosePairForcesCannotSeparate) {
  // A response that moves every pushed pair closer (an indefinite trial system): the active-set
  // rounds add and drop the same pairs, and the trial is refused (the number of rounds spent is
  // not observable here).
  const int k = 40;
  const ContactRows c = separate_pairs(k);
  const VelocityResponse respond = [](const Eigen::MatrixXd& f) { return Eigen::MatrixXd(-f); };
  EXPECT_FALSE(contact_step(c, respond, 0.5, Eigen::VectorXd::Zero(3 * k), 1.0).has_value());
}

}  // namespace
}  // namespace taut::sqp
