#include "taut/sqp/adsorb.hpp"

#include <gtest/gtest.h>

#include <atomic>
#include <limits>

#include "taut/fem/constraints.hpp"
#include "taut/sqp/scenes.hpp"
#include "taut/topology/isotopy.hpp"

namespace taut::sqp {
namespace {

TEST(AdsorbOptions, ValidateNamesTheBadField) {
  EXPECT_NO_THROW(AdsorbOptions{}.validate());
  auto expect_bad = [](auto change, const char* field) {
    AdsorbOptions o;
    change(o);
    try {
      o.validate();
      ADD_FAILURE() << field << " accepted";
    } catch (const std::invalid_argument& e) {
      EXPECT_NE(std::string(e.what()).find(field), std::string::npos) << e.what();
    }
  };
  expect_bad([](AdsorbOptions& o) { o.thickness = -1; }, "thickness");
  expect_bad([](AdsorbOptions& o) { o.eta = std::nan(""); }, "eta");
  expect_bad([](AdsorbOptions& o) { o.xi = 1.5; }, "xi");
  expect_bad([](AdsorbOptions& o) { o.beta_min = 1; }, "beta_min");
  expect_bad([](AdsorbOptions& o) { o.max_overlap = 1; }, "max_overlap");
  expect_bad([](AdsorbOptions& o) { o.eps0 = 0; }, "eps0");
  expect_bad([](AdsorbOptions& o) { o.momentum = 1; }, "momentum");
  expect_bad([](AdsorbOptions& o) { o.crawl_window = -1; }, "crawl_window");
  expect_bad([](AdsorbOptions& o) { o.crawl_step_ratio = 0.5; }, "crawl_step_ratio");
  expect_bad([](AdsorbOptions& o) { o.guard_contact = 1; }, "guard_contact");
  expect_bad([](AdsorbOptions& o) { o.pre_beta_max = -0.1; }, "pre_beta_max");
  expect_bad([](AdsorbOptions& o) { o.pre_beta_max = 1e-7; }, "beta_min");
  EXPECT_NE(AdsorbOptions{}.to_string().find("beta_max=0.03"), std::string::npos);
}

TEST(AdsorbScenes, InitialCurvesHaveThePublishedLengths) {
  for (const std::string& name : adsorb_scene_names()) {
    const AdsorbScene s = adsorb_scene(name);
    EXPECT_NEAR(fem::element_lengths(s.curve).sum(), s.paper_length, 1e-3) << name;
    EXPECT_NO_THROW(s.options.validate());
  }
  EXPECT_EQ(adsorb_scene("rounded-cube").curve.element_count(), 400);
  EXPECT_EQ(adsorb_scene("genus2", 50).curve.element_count(), 50);
  EXPECT_THROW(adsorb_scene("torus-knot"), std::invalid_argument);
}

// Walker's figure captions and Table 1 for the scenes taut reproduces within them.
void expect_reproduced(const std::string& name, bool hard_contact = true) {
  AdsorbScene s = adsorb_scene(name);
  s.options.hard_contact = hard_contact;
  const AdsorbSummary r = adsorb(s.curve, *s.surface, s.options);
  EXPECT_EQ(r.termination, AdsorbTermination::converged) << name;
  EXPECT_LE(r.b_inf, s.paper_b_inf) << name;
  EXPECT_LE(r.c_inf, s.paper_c_inf) << name;
  EXPECT_GE(r.min_self_distance, 0.97 * 2 * s.options.thickness) << name;
  // Hard contacts keep the strands 2d apart, up to the linearization's second-order error.
  if (hard_contact) EXPECT_GE(r.min_self_distance, 0.999 * 2 * s.options.thickness) << name;
  EXPECT_LE(r.iterations_step1 + r.iterations_step2, s.paper_iterations_step1 + s.paper_iterations_step2) << name;
  // The constraints hold on the returned curve, not only in the summary.
  const Eigen::VectorXd b = fem::element_lengths(s.curve) - fem::element_lengths(adsorb_scene(name).curve);
  EXPECT_LE(fem::linf_norm(b), s.paper_b_inf);
  EXPECT_LE(fem::linf_norm(fem::surface_constraint(s.curve, *s.surface, false).values), s.paper_c_inf);
  ::testing::Test::RecordProperty("iterations", r.iterations_step1 + r.iterations_step2);
  ::testing::Test::RecordProperty("min_self_distance", std::to_string(r.min_self_distance));
}

TEST(Adsorb, TennisBallScene) { expect_reproduced("tennis-ball"); }
TEST(Adsorb, EquipotentialScene) { expect_reproduced("equipotential"); }
TEST(Adsorb, RoundedCubeScene) { expect_reproduced("rounded-cube"); }
// Walker's penalty alone, with taut's overlap control (--soft-contact).
TEST(Adsorb, TennisBallSceneWithThePenaltyAlone) { expect_reproduced("tennis-ball", false); }

// genus2 reconfigures on the surface for hundreds of iterations: with the penalty alone its strands
// slid through each other (closest approach 0.16-0.29); with hard contacts they stay 2d apart
// throughout, and with momentum it ends within Table 1's iterations (1777 without). It ends on
// Walker's own rule, the step size falling below β_min.
TEST(Adsorb, Genus2SceneKeepsItsStrandsApartThroughout) {
  AdsorbScene s = adsorb_scene("genus2");
  double closest = std::numeric_limits<double>::infinity();
  int measured = 0;
  const AdsorbSummary r = adsorb(s.curve, *s.surface, s.options, [&](const AdsorbIteration& it) {
    if (it.stage == 2 && it.iteration % 20 == 0) {
      closest = std::min(closest, min_self_distance(*it.curve));
      ++measured;
    }
    return true;
  });
  EXPECT_TRUE(r.termination == AdsorbTermination::step_too_small || r.termination == AdsorbTermination::converged)
      << termination_name(r.termination);
  EXPECT_GE(measured, 10);
  EXPECT_GE(closest, 0.999 * 2 * s.options.thickness);
  EXPECT_GE(r.min_self_distance, 0.999 * 2 * s.options.thickness);
  EXPECT_LE(r.b_inf, s.paper_b_inf);
  EXPECT_LE(r.c_inf, s.paper_c_inf);
  EXPECT_LE(r.iterations_step1 + r.iterations_step2, s.paper_iterations_step1 + s.paper_iterations_step2);
  ::testing::Test::RecordProperty("iterations", r.iterations_step1 + r.iterations_step2);
}

// §5.1.1: the far end is pulled down 41.7 units onto the sphere. Guard contacts (at half the tube's
// radius) keep the turns from passing through each other while the penalty winds the coil, so
// step (1) takes 0.09 per iteration and ends when the end lands on the coil; the hard contacts of
// step (2)'s second part then space the turns 2d apart. Within Table 1's iterations.
TEST(Adsorb, SphereCoilSceneWindsWithoutPassingWithinTableOnesIterations) {
  AdsorbScene s = adsorb_scene("sphere-coil");
  const double guard = 2 * s.options.guard_contact * s.options.thickness;
  double closest = std::numeric_limits<double>::infinity();
  int measured = 0;
  const AdsorbSummary r = adsorb(s.curve, *s.surface, s.options, [&](const AdsorbIteration& it) {
    if (it.iteration % 25 == 0) {
      closest = std::min(closest, min_self_distance(*it.curve));
      ++measured;
    }
    return true;
  });
  EXPECT_EQ(r.pre_termination, AdsorbTermination::step_too_small);  // the end is blocked by the coil
  EXPECT_GT(r.iterations_step2_hard, 0);
  EXPECT_GE(measured, 30);
  EXPECT_GT(guard, 0);
  EXPECT_GE(closest, 0.99 * guard);
  EXPECT_GE(r.min_self_distance, 0.999 * 2 * s.options.thickness);
  EXPECT_LE(r.b_inf, s.paper_b_inf);
  EXPECT_LE(r.c_inf, s.paper_c_inf);
  EXPECT_LE(r.iterations_step1 + r.iterations_step2, s.paper_iterations_step1 + s.paper_iterations_step2);
  ::testing::Test::RecordProperty("iterations", r.iterations_step1 + r.iterations_step2);
}

// The sphere coil with the penalty alone (no hard or guard contacts): around iteration 400 of
// step (1) the turns pass through each other; with the isotopy check every accepted step is a
// certified motion. Each consecutive pair of accepted curves is certified again here.
TEST(Adsorb, IsotopyCheckRefusesTheStrandPassagesOfThePenaltyAlone) {
  auto uncertified_steps = [](int isotopy_samples) {
    AdsorbScene s = adsorb_scene("sphere-coil");
    s.options.hard_contact = false;
    s.options.contact_after_penalty = false;
    s.options.guard_contact = 0;
    s.options.max_pre_iterations = 430;
    s.options.max_iterations = 0;
    s.options.isotopy_samples = isotopy_samples;
    fem::P2Curve previous = s.curve;
    int bad = 0, steps = 0;
    adsorb(s.curve, *s.surface, s.options, [&](const AdsorbIteration& it) {
      geom::Link a, b;
      a.components.push_back(fem::sample(previous, 4));
      b.components.push_back(fem::sample(*it.curve, 4));
      if (!topology::certify_isotopy(a, b).certified) ++bad;
      ++steps;
      previous = *it.curve;
      return true;
    });
    EXPECT_GT(steps, 300);
    return bad;
  };
  EXPECT_GT(uncertified_steps(0), 0);  // the passages the check must refuse
  EXPECT_EQ(uncertified_steps(4), 0);
}

// The equipotential scene ends step (2) with a crawl: after the full steps only β ≈ β_max / 2048
// is accepted. The crawl rule ends it three such iterations in, where the stall rule alone waits
// for its 20-iteration window; the energy the crawl would still remove is below 1e-6 of itself.
TEST(Adsorb, StepTwoEndsAfterThreeCrawlingSteps) {
  auto run = [](int crawl_window, std::vector<double>& steps) {
    AdsorbScene s = adsorb_scene("equipotential");
    s.options.crawl_window = crawl_window;
    const AdsorbSummary r = adsorb(s.curve, *s.surface, s.options, [&](const AdsorbIteration& it) {
      if (it.stage == 2) steps.push_back(it.step);
      return true;
    });
    EXPECT_EQ(r.termination, AdsorbTermination::converged);
    return r;
  };
  std::vector<double> crawl_steps, stall_steps;
  const AdsorbSummary crawl = run(3, crawl_steps), stall = run(0, stall_steps);
  const double tiny = adsorb_scene("equipotential").options.beta_max / 1024;
  ASSERT_GE(crawl_steps.size(), 3u);
  for (size_t k = crawl_steps.size() - 3; k < crawl_steps.size(); ++k) EXPECT_LE(crawl_steps[k], tiny);
  EXPECT_GT(crawl_steps[crawl_steps.size() - 4], tiny);  // the crawl had just begun
  EXPECT_GE(stall.iterations_step2, crawl.iterations_step2 + 10);
  EXPECT_NEAR(crawl.bending_energy, stall.bending_energy, 1e-6 * stall.bending_energy);
  EXPECT_LE(crawl.b_inf, 1e-12);
  EXPECT_LE(crawl.c_inf, 1e-12);
}

// With Walker's plain penalty the tennis ball's strands overlap by a fifth of 2d; continuing step (2)
// with hard contacts from there pushes them 2d apart. The penalty part is the plain run, step for
// step, and the iterations go on being numbered after it.
TEST(Adsorb, ContactAfterPenaltyPushesTheOverlappingStrandsApart) {
  auto run = [](bool after, std::vector<int>& numbers) {
    AdsorbScene s = adsorb_scene("tennis-ball");
    s.options.hard_contact = false;
    s.options.max_overlap = 0;
    s.options.contact_after_penalty = after;
    const AdsorbSummary r = adsorb(s.curve, *s.surface, s.options, [&](const AdsorbIteration& it) {
      if (it.stage == 2) numbers.push_back(it.iteration);
      return true;
    });
    EXPECT_EQ(r.termination, AdsorbTermination::converged);
    EXPECT_LE(r.b_inf, s.paper_b_inf);
    EXPECT_LE(r.c_inf, s.paper_c_inf);
    return r;
  };
  std::vector<int> soft_numbers, numbers;
  const AdsorbSummary soft = run(false, soft_numbers), after = run(true, numbers);
  const double two_d = 2 * adsorb_scene("tennis-ball").options.thickness;
  EXPECT_LT(soft.min_self_distance, 0.85 * two_d);
  EXPECT_EQ(soft.iterations_step2_hard, 0);
  EXPECT_EQ(static_cast<int>(soft_numbers.size()), soft.iterations_step2);
  EXPECT_GE(after.min_self_distance, 0.999 * two_d);
  EXPECT_GT(after.iterations_step2_hard, 0);
  EXPECT_EQ(after.iterations_step2, soft.iterations_step2 + after.iterations_step2_hard);
  ASSERT_EQ(static_cast<int>(numbers.size()), after.iterations_step2);
  for (size_t k = 0; k < numbers.size(); ++k) EXPECT_EQ(numbers[k], static_cast<int>(k) + 1);
}

// Momentum is for hard contacts only: with the penalty alone the run is the plain one, step for step.
TEST(Adsorb, MomentumIsOffWithThePenaltyAlone) {
  auto run = [](double momentum) {
    AdsorbScene s = adsorb_scene("tennis-ball", 60);
    s.options.hard_contact = false;
    s.options.momentum = momentum;
    s.options.max_pre_iterations = 15;
    s.options.max_iterations = 15;
    const AdsorbSummary r = adsorb(s.curve, *s.surface, s.options);
    return std::make_pair(r.iterations_step1 + r.iterations_step2, Eigen::VectorXd(s.curve.x));
  };
  const auto plain = run(0), with = run(0.95);
  EXPECT_GT(plain.first, 10);
  EXPECT_EQ(plain.first, with.first);
  EXPECT_EQ(plain.second, with.second);
}

// §5.1.1's pulled far end keeps its prescribed velocity (unit speed along −∇φ) with momentum on:
// it moves by exactly β per iteration.
TEST(Adsorb, PulledEndMovesAtItsPrescribedSpeedWithMomentum) {
  AdsorbScene s = adsorb_scene("sphere-coil", 60);
  s.options.hard_contact = true;
  s.options.momentum = 0.95;
  s.options.max_pre_iterations = 8;
  s.options.max_iterations = 0;
  const int far = s.curve.node_count() - 1;
  Eigen::Vector3d last = s.curve.node(far);
  int checked = 0;
  adsorb(s.curve, *s.surface, s.options, [&](const AdsorbIteration& it) {
    if (it.stage != 1) return true;
    const Eigen::Vector3d now = it.curve->node(far);
    EXPECT_NEAR((now - last).norm(), it.step, 1e-9) << "iteration " << it.iteration;
    last = now;
    ++checked;
    return true;
  });
  EXPECT_EQ(checked, 8);
}

// With hard contacts momentum changes the path (and shortens it): the same short run differs.
TEST(Adsorb, MomentumChangesTheStepsWithHardContacts) {
  auto run = [](double momentum) {
    AdsorbScene s = adsorb_scene("tennis-ball", 60);
    s.options.momentum = momentum;
    s.options.max_pre_iterations = 15;
    s.options.max_iterations = 0;
    adsorb(s.curve, *s.surface, s.options);
    return Eigen::VectorXd(s.curve.x);
  };
  EXPECT_GT((run(0) - run(0.95)).norm(), 1e-6);
}

TEST(Adsorb, ProgressCanStopTheRun) {
  AdsorbScene s = adsorb_scene("tennis-ball", 60);
  int calls = 0;
  const AdsorbSummary r = adsorb(s.curve, *s.surface, s.options, [&](const AdsorbIteration& it) {
    EXPECT_EQ(it.stage, 1);
    return ++calls < 3;
  });
  EXPECT_EQ(r.termination, AdsorbTermination::interrupted);
  EXPECT_EQ(calls, 3);
  EXPECT_EQ(r.iterations_step1, 3);
}

TEST(Adsorb, StopFlagEndsTheRunInsideALineSearch) {
  // The flag is read before every trial step, not only between iterations: set from the second
  // iteration's first trial on, the run stops before that trial, with the first iteration's curve.
  AdsorbScene s = adsorb_scene("tennis-ball", 60);
  std::atomic<bool> stop{false};
  Eigen::VectorXd after_first;
  int calls = 0;
  const AdsorbSummary r = adsorb(s.curve, *s.surface, s.options, [&](const AdsorbIteration& it) {
    ++calls;
    after_first = it.curve->x;
    stop = true;
    return true;  // the progress callback itself never asks to stop
  }, &stop);
  EXPECT_EQ(r.termination, AdsorbTermination::interrupted);
  EXPECT_EQ(calls, 1);
  EXPECT_EQ(r.iterations_step1, 1);
  ASSERT_EQ(after_first.size(), s.curve.x.size());
  EXPECT_EQ((s.curve.x - after_first).norm(), 0.0);  // interrupted runs are not projected
}

TEST(Adsorb, RefusesCurvesFarFromTheSurface) {
  AdsorbScene s = adsorb_scene("tennis-ball", 40);
  const surface::Sphere far(fem::Vec3(50, 0, 0), 0.5);
  s.options.max_pre_iterations = 5;
  const AdsorbSummary r = adsorb(s.curve, far, s.options);
  EXPECT_EQ(r.termination, AdsorbTermination::not_near_surface);
  EXPECT_EQ(r.iterations_step2, 0);
}

TEST(Adsorb, WalkersDampedConstraintsAlsoConverge) {
  // Walker's b(q, V) = -B removes the fraction β of the error per step; on a coarse tennis ball
  // the schedule still ends on the sphere with the lengths kept.
  AdsorbScene s = adsorb_scene("tennis-ball");
  s.options.newton_constraints = false;
  s.options.max_overlap = 0;
  s.options.hard_contact = false;  // Walker's method: the penalty alone
  const AdsorbSummary r = adsorb(s.curve, *s.surface, s.options);
  EXPECT_TRUE(r.termination == AdsorbTermination::converged || r.termination == AdsorbTermination::step_too_small)
      << termination_name(r.termination);
  ::testing::Test::RecordProperty("walker_b_inf_sqp", std::to_string(r.b_inf_sqp));
  ::testing::Test::RecordProperty("walker_c_inf_sqp", std::to_string(r.c_inf_sqp));
  EXPECT_LT(r.b_inf_sqp, 1e-4);
  EXPECT_LT(r.c_inf_sqp, 1e-4);
  EXPECT_LT(r.b_inf, 1e-12);
  EXPECT_LT(r.c_inf, 1e-12);
}

}  // namespace
}  // namespace taut::sqp
