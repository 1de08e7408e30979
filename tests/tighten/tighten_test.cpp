#include "taut/tighten/tighten.hpp"

#include <gtest/gtest.h>

#include "taut/topology/identify.hpp"

#include "support/random_curves.hpp"
#include "support/shared_data.hpp"
#include "taut/catalog/builtin.hpp"
#include "taut/io/curve_file.hpp"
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

TEST(Tighten, TheIsotopyGateRefusesWhatItCannotCertifyAndEveryStepHasItsCertificate) {
  // Steps of up to 2 thicknesses against the cheap test alone (no bisection, no exact check): a
  // trial moving a vertex by half the clearance or more cannot be certified, and the gate must
  // refuse it; the run goes on with the shorter trials it can certify.
  geom::Link link = catalog::parametric_trefoil(60);
  const auto type = topology::identify(link);
  TightenOptions o;
  o.max_steps = 150;
  o.max_step = 2.0;
  o.spectral_steps = false;  // first trials at twice the last step: large ones keep coming
  o.isotopy.max_depth = 0;
  o.isotopy.exact_fallback = false;
  long certified_by_callback = 0;
  const auto s = tighten(link, o, [&](const TightenProgress& p) {
    // Each step the callback sees was certified just now: the count rose by exactly one.
    EXPECT_EQ(p.certified_steps, ++certified_by_callback);
    return true;
  });
  EXPECT_GT(s.steps, 20);
  EXPECT_GT(s.isotopy_refusals, 0);  // the gate had something to catch
  EXPECT_EQ(s.certified_steps, s.steps);
  EXPECT_LT(s.ropelength, s.ropelength_initial);
  EXPECT_TRUE(topology::same_type(type, topology::identify(link)));
  // With the default gate (bisection and the exact check) the same trials are certified.
  geom::Link again = catalog::parametric_trefoil(60);
  o.isotopy = {};
  const auto d = tighten(again, o);
  EXPECT_LT(d.isotopy_refusals, s.isotopy_refusals);
  EXPECT_EQ(d.certified_steps, d.steps);
}

TEST(Tighten, SingleThreadedRunsAreDeterministic) {
  geom::Link a = catalog::parametric_trefoil(90), b = a;
  TightenOptions o;
  o.max_steps = 150;
  tighten(a, o);
  tighten(b, o);
  EXPECT_EQ(a.components[0].vertices, b.components[0].vertices);
}

TEST(Tighten, RescalingAndNewtonCorrectionBothTightenAndNewtonGetsFurther) {
  TightenOptions o;
  o.max_steps = 300;
  geom::Link a = catalog::parametric_trefoil(90), b = a;
  const auto newton = tighten(a, o);
  o.correction = Correction::rescale;
  o.spectral_steps = false;
  const auto rescale = tighten(b, o);
  EXPECT_EQ(newton.steps, 300);
  EXPECT_EQ(rescale.steps, 300);
  EXPECT_LT(rescale.ropelength, 34.0);
  EXPECT_LT(newton.ropelength, rescale.ropelength);
  EXPECT_EQ(newton.failed_corrections, 0);
}

TEST(Tighten, ResumingFromACheckpointRepeatsTheUninterruptedRun) {
  TightenOptions o;
  o.max_steps = 120;
  geom::Link whole = catalog::parametric_trefoil(70);
  geom::Link half = whole;
  const auto full = tighten(whole, o);
  // Stop at step 50, keep what a checkpoint keeps, and continue from it.
  TightenStart saved;
  geom::Link at_checkpoint;
  tighten(half, o, [&](const TightenProgress& p) {
    if (p.step < 50) return true;
    saved = p.checkpoint();
    at_checkpoint = *p.link;
    return false;
  });
  EXPECT_EQ(saved.steps, 50);
  EXPECT_FALSE(saved.previous_positions.empty());
  EXPECT_FALSE(saved.loaded_constraints.empty());
  const auto resumed = tighten(at_checkpoint, o, {}, saved);
  EXPECT_EQ(resumed.steps, full.steps);
  EXPECT_EQ(resumed.ropelength, full.ropelength);
  EXPECT_EQ(at_checkpoint.components[0].vertices, whole.components[0].vertices);
}

TEST(Tighten, EquilateralTermEvensOutTheEdges) {
  // The parametric trefoil sampled uniformly in t has edges that differ by a factor ~1.5.
  auto edge_ratio = [](const geom::Link& l) {
    const auto r = thickness::measure_thickness(l);
    return r.longest_edge / r.shortest_edge;
  };
  geom::Link plain = catalog::parametric_trefoil(80), even = plain;
  ASSERT_GT(edge_ratio(plain), 1.4);
  TightenOptions o;
  o.max_steps = 400;
  tighten(plain, o);
  o.equilateral = 1.0;
  const auto s = tighten(even, o);
  EXPECT_LT(edge_ratio(even), 1.15);
  EXPECT_LT(edge_ratio(even), edge_ratio(plain));
  EXPECT_LT(s.ropelength, 36.0);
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
  TightenOptions wide_kinks;
  wide_kinks.kink_tolerance = 1.5;  // MinRad within 150 % of tau: not a tolerance
  EXPECT_THROW(wide_kinks.validate(), std::invalid_argument);
  wide_kinks.kink_tolerance = 0.05;
  EXPECT_NO_THROW(wide_kinks.validate());
  EXPECT_NE(wide_kinks.to_string().find("kink_tolerance=0.05"), std::string::npos);
}

}  // namespace
}  // namespace taut::tighten

namespace taut::tighten {
namespace {

// Stiffness tau: CThi(tau, l) >= 1 means MinRad >= tau, so the tightened curve's curvature is
// bounded by 1/tau and kinks sit at MinRad = tau; a stiffer rope is longer.
TEST(Tighten, StiffRopeKeepsMinRadAtLeastTau) {
  TightenOptions o;
  o.max_steps = 400;
  geom::Link soft = catalog::parametric_trefoil(90), stiff = soft;
  const auto s1 = tighten(soft, o);
  o.tau = 2;
  const auto s2 = tighten(stiff, o);
  thickness::ThicknessOptions m;
  m.tau = 2;
  const auto r = thickness::measure_thickness(stiff, m);
  EXPECT_GE(r.minrad_min, 2 * (1 - 1e-6));
  EXPECT_GE(thickness::stiff_thickness(r, 2), 1 - 1e-6);
  EXPECT_GT(s2.kinks, 0);  // the curvature bound is active somewhere
  EXPECT_GT(s2.ropelength, s1.ropelength);
}

}  // namespace
}  // namespace taut::tighten

namespace taut::tighten {
namespace {

// From the CC0 4_1 (400 vertices, ~1000 struts at once: nearly dependent constraints) the NNLS
// solves every step and the ropelength never rises above the start's.
TEST(Tighten, AtlasFigureEightKeepsItsRopelengthAndSolvesEveryStep) {
  TAUT_REQUIRE_SHARED(path, "tight_cc0/4_1.tsv");
  geom::Link link = io::read_curve_file(path);
  TightenOptions o;
  o.stop_residual = 1e-5;
  o.max_steps = 5;
  double highest = 0;
  const auto s = tighten(link, o, [&](const TightenProgress& p) {
    highest = std::max(highest, p.ropelength);
    return true;
  });
  EXPECT_EQ(s.steps, 5);
  EXPECT_EQ(s.failed_solves, 0);
  EXPECT_EQ(s.certified_steps, 5);
  EXPECT_LE(highest, 42.0971);
  EXPECT_LT(s.ropelength, s.ropelength_initial);
}

}  // namespace
}  // namespace taut::tighten
