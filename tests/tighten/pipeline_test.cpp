// The tightening pipeline: the automatic plan, the honest stop, and the kink tolerance of a run.

#include "taut/tighten/pipeline.hpp"
#include "taut/tighten/run_directory.hpp"

#include <gtest/gtest.h>

#include "support/shared_data.hpp"
#include "taut/catalog/builtin.hpp"
#include "taut/catalog/curve_spec.hpp"
#include "taut/geom/resample.hpp"
#include "taut/io/curve_file.hpp"
#include "taut/thickness/thickness.hpp"
#include "taut/topology/type_check.hpp"

namespace taut::tighten {
namespace {

PipelineResult run_plan(geom::Link input, const PipelineOptions& o, PipelineState* out = nullptr) {
  const auto type = topology::identify_quietly(input);
  PipelineState st = start_pipeline(input, make_plan(input, o, type));
  PipelineResult r = run_pipeline(st);
  if (out) *out = std::move(st);
  return r;
}

// A crumpled drawing (a trefoil's DT code with a nugatory crossing: Rop_p 439, more than 4x the
// estimate 16 + 7.3 x 3) is relaxed before the plan is made; the catalog's trefoil (Rop_p 47) is
// not; the record survives the checkpoint and shows in the strategy.
TEST(Pipeline, ARoughStartIsRelaxedFirstAndAFairOneIsNot) {
  const geom::Link crumpled = catalog::curve_of_spec("dt:4 8 2 6");
  const auto type = topology::identify_quietly(crumpled);
  ASSERT_GT(thickness::measure_thickness(crumpled).ropelength, kRoughStart * (16 + 7.3 * 3));
  const PipelineState st = begin_pipeline(crumpled, {}, type);
  EXPECT_TRUE(st.plan.relax.done);
  EXPECT_GT(st.plan.relax.steps, 0);
  EXPECT_LT(st.plan.relax.ropelength_after, 0.5 * st.plan.relax.ropelength_before);
  EXPECT_NEAR(st.start.ropelength_initial, st.plan.relax.ropelength_before, 1e-6 * st.start.ropelength_initial);
  EXPECT_EQ(st.input.vertex_count(), crumpled.vertex_count());
  EXPECT_NE(st.plan.strategy.find("relaxed first"), std::string::npos) << st.plan.strategy;
  EXPECT_TRUE(topology::same_type(*type, *topology::identify_quietly(st.input)));
  const PipelineState back = state_from_json(state_to_json(st), "checkpoint");
  EXPECT_TRUE(back.plan.relax.done);
  EXPECT_EQ(back.plan.relax.steps, st.plan.relax.steps);
  EXPECT_EQ(back.plan.relax.ropelength_after, st.plan.relax.ropelength_after);

  const geom::Link fair = catalog::builtin_curve("trefoil:150");
  EXPECT_FALSE(begin_pipeline(fair, {}, topology::identify_quietly(fair)).plan.relax.done);
  PipelineOptions never;
  never.relax = false;
  EXPECT_FALSE(begin_pipeline(crumpled, never, type).plan.relax.done);
}

TEST(Pipeline, AutomaticPlanStartsARoughCurveCoarseWithSqpSteps) {
  const geom::Link rough = catalog::builtin_curve("trefoil:150");
  const Plan plan = make_plan(rough, {}, topology::identify_quietly(rough));
  EXPECT_EQ(plan.tighten.method, Method::newton);
  EXPECT_GE(plan.coarsen, 4);  // ~0.6 vertices per unit of its Rop_p 47
  EXPECT_LE(plan.coarsen, 6);
  ASSERT_GE(plan.stages.size(), 2u);
  EXPECT_EQ(plan.stages.front().kind, StageKind::coarsen);
  EXPECT_EQ(plan.stages[plan.stages.size() - 2].kind, StageKind::restore);
  EXPECT_EQ(plan.stages.back().kind, StageKind::polish);  // skipped at run time: 150 vertices suffice
  EXPECT_EQ(plan.stages.back().value, kMinimumResolution);
  for (size_t k = 0; k + 1 < plan.stages.size(); ++k) EXPECT_EQ(plan.stages[k].attempt, 0);  // one start
  EXPECT_NE(plan.strategy.find("coarse start on every"), std::string::npos) << plan.strategy;
  // What the caller fixes is kept.
  PipelineOptions fixed;
  fixed.coarsen = 1;
  fixed.method = Method::gradient;
  const Plan given = make_plan(rough, fixed, topology::identify_quietly(rough));
  EXPECT_EQ(given.tighten.method, Method::gradient);
  ASSERT_EQ(given.stages.size(), 2u);
  EXPECT_EQ(given.stages[0].kind, StageKind::plain);
  EXPECT_EQ(given.stages[1].kind, StageKind::polish);
  fixed.resolution = 0;
  EXPECT_EQ(make_plan(rough, fixed, topology::identify_quietly(rough)).stages.size(), 1u);
}

TEST(Pipeline, FromFiveCrossingsSeveralCoarseStartsAreTriedAndTheBestKept) {
  geom::Link start = catalog::builtin_curve("torus:2,5");  // 5_1
  for (auto& c : start.components) c = geom::resample(c, 200);
  const auto type = topology::identify_quietly(start);
  const Plan plan = make_plan(start, {}, type);
  std::vector<int> ks;
  for (const Stage& st : plan.stages)
    if (st.kind == StageKind::coarsen) ks.push_back(st.coarsen);
  EXPECT_EQ(ks, coarse_start_candidates(ks[0]));  // all of them keep the type of a (2,5) torus knot
  for (size_t k = 1; k < ks.size(); ++k) EXPECT_GT(ks[k], ks[k - 1]);  // each coarser
  EXPECT_NE(plan.strategy.find("the best kept"), std::string::npos) << plan.strategy;
  // Run with a small step budget: every start is recorded, the result is the best one's.
  PipelineOptions o;
  o.tighten.max_steps = 40;
  PipelineState st = start_pipeline(start, make_plan(start, o, type));
  const PipelineResult r = run_pipeline(st);
  ASSERT_EQ(st.attempts.size(), coarse_start_candidates(plan.coarsen).size());
  double best = 1e300;
  for (const auto& a : st.attempts) {
    EXPECT_EQ(a.type_preserved, true);
    best = std::min(best, a.ropelength);
  }
  EXPECT_EQ(st.attempts[static_cast<size_t>(st.best_attempt)].ropelength, best);
  EXPECT_NEAR(r.summary.ropelength, best, 1e-9 * best);  // measured again on the kept curve
  EXPECT_NEAR(thickness::measure_thickness(st.link).ropelength, best, 1e-6 * best);
  EXPECT_EQ(r.summary.steps, st.attempts.back().steps);  // the counters are the whole run's
}

TEST(Pipeline, ACoarseResultIsPolishedToTheMinimumResolution) {
  // 40 vertices of a trefoil: 1.2 per unit of its tight ropelength, refined to 4 at the end.
  const geom::Link coarse = catalog::builtin_curve("trefoil:40");
  PipelineOptions o;
  o.tighten.max_steps = 300;
  PipelineState st;
  const PipelineResult r = run_plan(coarse, o, &st);
  ASSERT_FALSE(st.records.empty());
  EXPECT_EQ(st.records.back().stage.kind, StageKind::polish);
  EXPECT_GE(r.summary.vertices, 0.95 * kMinimumResolution * r.summary.ropelength);
  EXPECT_EQ(st.link.vertex_count(), r.summary.vertices);
  ASSERT_TRUE(r.type_initial && r.type_final);
  EXPECT_TRUE(topology::same_type(*r.type_initial, *r.type_final));
  // Off with resolution 0: the input's 40 vertices.
  o.resolution = 0;
  const PipelineResult plain = run_plan(coarse, o);
  EXPECT_EQ(plain.summary.vertices, 40);
}

// A run whose starts would use up its time limit still ends polished to the minimum resolution:
// the starts stop at (1 - kPolishShare) of the limit. (7_2 as the atlas draws it: the second of
// its four starts was still running at the limit, and the run ended at 2.6 vertices per unit.)
TEST(Pipeline, ARunOutOfTimeStillEndsAtTheMinimumResolution) {
  const geom::Link drawn = catalog::curve_of_spec("dt:4 10 14 12 2 8 6");  // 7_2, drawn without the shared data
  PipelineOptions o;
  o.tighten.time_limit = 3;
  PipelineState st;
  const PipelineResult r = run_plan(drawn, o, &st);
  ASSERT_FALSE(st.records.empty());
  EXPECT_LT(st.attempts.size(), coarse_start_candidates(st.plan.coarsen).size());  // the starts were cut short
  EXPECT_EQ(st.records.back().stage.kind, StageKind::polish);
  EXPECT_GE(r.summary.vertices, 0.95 * kMinimumResolution * r.summary.ropelength);
  EXPECT_LE(r.summary.cpu_seconds, o.tighten.time_limit + 0.5);
  ASSERT_TRUE(r.type_initial && r.type_final);
  EXPECT_TRUE(topology::same_type(*r.type_initial, *r.type_final));
}

TEST(Pipeline, NearlyCriticalStartIsTightenedAsItIs) {
  TAUT_REQUIRE_SHARED(path, "tight_cc0/4_1.tsv");
  const geom::Link tight = io::read_curve_file(path);
  const Plan plan = make_plan(tight, {}, topology::identify_quietly(tight));
  EXPECT_EQ(plan.coarsen, 1) << plan.strategy;
  EXPECT_NE(plan.strategy.find("nearly critical"), std::string::npos) << plan.strategy;
}

TEST(Pipeline, AMistypedRefinementIsRefusedBeforeItAllocates) {
  // --refine 1e6 resampled toward 5e7 vertices (7.4 GB).
  PipelineOptions o;
  o.refine = {1e6};
  const geom::Link curve = catalog::builtin_curve("trefoil:60");
  PipelineState st = start_pipeline(curve, make_plan(curve, o, topology::identify_quietly(curve)));
  try {
    run_pipeline(st);
    FAIL() << "refined";
  } catch (const std::invalid_argument& e) {
    EXPECT_NE(std::string(e.what()).find("at most 1000000"), std::string::npos) << e.what();
  }
}

TEST(Pipeline, RefusedCoarseningIsAnError) {
  PipelineOptions o;
  o.coarsen = 10;
  const geom::Link small = catalog::builtin_curve("trefoil:60");
  EXPECT_THROW(make_plan(small, o, topology::identify_quietly(small)), std::invalid_argument);
  o.coarsen = 0;
  EXPECT_THROW(o.validate(), std::invalid_argument);
}

// The ropelength of `link` after `steps` more SQP steps with no stop test: how far it still falls.
double fall_after(geom::Link link, long steps) {
  TightenOptions o;
  o.method = Method::newton;
  o.stop_residual = 0;
  o.plateau_window = 0;
  o.max_steps = steps;
  const double before = thickness::measure_thickness(link).ropelength;
  const TightenSummary s = tighten(link, o);
  EXPECT_EQ(s.steps, steps);
  return (before - s.ropelength) / before;
}

// The (2,5) torus knot at 200 vertices shows a residual below 1e-3 at 48.26 while it is still
// falling to 47.26: the residual alone called that converged. The default run must not.
TEST(Pipeline, NoConvergedRunIsStillFalling) {
  geom::Link start = catalog::builtin_curve("torus:2,5");  // as `taut make torus:2,5 --vertices 200`
  for (auto& c : start.components) c = geom::resample(c, 200);
  PipelineState st;
  const PipelineResult r = run_plan(start, {}, &st);
  ASSERT_EQ(r.summary.termination, Termination::converged);
  EXPECT_NE(r.summary.stop_test.find("fell"), std::string::npos) << r.summary.stop_test;
  EXPECT_LE(r.summary.ropelength, 47.28);
  EXPECT_EQ(r.summary.vertices, 200);
  EXPECT_LT(fall_after(st.link, 300), 1e-4);
  // The residual test alone stops where 300 more steps still lower it by more than 0.1 %: the
  // test above has something to catch.
  PipelineOptions residual_only;
  residual_only.coarsen = 1;
  residual_only.tighten.plateau_window = 0;
  PipelineState early;
  const PipelineResult e = run_plan(start, residual_only, &early);
  ASSERT_EQ(e.summary.termination, Termination::converged);
  EXPECT_GT(fall_after(early.link, 300), 1e-3) << e.summary.ropelength;
}

TEST(Pipeline, KinkToleranceSurvivesTheNewtonCorrection) {
  // A stiff rope (tau 2) is curvature-limited; with a 20 % kink tolerance every step's kink set
  // is the one measured with it, also after a Newton correction (whose report the next step reuses).
  geom::Link link = catalog::builtin_curve("trefoil:80");
  TightenOptions o;
  o.tau = 2;
  o.kink_tolerance = 0.2;
  o.max_steps = 40;
  thickness::ThicknessOptions measure;
  measure.tau = o.tau;
  measure.tolerance = o.active_tolerance;
  measure.kink_tolerance = o.kink_tolerance;
  measure.contact_radius = 1.0;
  measure.rho_g = false;
  int expected = -1, compared = 0, mismatched = 0, corrected = 0;
  tighten(link, o, [&](const TightenProgress& p) {
    if (expected >= 0) {
      ++compared;
      mismatched += p.kinks != expected;
    }
    corrected += p.corrections > 0;
    expected = static_cast<int>(thickness::measure_thickness(*p.link, measure).kinks.size());
    return true;
  });
  EXPECT_GT(compared, 30);
  EXPECT_GT(corrected, 10);
  EXPECT_EQ(mismatched, 0);
}

}  // namespace
}  // namespace taut::tighten
