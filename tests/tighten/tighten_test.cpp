#include "taut/tighten/tighten.hpp"

#include <gtest/gtest.h>

#include "support/random_curves.hpp"
#include "taut/catalog/builtin.hpp"
#include "taut/thickness/thickness.hpp"

namespace taut::tighten {
namespace {

TEST(Tighten, RopelengthFallsMonotonicallyAndEveryStepIsCertified) {
  geom::Link link = catalog::parametric_trefoil(120);
  TightenOptions o;
  o.max_steps = 400;
  double last = 1e300;
  int calls = 0;
  const auto s = tighten(link, o, [&](const TightenProgress& p) {
    EXPECT_LT(p.ropelength, last);
    last = p.ropelength;
    ++calls;
    return true;
  });
  EXPECT_EQ(s.termination, Termination::max_steps);
  EXPECT_EQ(s.steps, 400);
  EXPECT_EQ(calls, 400);
  EXPECT_EQ(s.certified_steps, s.steps);
  EXPECT_LT(s.ropelength, 0.75 * s.ropelength_initial);  // 47.5 -> below 35.6
  EXPECT_GT(s.struts, 0);
  // The summary agrees with an independent measurement of the returned curve (unit thickness).
  const auto r = thickness::measure_thickness(link);
  EXPECT_NEAR(r.thickness, 1.0, 1e-9);
  EXPECT_NEAR(r.ropelength, s.ropelength, 1e-9 * s.ropelength);
  EXPECT_EQ(s.multipliers.size(), static_cast<long>(s.final_struts.size() + s.final_kinks.size()));
}

TEST(Tighten, SingleThreadedRunsAreDeterministic) {
  geom::Link a = catalog::parametric_trefoil(90), b = a;
  TightenOptions o;
  o.max_steps = 150;
  tighten(a, o);
  tighten(b, o);
  EXPECT_EQ(a.components[0].vertices, b.components[0].vertices);
}

TEST(Tighten, CallbackCanInterrupt) {
  geom::Link link = catalog::parametric_trefoil(80);
  const auto s =
      tighten(link, TightenOptions{}, [](const TightenProgress& p) { return p.step < 5; });
  EXPECT_EQ(s.termination, Termination::interrupted);
  EXPECT_EQ(s.steps, 5);
}

TEST(Tighten, RejectsSelfIntersectingCurvesAndBadOptions) {
  geom::Link bowtie = test::bowtie();
  EXPECT_THROW(tighten(bowtie, TightenOptions{}), std::invalid_argument);
  TightenOptions bad;
  bad.tau = 0.5;
  geom::Link t = catalog::parametric_trefoil(50);
  EXPECT_THROW(tighten(t, bad), std::invalid_argument);
}

}  // namespace
}  // namespace taut::tighten
