#include "taut/relax/flow.hpp"

#include <gtest/gtest.h>

#include <random>

#include "taut/catalog/builtin.hpp"
#include "taut/topology/identify.hpp"

namespace taut::relax {
namespace {

geom::Vec3 barycentre(const geom::Link& link) {
  geom::Vec3 c = geom::Vec3::Zero();
  for (const auto& comp : link.components)
    for (int i = 0; i < comp.vertex_count(); ++i) c += comp.vertex(i) / link.vertex_count();
  return c;
}

TEST(L2Flow, LowersTheEnergyKeepingLengthBarycentreAndType) {
  geom::Link knot = catalog::builtin_curve("trefoil:40");
  std::mt19937 rng(5);
  std::uniform_real_distribution<double> u(-0.15, 0.15);
  for (auto& c : knot.components)
    for (int i = 0; i < c.vertex_count(); ++i)
      for (int d = 0; d < 3; ++d) c.vertices(i, d) += u(rng);
  const double length = knot.length();
  const geom::Vec3 centre = barycentre(knot);
  const auto type = topology::identify(knot);
  FlowOptions o;
  o.max_steps = 40;
  std::vector<double> energies;
  const FlowSummary s = l2_flow(knot, o, [&](int, double e) {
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

TEST(L2Flow, ACallbackStopsItAndACurveThatMeetsItselfIsRefused) {
  geom::Link knot = catalog::builtin_curve("trefoil:30");
  const FlowSummary s = l2_flow(knot, {}, [](int step, double) { return step < 3; });
  EXPECT_EQ(s.steps, 3);
  EXPECT_EQ(s.termination, FlowTermination::interrupted);
  geom::Link bowtie;
  geom::Component c;
  c.closed = true;
  c.vertices.resize(4, 3);
  c.vertices << 0, 0, 0, 1, 1, 0, 1, 0, 0, 0, 1, 0;
  bowtie.components.push_back(c);
  EXPECT_THROW(l2_flow(bowtie), std::invalid_argument);
}

}  // namespace
}  // namespace taut::relax
