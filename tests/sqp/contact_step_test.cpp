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
    t.emplace_back(i, 3 * i, 1.0);
  }
  c.jacobian.resize(k, 3 * k);
  c.jacobian.setFromTriplets(t.begin(), t.end());
  return c;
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
