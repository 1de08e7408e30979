#include "taut/fem/contacts.hpp"

#include <gtest/gtest.h>

#include <cmath>
#include <set>

#include "support/finite_difference.hpp"

namespace taut::fem {
namespace {

// A closed, twisted loop whose two long sides pass 0.3 apart at x = 0 (and cross over each
// other in z), with curved P2 elements everywhere.
P2Curve squeezed_loop(int elements) {
  return interpolate([](double t) {
    const double u = 2 * M_PI * t;
    return Vec3(2 * std::cos(u), 0.15 * std::sin(u) + 0.6 * std::sin(u) * std::cos(u) * std::cos(u),
                0.1 * std::sin(2 * u));
  }, elements, true);
}

// The minimum over a fine grid of parameters: an upper bound on the closest distance.
double grid_distance(const P2Curve& c, int e1, int e2, int n) {
  double best = std::numeric_limits<double>::infinity();
  for (int i = 0; i <= n; ++i)
    for (int j = 0; j <= n; ++j)
      best = std::min(best, (element_position(c, e1, double(i) / n) - element_position(c, e2, double(j) / n)).norm());
  return best;
}

TEST(Contacts, ClosestPointsMatchAFineSearch) {
  const P2Curve c = squeezed_loop(40);
  int compared = 0;
  for (int e1 = 0; e1 < c.element_count(); e1 += 3)
    for (int e2 = e1 + 7; e2 < c.element_count(); e2 += 5) {
      const ElementContact k = closest_points(c, e1, e2);
      const double grid = grid_distance(c, e1, e2, 200);
      EXPECT_LE(k.distance, grid + 1e-12) << e1 << " " << e2;
      EXPECT_GE(k.distance, grid - 1e-3) << e1 << " " << e2;  // the grid's resolution
      EXPECT_NEAR((element_position(c, e1, k.xi1) - element_position(c, e2, k.xi2)).norm(), k.distance, 1e-12);
      EXPECT_NEAR(k.normal.norm(), 1.0, 1e-12);
      ++compared;
    }
  EXPECT_GT(compared, 20);
}

TEST(Contacts, BoxTestNeverRulesOutANearPair) {
  // may_come_within is a cheap filter: false only where the closest distance is at least the
  // distance asked about; for pairs near the threshold it must say true.
  const P2Curve c = squeezed_loop(40);
  int ruled_out = 0, kept = 0;
  for (int e1 = 0; e1 < c.element_count(); ++e1)
    for (int e2 = e1 + 2; e2 < c.element_count(); ++e2)
      for (double distance : {0.2, 0.35, 0.8}) {
        const double closest = closest_points(c, e1, e2).distance;
        if (may_come_within(c, e1, e2, distance)) {
          ++kept;
        } else {
          EXPECT_GE(closest, distance) << e1 << " " << e2;
          ++ruled_out;
        }
        if (closest < distance) EXPECT_TRUE(may_come_within(c, e1, e2, distance)) << e1 << " " << e2;
      }
  EXPECT_GT(ruled_out, 1000);  // the filter does rule pairs out
  EXPECT_GT(kept, 20);
}

TEST(Contacts, FindsEveryNearPairFarEnoughAlongTheCurve) {
  const P2Curve c = squeezed_loop(80);
  const double reach = 0.5, min_arc = 0.6;
  const auto found = element_contacts(c, reach, min_arc);
  std::set<std::pair<int, int>> listed;
  for (const auto& k : found) listed.insert({k.e1, k.e2});
  const Eigen::VectorXd len = element_lengths(c);
  const double total = len.sum();
  int near = 0;
  for (int e1 = 0; e1 < c.element_count(); ++e1)
    for (int e2 = e1 + 1; e2 < c.element_count(); ++e2) {
      const double inner = len.segment(e1 + 1, e2 - e1 - 1).sum();
      const double arc = std::min(inner, total - inner - len[e1] - len[e2]);
      const double d = closest_points(c, e1, e2).distance;
      const bool expected = arc >= min_arc && d < reach;
      EXPECT_EQ(listed.count({e1, e2}) == 1, expected) << e1 << " " << e2 << " d " << d << " arc " << arc;
      near += expected;
    }
  EXPECT_GT(near, 10);
  double closest = std::numeric_limits<double>::infinity();
  for (const auto& k : found) closest = std::min(closest, k.distance);
  EXPECT_LT(closest, 0.3 + 1e-3);  // the sides at x = 0 (0.3 apart in y, shifted in z)
  // Neighbours are symmetric and are neighbouring element pairs.
  const auto nb = neighbouring_contacts(c, found);
  int links = 0;
  for (size_t k = 0; k < found.size(); ++k)
    for (int j : nb[k]) {
      EXPECT_NE(std::find(nb[j].begin(), nb[j].end(), static_cast<int>(k)), nb[j].end());
      EXPECT_LE(std::abs(found[j].e1 - found[k].e1) + std::abs(found[j].e2 - found[k].e2), 2 + 2 * 79);
      ++links;
    }
  EXPECT_GT(links, 10);
}

TEST(Contacts, JacobianIsTheDerivativeOfTheClosestDistance) {
  const P2Curve c = squeezed_loop(30);
  const auto found = element_contacts(c, 0.6, 0.6);
  ASSERT_FALSE(found.empty());
  const SparseMatrix j = contact_jacobian(c, found);
  ASSERT_EQ(j.rows(), static_cast<int>(found.size()));
  int compared = 0;
  for (size_t k = 0; k < found.size(); k += 3) {
    const Eigen::VectorXd row = Eigen::VectorXd(j.row(static_cast<int>(k)).transpose());
    const auto r = test::check_gradient(
        [&](const Eigen::VectorXd& x) {
          P2Curve moved = c;
          moved.x = x;
          return closest_points(moved, found[k].e1, found[k].e2).distance;
        },
        c.x, row, 1e-7);
    EXPECT_LT(r.max_error, 1e-5) << "contact " << k;
    compared += r.compared;
  }
  EXPECT_GT(compared, 0);
}

}  // namespace
}  // namespace taut::fem
