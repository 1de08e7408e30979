// The relax module: time per flow step (energy and gradient, the metric, the constrained solve,
// the line search and its certificates) at growing sizes, Sobolev against L2 on the same curve.

#include <benchmark/benchmark.h>

#include "taut/catalog/builtin.hpp"
#include "taut/relax/flow.hpp"
#include "taut/relax/tangent_point.hpp"

namespace {

using namespace taut;

// Ten steps from the start (the setup - clearance, first energy - and the line search's growth
// included); the time is per step.
void BM_FlowStep(benchmark::State& state, relax::Metric metric) {
  const geom::Link start = catalog::builtin_curve("trefoil:" + std::to_string(state.range(0)));
  relax::FlowOptions o;
  o.metric = metric;
  o.max_steps = 10;
  o.tolerance = 0;
  long steps = 0;
  for (auto _ : state) {
    geom::Link link = start;
    steps += relax::flow(link, o).steps;
  }
  state.counters["vertices"] = static_cast<double>(state.range(0));
  state.counters["steps"] = static_cast<double>(steps);
  state.SetItemsProcessed(steps);
}

void BM_EnergyAndGradient(benchmark::State& state) {
  const geom::Link link = catalog::builtin_curve("trefoil:" + std::to_string(state.range(0)));
  Eigen::VectorXd g;
  for (auto _ : state) benchmark::DoNotOptimize(relax::tangent_point_energy(link, g));
}

}  // namespace

// items_per_second is steps per second: 1000 / it is the time per step in ms.
BENCHMARK_CAPTURE(BM_FlowStep, sobolev, taut::relax::Metric::sobolev)->Arg(100)->Arg(264)->Arg(1184)->Unit(benchmark::kMillisecond);
BENCHMARK_CAPTURE(BM_FlowStep, l2, taut::relax::Metric::l2)->Arg(100)->Arg(264)->Arg(1184)->Unit(benchmark::kMillisecond);
BENCHMARK(BM_EnergyAndGradient)->Arg(100)->Arg(264)->Arg(1184)->Unit(benchmark::kMillisecond);
