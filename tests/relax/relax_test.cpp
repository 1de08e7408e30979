#include "taut/relax/relax.hpp"

#include <gtest/gtest.h>

#include <stdexcept>

#include "taut/catalog/diagram_curve.hpp"
#include "taut/geom/resample.hpp"
#include "taut/thickness/thickness.hpp"
#include "taut/topology/identify.hpp"
#include "taut/topology/isotopy.hpp"

namespace taut::relax {
namespace {

geom::Link drawing(const std::string& dt) { return catalog::curve_from_pd(catalog::pd_from_dt(catalog::parse_dt_code(dt))); }

// 10_25's drawing (240 vertices, Rop_p 825) relaxed to 120 vertices: resampled at once, its
// crossings are closer than an edge, the energy cannot see them and the curve stays 13x the
// table's Rop_p (88.7767, Ashton et al. Table 3); with the close strands opened at the drawing's
// resolution first it comes within 2x, its type kept.
TEST(Relax, OpensCloseStrandsBeforeTheCurveIsCoarsened) {
  const geom::Link start = drawing("4 12 14 16 18 20 2 10 8 6");
  const auto type = topology::identify(start);
  RelaxOptions o;
  o.vertices = 120;
  geom::Link relaxed = start;
  const RelaxSummary s = relax_curve(relaxed, o);
  EXPECT_GT(s.gap_phase.steps, 0);
  EXPECT_EQ(s.vertices, 120);
  EXPECT_EQ(relaxed.vertex_count(), 120);
  EXPECT_NEAR(s.ropelength, thickness::measure_thickness(relaxed).ropelength, 1e-9 * s.ropelength);
  EXPECT_LT(s.ropelength, 2 * 88.7767);
  EXPECT_GT(s.ropelength_initial, 8 * 88.7767);
  EXPECT_TRUE(topology::same_type(type, topology::identify(relaxed)));

  // Without the first phase the resampling is refused (it would leave the thin drawing's tube);
  // forced, the flow at 120 vertices stays thin.
  o.gap_steps = 0;
  geom::Link blind = start;
  EXPECT_THROW(relax_curve(blind, o), std::invalid_argument);
  for (auto& c : blind.components) c = geom::resample(c, 120);
  flow(blind, o.flow);
  EXPECT_GT(thickness::measure_thickness(blind).ropelength, 4 * 88.7767);
}

TEST(Relax, KeepsTheInputsResolutionByDefaultAndStopsOnRequest) {
  geom::Link link = drawing("4 6 2");
  const int n = link.vertex_count();
  int calls = 0;
  const RelaxSummary s = relax_curve(link, {}, [&](int, int, double, const geom::Link& now) {
    EXPECT_EQ(&now, &link);
    return ++calls < 5;
  });
  EXPECT_TRUE(s.interrupted);
  EXPECT_EQ(s.steps, 5);
  EXPECT_EQ(link.vertex_count(), n);
  EXPECT_LT(s.energy, s.energy_initial);
}

TEST(Relax, RefusesBadOptions) {
  RelaxOptions o;
  o.vertices = -1;
  EXPECT_THROW(o.validate(), std::invalid_argument);
  o = {};
  o.gap = -0.1;
  EXPECT_THROW(o.validate(), std::invalid_argument);
  o = {};
  o.flow.energy.beta = 4.5;  // beta <= alpha + 1 with alpha = 4
  EXPECT_THROW(o.validate(), std::invalid_argument);
  EXPECT_NO_THROW(RelaxOptions{}.validate());
}

}  // namespace
}  // namespace taut::relax
