// Walker's adsorption scenes end to end, and the time of one SQP iteration as the number of P2
// elements grows (issue 5: each scene <= 5 s on one core; near-linear growth per iteration).

#include <benchmark/benchmark.h>

#include <chrono>
#include <cmath>
#include <vector>

#include "taut/sqp/adsorb.hpp"
#include "taut/sqp/inflate.hpp"
#include "taut/sqp/scenes.hpp"

namespace {

using namespace taut;

void BM_AdsorbScene(benchmark::State& state, const char* name) {
  for (auto _ : state) {
    sqp::AdsorbScene s = sqp::adsorb_scene(name);
    const sqp::AdsorbSummary r = sqp::adsorb(s.curve, *s.surface, s.options);
    state.counters["iterations"] = r.iterations_step1 + r.iterations_step2;
    state.counters["min_self_distance"] = r.min_self_distance;
    state.counters["C_inf"] = r.c_inf;
  }
  state.SetLabel(name);
}
BENCHMARK_CAPTURE(BM_AdsorbScene, tennis_ball, "tennis-ball")->Unit(benchmark::kSecond)->Iterations(1);
BENCHMARK_CAPTURE(BM_AdsorbScene, equipotential, "equipotential")->Unit(benchmark::kSecond)->Iterations(1);
BENCHMARK_CAPTURE(BM_AdsorbScene, rounded_cube, "rounded-cube")->Unit(benchmark::kSecond)->Iterations(1);
BENCHMARK_CAPTURE(BM_AdsorbScene, genus2, "genus2")->Unit(benchmark::kSecond)->Iterations(1);
BENCHMARK_CAPTURE(BM_AdsorbScene, sphere_coil, "sphere-coil")->Unit(benchmark::kSecond)->Iterations(1);

// Step-(2) iterations on the tennis-ball sphere with N elements, from a gently waving curve on
// it (curvature radius above d everywhere, as at equilibrium: Walker's start curves turn tighter
// than d at their crests, where the proximity work grows with (d / h)²). The time per iteration
// is that between the first and the last accepted iteration, from the progress callback (the
// end-of-run summary, e.g. the shortest doubly-critical chord, is not part of an iteration).
struct IterationTiming {
  double seconds_per_iteration = 0;
  int iterations = 0;
  long trials = 0;
};

IterationTiming time_iterations(int elements, int iterations, bool hard_contact) {
  sqp::AdsorbScene s = sqp::adsorb_scene("tennis-ball", 2);
  s.curve = fem::interpolate([](double t) {
    const double u = 2 * M_PI * t;
    const fem::Vec3 x(1.2 * std::cos(u), 1.2 * std::sin(u), 0.5 * std::sin(3 * u));
    return fem::Vec3(1.3 * x.normalized());  // on the sphere: step 2 starts attached
  }, elements, true);
  s.options.max_pre_iterations = 0;
  s.options.max_iterations = iterations;
  s.options.max_overlap = 0;
  s.options.final_projection = false;
  s.options.hard_contact = hard_contact;
  std::vector<std::chrono::steady_clock::time_point> at;
  const sqp::AdsorbSummary r = sqp::adsorb(s.curve, *s.surface, s.options, [&](const sqp::AdsorbIteration&) {
    at.push_back(std::chrono::steady_clock::now());
    return true;
  });
  IterationTiming t;
  t.iterations = static_cast<int>(at.size());
  t.trials = r.factorizations;
  if (at.size() >= 2)
    t.seconds_per_iteration = std::chrono::duration<double>(at.back() - at.front()).count() / (at.size() - 1);
  return t;
}

void BM_AdsorbIteration(benchmark::State& state) {
  const int elements = static_cast<int>(state.range(0));
  for (auto _ : state) {
    const IterationTiming t = time_iterations(elements, 11, state.range(1) != 0);
    if (t.iterations < 3) {
      state.SkipWithError("fewer than 3 iterations: nothing to time");
      break;
    }
    state.SetIterationTime(t.seconds_per_iteration);
    state.counters["iterations"] = t.iterations;
    state.counters["trials"] = static_cast<double>(t.trials);
  }
  state.SetComplexityN(elements);
}
// Second argument: hard self-contact on (1, the default) or off (0, the penalty alone).
BENCHMARK(BM_AdsorbIteration)->ArgsProduct({{200, 2000, 20000}, {1, 0}})->ArgNames({"elements", "hard_contact"})
    ->Unit(benchmark::kMillisecond)->Iterations(1)->UseManualTime();

}  // namespace

namespace {

// Walker's trefoil inflation (§5.2: 200 elements, d = 0.5, η = 10; issue 6: <= 30 s on one core).
void BM_InflateTrefoil(benchmark::State& state) {
  for (auto _ : state) {
    taut::fem::P2Curve c = taut::sqp::walker_trefoil(200);
    taut::sqp::InflateOptions o;
    o.inner.walker_sensitivity = true;  // as taut inflate by default
    o.inner.exact_bending_gradient = false;
    const taut::sqp::InflateSummary s = taut::sqp::inflate(c, o);
    state.counters["ropelength_initial"] = s.ropelength_initial;
    state.counters["ropelength_final"] = s.ropelength_final;
    state.counters["outer"] = s.outer_iterations;
  }
}
BENCHMARK(BM_InflateTrefoil)->Unit(benchmark::kSecond)->Iterations(1);

}  // namespace
