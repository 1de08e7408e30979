#include "taut/sqp/inflate.hpp"

#include <gtest/gtest.h>

#include <algorithm>
#include <cmath>

#include "taut/catalog/builtin.hpp"
#include "taut/fem/bending.hpp"
#include "taut/fem/global_curvature.hpp"
#include "taut/topology/identify.hpp"

namespace taut::sqp {
namespace {

TEST(InflationWeight, HermiteDataAndContinuity) {
  const double m = 0.4, big_m = 0.6;
  EXPECT_EQ(inflation_weight(m, m, big_m), 1.0);
  EXPECT_EQ(inflation_weight(0.9 * m + 0.1 * big_m, m, big_m), 1.0);
  EXPECT_NEAR(inflation_weight(0.7 * m + 0.3 * big_m, m, big_m), 0.0, 1e-15);
  EXPECT_EQ(inflation_weight(big_m, m, big_m), 0.0);
  EXPECT_EQ(inflation_weight(0.3, m, big_m), 1.0);
  EXPECT_EQ(inflation_weight(0.7, m, big_m), 0.0);
  EXPECT_NEAR(inflation_weight(0.8 * m + 0.2 * big_m, m, big_m), 0.5, 1e-12);  // the middle of the drop
  EXPECT_EQ(inflation_weight(0.5, 0.5, 0.5), 1.0);
  // C¹: the one-sided slopes agree at every data point (all zero) and the map is monotone.
  int compared = 0;
  const double h = 1e-9;  // one-sided differences: O(h / (0.2 (M - m))) from the zero slopes
  for (double x : {0.9 * m + 0.1 * big_m, 0.7 * m + 0.3 * big_m}) {
    const double left = (inflation_weight(x, m, big_m) - inflation_weight(x - h, m, big_m)) / h;
    const double right = (inflation_weight(x + h, m, big_m) - inflation_weight(x, m, big_m)) / h;
    EXPECT_NEAR(left, 0, 1e-5);
    EXPECT_NEAR(right, 0, 1e-5);
    ++compared;
  }
  EXPECT_EQ(compared, 2);
  double previous = 1;
  for (double x = m; x <= big_m; x += 0.001) {
    const double w = inflation_weight(x, m, big_m);
    EXPECT_LE(w, previous + 1e-15);
    previous = w;
  }
}

TEST(Relax, KeepsLengthsAndLowersBending) {
  fem::P2Curve c = fem::interpolate([](double t) {
    return fem::Vec3(2 * std::cos(2 * M_PI * t), std::sin(2 * M_PI * t), 0.3 * std::sin(4 * M_PI * t));
  }, 60, true);
  const Eigen::VectorXd reference = fem::element_lengths(c);
  const double before = fem::bending_energy(c);
  AdsorbOptions o;
  o.thickness = 0.2;
  const RelaxSummary r = relax(c, reference, o, 10.0);
  EXPECT_GT(r.iterations, 10);
  EXPECT_LT(fem::bending_energy(c), 0.9 * before);
  EXPECT_LT((fem::element_lengths(c) - reference).lpNorm<Eigen::Infinity>(), 1e-9);
}

TEST(Inflate, FirstMinimizationReproducesWalkersRopelength) {
  // Walker §5.2: after the first minimization of (71) with f = 1, |Σ| / min ρ_G = 37.4971539641.
  fem::P2Curve c = walker_trefoil(200);
  EXPECT_NEAR(fem::element_lengths(c).sum(), 14.413, 1e-3);
  InflateOptions o;
  o.inner.walker_sensitivity = true;  // Walker's (42) and (43), as taut inflate by default
  o.inner.exact_bending_gradient = false;
  o.max_outer_iterations = 0;
  const InflateSummary s = inflate(c, o);
  EXPECT_NEAR(s.ropelength_initial, 37.4971539641, 0.01 * 37.4971539641);
  EXPECT_EQ(s.termination, InflateTermination::max_iterations);
}

TEST(Inflate, EveryAcceptedStepRaisesTheSmallestRhoG) {
  fem::P2Curve c = walker_trefoil(80);
  InflateOptions o;
  o.inner.walker_sensitivity = true;  // Walker's (42) and (43), as taut inflate by default
  o.inner.exact_bending_gradient = false;
  o.max_outer_iterations = 6;
  std::vector<InflateIteration> log;
  const InflateSummary s = inflate(c, o, [&](const InflateIteration& it) {
    log.push_back(it);
    return true;
  });
  ASSERT_GE(log.size(), 3u);
  for (size_t k = 1; k < log.size(); ++k) {
    EXPECT_GT(log[k].rho_min, log[k - 1].rho_min);
    EXPECT_LT(log[k].ropelength, log[k - 1].ropelength);
    EXPECT_GE(log[k].gamma, o.tolerance);
  }
  EXPECT_LT(s.ropelength_final, s.ropelength_initial);
  EXPECT_NEAR(s.rho_g_min, fem::global_radius_of_curvature(c).minCoeff(), 1e-12);
  EXPECT_GT(s.f.maxCoeff(), 1.0);
  EXPECT_GE(s.f.minCoeff(), 1.0);
}

TEST(WalkerTrefoil, PhaseMovesTheNodesAlongTheSameCurve) {
  const fem::P2Curve base = walker_trefoil(40);
  const fem::P2Curve half = walker_trefoil(40, 0.5);
  // A phase of one half puts the element ends where the parameter midpoints were: node 2k of the
  // shifted curve is node 2k + 1 of the first (the same t, so the same point of eq. (82)).
  ASSERT_EQ(half.node_count(), base.node_count());
  double largest = 0;
  int compared = 0;
  for (int k = 0; k < base.element_count(); ++k) {
    largest = std::max(largest, (half.node(2 * k) - base.node(2 * k + 1)).norm());
    ++compared;
  }
  EXPECT_EQ(compared, 40);
  EXPECT_LT(largest, 1e-12);
  EXPECT_GT((half.node(0) - base.node(0)).norm(), 0.1);  // and it did move them
  EXPECT_NEAR(fem::element_lengths(half).sum(), fem::element_lengths(base).sum(), 1e-3);
  EXPECT_THROW(walker_trefoil(40, 1.0), std::invalid_argument);
  EXPECT_THROW(walker_trefoil(40, -0.1), std::invalid_argument);
}

// The type of a P2 knot from its invariants.
topology::Identification type_of(const fem::P2Curve& c) {
  geom::Link l;
  l.components.push_back(fem::sample(c, 4));
  return topology::identify(l);
}

TEST(Inflate, StepsThatWouldPassStrandsThroughEachOtherAreRefused) {
  // The figure-eight (length 43) with a tube it cannot hold (d = 1.3, ideal about 1.0): with the
  // penalty alone the first minimization passes strands through each other (it ends a 5_2).
  fem::P2Curve guarded = fem::from_spline(catalog::builtin_curve("figure-eight").components[0], 200);
  fem::P2Curve unguarded = guarded;
  const topology::Identification start = type_of(guarded);
  ASSERT_EQ(topology::describe(start), "4_1");
  InflateOptions o;
  o.thickness = 1.3;
  o.max_outer_iterations = 0;
  o.inner.walker_sensitivity = true;
  o.inner.exact_bending_gradient = false;
  ASSERT_GT(o.inner.isotopy_samples, 0);  // the default
  inflate(guarded, o);
  o.inner.isotopy_samples = 0;
  inflate(unguarded, o);
  EXPECT_FALSE(topology::same_type(start, type_of(unguarded)));  // there was a passage to refuse
  EXPECT_TRUE(topology::same_type(start, type_of(guarded)));
  EXPECT_GT((guarded.x - fem::from_spline(catalog::builtin_curve("figure-eight").components[0], 200).x).norm(), 0.1);
}

TEST(Inflate, RejectsOpenCurvesAndBadOptions) {
  fem::P2Curve open = fem::interpolate([](double t) { return fem::Vec3(t, t * t, 0); }, 10, false);
  EXPECT_THROW(inflate(open, InflateOptions{}), std::invalid_argument);
  fem::P2Curve c = walker_trefoil(20);
  InflateOptions o;
  o.tolerance = 1;  // above gamma0
  EXPECT_THROW(inflate(c, o), std::invalid_argument);
  o = InflateOptions{};
  o.eta = std::nan("");
  EXPECT_THROW(inflate(c, o), std::invalid_argument);
}

}  // namespace
}  // namespace taut::sqp
