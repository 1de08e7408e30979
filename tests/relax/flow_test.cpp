#include "taut/relax/flow.hpp"

#include <gtest/gtest.h>

#include <random>

#include "taut/catalog/builtin.hpp"
#include "taut/catalog/diagram_curve.hpp"
#include "taut/topology/identify.hpp"

namespace taut::relax {
namespace {

geom::Vec3 barycentre(const geom::Link& link) {
  geom::Vec3 c = geom::Vec3::Zero();
  for (const auto& comp : link.components)
    for (int i = 0; i < comp.vertex_count(); ++i) c += comp.vertex(i) / link.vertex_count();
  return c;
}

geom::Link rough_trefoil() {
  geom::Link knot = catalog::builtin_curve("trefoil:40");
  std::mt19937 rng(5);
  std::uniform_real_distribution<double> u(-0.15, 0.15);
  for (auto& c : knot.components)
    for (int i = 0; i < c.vertex_count(); ++i)
      for (int d = 0; d < 3; ++d) c.vertices(i, d) += u(rng);
  return knot;
}

class Flow : public ::testing::TestWithParam<Metric> {};

TEST_P(Flow, LowersTheEnergyKeepingLengthBarycentreAndType) {
  geom::Link knot = rough_trefoil();
  const double length = knot.length();
  const geom::Vec3 centre = barycentre(knot);
  const auto type = topology::identify(knot);
  FlowOptions o;
  o.metric = GetParam();
  o.max_steps = 40;
  std::vector<double> energies;
  const FlowSummary s = flow(knot, o, [&](int, double e) {
    energies.push_back(e);
    return true;
  });
  ASSERT_GT(s.steps, 5) << termination_name(s.termination);
  EXPECT_EQ(static_cast<int>(energies.size()), s.steps);
  for (size_t k = 1; k < energies.size(); ++k) EXPECT_LT(energies[k], energies[k - 1]);  // every step descends
  EXPECT_LT(s.energy, 0.9 * s.energy_initial);
  EXPECT_NEAR(knot.length(), length, 1e-9 * length);
  EXPECT_LT((barycentre(knot) - centre).norm(), 1e-9 * length);
  EXPECT_TRUE(topology::same_type(type, topology::identify(knot)));
}

INSTANTIATE_TEST_SUITE_P(Metrics, Flow, ::testing::Values(Metric::sobolev, Metric::l2));

// The point of the Sobolev metric: on a diagram drawing (7_2 from its DT code, 168 vertices,
// energy 405) ten Sobolev steps reach a lower energy (251) than a hundred L2 steps (271).
TEST(SobolevFlow, TenStepsGoFurtherThanAHundredL2Steps) {
  const geom::Link start = catalog::curve_from_pd(catalog::pd_from_dt(catalog::parse_dt_code("4 10 14 12 2 8 6")));
  FlowOptions o;
  o.max_steps = 10;
  o.tolerance = 0;
  geom::Link sobolev = start;
  const FlowSummary s = flow(sobolev, o);
  ASSERT_EQ(s.steps, 10) << termination_name(s.termination);
  o.metric = Metric::l2;
  o.max_steps = 100;
  geom::Link l2 = start;
  const FlowSummary l = flow(l2, o);
  EXPECT_EQ(l.steps, 100);
  EXPECT_LT(s.energy, l.energy) << "Sobolev after 10 steps " << s.energy << ", L2 after " << l.steps << " steps "
                                << l.energy;
  EXPECT_TRUE(topology::same_type(topology::identify(start), topology::identify(sobolev)));
}

TEST(Flow, ACallbackStopsItAndACurveThatMeetsItselfIsRefused) {
  geom::Link knot = catalog::builtin_curve("trefoil:30");
  const FlowSummary s = flow(knot, {}, [](int step, double) { return step < 3; });
  EXPECT_EQ(s.steps, 3);
  EXPECT_EQ(s.termination, FlowTermination::interrupted);
  geom::Link bowtie;
  geom::Component c;
  c.closed = true;
  c.vertices.resize(4, 3);
  c.vertices << 0, 0, 0, 1, 1, 0, 1, 0, 0, 0, 1, 0;
  bowtie.components.push_back(c);
  EXPECT_THROW(flow(bowtie), std::invalid_argument);
}

}  // namespace
}  // namespace taut::relax
