// Benchmarks of `measure`: thickness (Thi_p, CThi, struts, kinks, rho_G min) and the smooth
// ropelength bound, on parametric trefoils of 10^3 .. 10^5 vertices and on an atlas file.
// Run: build/bin/taut_bench (single-threaded; pin with taskset for stable figures).

#include <benchmark/benchmark.h>

#include <cstdlib>
#include <filesystem>

#include "taut/catalog/builtin.hpp"
#include "taut/io/curve_file.hpp"
#include "taut/thickness/critical_pairs.hpp"
#include "taut/thickness/smooth_bound.hpp"
#include "taut/thickness/thickness.hpp"
#include "taut/tighten/tighten.hpp"

namespace {

using namespace taut;

void BM_MeasureThickness(benchmark::State& state) {
  const auto link = catalog::parametric_trefoil(static_cast<int>(state.range(0)));
  for (auto _ : state) benchmark::DoNotOptimize(thickness::measure_thickness(link));
  state.SetComplexityN(state.range(0));
}
BENCHMARK(BM_MeasureThickness)
    ->RangeMultiplier(10)
    ->Range(1000, 100000)
    ->Unit(benchmark::kMillisecond)
    ->Complexity(benchmark::oNLogN);

void BM_SmoothBound(benchmark::State& state) {
  const auto link = catalog::parametric_trefoil(static_cast<int>(state.range(0)));
  for (auto _ : state) benchmark::DoNotOptimize(thickness::smooth_ropelength_bound(link));
  state.SetComplexityN(state.range(0));
}
BENCHMARK(BM_SmoothBound)
    ->RangeMultiplier(10)
    ->Range(1000, 100000)
    ->Unit(benchmark::kMillisecond)
    ->Complexity(benchmark::oNLogN);

// The 2400-vertex tight trefoil of the atlas (thousands of struts and kinks).
void BM_AtlasTrefoil(benchmark::State& state) {
  const char* env = std::getenv("TAUT_SHARED");
  const std::filesystem::path path =
      std::filesystem::path(env && *env ? env : TAUT_DEFAULT_SHARED) / "data/tight_cc0/3_1.tsv";
  if (!std::filesystem::exists(path)) {
    state.SkipWithError("../shared/data/tight_cc0/3_1.tsv not found (set TAUT_SHARED)");
    return;
  }
  const auto link = io::read_curve_file(path.string());
  const bool smooth = state.range(0) != 0;
  for (auto _ : state) {
    if (smooth) {
      benchmark::DoNotOptimize(thickness::smooth_ropelength_bound(link));
    } else {
      benchmark::DoNotOptimize(thickness::measure_thickness(link));
    }
  }
}
BENCHMARK(BM_AtlasTrefoil)->Arg(0)->Arg(1)->Unit(benchmark::kMillisecond);

// Tree against brute force for the strut set at the same radius, in one run (compare as ratio).
void BM_StrutSet(benchmark::State& state) {
  const auto link = catalog::parametric_trefoil(static_cast<int>(state.range(0)));
  const bool brute = state.range(1) != 0;
  const double radius = 1.3;  // the shortest chord is 1.214; catches the near contacts
  const geom::EdgeTree tree(link);
  const thickness::ArcData arcs(link);
  for (auto _ : state) {
    if (brute) {
      benchmark::DoNotOptimize(thickness::critical_pairs_within_brute_force(link, radius, 2));
    } else {
      benchmark::DoNotOptimize(thickness::critical_pairs_within(link, tree, arcs, radius, 2));
    }
  }
}
BENCHMARK(BM_StrutSet)->ArgsProduct({{1000, 4000}, {0, 1}})->Unit(benchmark::kMillisecond);

// Cost per tightening step: 1500 steps (contacts from step ~150 on) from the parametric trefoil at
// 150 vertices (the trefoil150 start of the baseline), deterministic, so the figure compares across
// commits.
void BM_TightenSteps(benchmark::State& state) {
  const auto start = catalog::parametric_trefoil(static_cast<int>(state.range(0)));
  tighten::TightenOptions options;
  options.max_steps = 1500;
  for (auto _ : state) {
    geom::Link link = start;
    benchmark::DoNotOptimize(tighten::tighten(link, options));
  }
  state.counters["time_per_step"] = benchmark::Counter(
      1500, benchmark::Counter::kIsIterationInvariantRate | benchmark::Counter::kInvert);
}
BENCHMARK(BM_TightenSteps)->Arg(150)->Iterations(3)->Unit(benchmark::kMillisecond);

}  // namespace
