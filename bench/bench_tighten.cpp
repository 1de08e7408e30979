// Issue 9: the first-order method and `--method newton` side by side in one process, on the same
// inputs, to the same stop rule (residual <= 3.3e-4, ridgerunner's trefoil150 figure), each
// capped at 60 CPU s. Counters: CPU seconds, Rop_p and residual of each, and the ratio of CPU
// times (gradient / newton; a capped gradient run makes the ratio a lower bound).

#include <benchmark/benchmark.h>

#include <cstdlib>
#include <filesystem>

#include "taut/io/curve_file.hpp"
#include "taut/tighten/tighten.hpp"

namespace taut {
namespace {

void BM_GradientAgainstNewton(benchmark::State& state, const char* start) {
  const char* env = std::getenv("TAUT_SHARED");
  const auto path = std::filesystem::path(env && *env ? env : TAUT_DEFAULT_SHARED) / "data/starts" / start;
  if (!std::filesystem::exists(path)) {
    state.SkipWithError((path.string() + " not found (set TAUT_SHARED)").c_str());
    return;
  }
  const geom::Link input = io::read_curve_file(path.string());
  auto run = [&](tighten::Method method) {
    geom::Link link = input;
    tighten::TightenOptions o;
    o.method = method;
    o.stop_residual = 3.3e-4;
    o.time_limit = 60;
    return tighten::tighten(link, o);
  };
  for (auto _ : state) {
    const auto g = run(tighten::Method::gradient);
    const auto n = run(tighten::Method::newton);
    state.counters["gradient_cpu_s"] = g.cpu_seconds;
    state.counters["newton_cpu_s"] = n.cpu_seconds;
    state.counters["gradient_rop"] = g.ropelength;
    state.counters["newton_rop"] = n.ropelength;
    state.counters["gradient_residual"] = g.residual;
    state.counters["newton_residual"] = n.residual;
    state.counters["cpu_ratio"] = g.cpu_seconds / n.cpu_seconds;
  }
}
BENCHMARK_CAPTURE(BM_GradientAgainstNewton, trefoil150, "trefoil150.vect")->Unit(benchmark::kSecond)->Iterations(1);
BENCHMARK_CAPTURE(BM_GradientAgainstNewton, trefoil300, "trefoil300.vect")->Unit(benchmark::kSecond)->Iterations(1);
BENCHMARK_CAPTURE(BM_GradientAgainstNewton, fig8_180, "fig8_180.vect")->Unit(benchmark::kSecond)->Iterations(1);

}  // namespace
}  // namespace taut
