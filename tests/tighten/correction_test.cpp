#include "taut/tighten/correction.hpp"

#include <gtest/gtest.h>

#include "taut/catalog/builtin.hpp"
#include "taut/geom/segment_distance.hpp"
#include "taut/thickness/thickness.hpp"
#include "taut/tighten/rigidity.hpp"
#include "taut/tighten/tighten.hpp"

namespace taut::tighten {
namespace {

// A trefoil with many struts at unit thickness.
geom::Link tight_trefoil() {
  geom::Link link = catalog::parametric_trefoil(90);
  TightenOptions o;
  o.max_steps = 150;
  tighten(link, o);
  return link;
}

double stiff_thickness(const geom::Link& link) {
  return thickness::stiff_thickness(thickness::measure_thickness(link), 1.0);
}

TEST(NewtonCorrection, RestoresTheThicknessAfterAPerturbation) {
  geom::Link link = tight_trefoil();
  ASSERT_NEAR(stiff_thickness(link), 1.0, 1e-8);
  // Squeeze the curve unevenly: thickness drops by ~1e-3 somewhere.
  for (int i = 0; i < link.components[0].vertex_count(); ++i)
    link.components[0].vertices(i, 2) *= 1 - 2e-3 * std::cos(i * 0.3);
  const geom::Link before = link;
  ASSERT_LT(stiff_thickness(link), 1 - 1e-4);
  const auto c = newton_correction(link, 1.0);
  EXPECT_TRUE(c.ok) << c.failure;
  EXPECT_GT(c.iterations, 0);
  EXPECT_GT(c.error_before, 1e-4);
  EXPECT_LT(c.error_after, 1e-9);
  EXPECT_GT(stiff_thickness(link), 1 - 1e-9);
  // The report returned is the measurement of the corrected curve.
  EXPECT_DOUBLE_EQ(c.report.length, link.length());
  // A correction of a 1e-3 shortfall moves vertices by about that much, not more.
  const double moved = (link.components[0].vertices - before.components[0].vertices)
                           .rowwise()
                           .norm()
                           .maxCoeff();
  EXPECT_LT(moved, 2e-2);
}

TEST(NewtonCorrection, LeavesACorrectCurveAlone) {
  geom::Link link = tight_trefoil();
  const geom::Link before = link;
  CorrectionOptions o;
  o.tolerance = 1e-6;
  const auto c = newton_correction(link, 1.0, o);
  EXPECT_TRUE(c.ok);
  EXPECT_EQ(c.iterations, 0);
  EXPECT_EQ(link.components[0].vertices, before.components[0].vertices);
  CorrectionOptions bad;
  bad.target = 0;
  EXPECT_THROW(newton_correction(link, 1.0, bad), std::invalid_argument);
}

TEST(ChordCorrection, UndoesTheSecondOrderDriftOfTheLoadedStruts) {
  geom::Link link = tight_trefoil();
  const auto r = thickness::measure_thickness(link);
  const auto A = rigidity_matrix(link, r.struts, r.kinks);
  const auto cg = constrained_gradient(A, length_gradient(link));
  ASSERT_TRUE(cg.nnls.factor);
  ASSERT_FALSE(cg.nnls.factor->free().empty());
  const double move = cg.direction.reshaped(3, cg.direction.size() / 3).colwise().norm().maxCoeff();
  geom::Link trial = link;
  unflatten(flatten(link) + (2e-3 / move) * cg.direction, trial);
  const StepSystem system{&A, &r.struts, &r.kinks, &cg.nnls};
  // Worst drift below 1 of the loaded struts (by their edge pairs) on a polygon.
  auto worst_drift = [&](const geom::Link& l) {
    double worst = 0;
    for (const int j : cg.nnls.factor->free()) {
      if (j >= static_cast<int>(r.struts.size())) continue;
      const auto& s = r.struts[j];
      const auto& c = l.components[0];
      const auto sp = geom::closest_points(c.vertex(s.edge_a), c.vertex(c.edge_end(s.edge_a)),
                                           c.vertex(s.edge_b), c.vertex(c.edge_end(s.edge_b)));
      worst = std::max(worst, 1 - sp.distance / 2);
    }
    return worst;
  };
  const double before = worst_drift(trial);
  ASSERT_GT(before, 1e-9);
  EXPECT_GT(chord_correction(trial, system, 1.0, 1.0), 0);
  EXPECT_LT(worst_drift(trial), 1e-2 * before);
}

}  // namespace
}  // namespace taut::tighten
