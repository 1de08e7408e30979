// Issue 29: `taut tighten FILE -o DIR` with no options, i.e. the library's default pipeline
// (tighten_in_directory's plan), on the inputs of its acceptance: trefoil150 and fig8_180 (from
// ../shared/data/starts), the (2,5) torus knot at 200 vertices and 7_2, 7_4 drawn from their DT
// codes as `taut make` draws them. Counters: Rop_p, residual, CPU seconds, vertices, starts tried.

#include <benchmark/benchmark.h>

#include <cstdlib>
#include <filesystem>
#include <string>

#include "taut/catalog/builtin.hpp"
#include "taut/catalog/diagram_curve.hpp"
#include "taut/geom/resample.hpp"
#include "taut/io/curve_file.hpp"
#include "taut/tighten/pipeline.hpp"
#include "taut/topology/type_check.hpp"

namespace taut {
namespace {

// "file:NAME" (under shared/data/starts), "dt:CODE" or a builtin spec, optionally ":N" vertices.
geom::Link start_curve(const std::string& spec, int vertices, std::string& missing) {
  geom::Link link;
  if (spec.rfind("file:", 0) == 0) {
    const char* env = std::getenv("TAUT_SHARED");
    const auto path = std::filesystem::path(env && *env ? env : TAUT_DEFAULT_SHARED) / "data/starts" / spec.substr(5);
    if (!std::filesystem::exists(path)) {
      missing = path.string() + " not found (set TAUT_SHARED)";
      return link;
    }
    link = io::read_curve_file(path.string());
  } else if (spec.rfind("dt:", 0) == 0) {
    link = catalog::curve_from_pd(catalog::pd_from_dt(catalog::parse_dt_code(spec.substr(3))));
  } else {
    link = catalog::builtin_curve(spec);
  }
  if (vertices > 0)
    for (auto& c : link.components) c = geom::resample(c, vertices);
  return link;
}

void BM_DefaultPipeline(benchmark::State& state, const char* spec, int vertices) {
  std::string missing;
  const geom::Link input = start_curve(spec, vertices, missing);
  if (!missing.empty()) {
    state.SkipWithError(missing.c_str());
    return;
  }
  for (auto _ : state) {
    const auto type = topology::identify_quietly(input);
    tighten::PipelineState st = tighten::start_pipeline(input, tighten::make_plan(input, {}, type));
    const tighten::PipelineResult r = tighten::run_pipeline(st);
    state.counters["rop_p"] = r.summary.ropelength;
    state.counters["residual"] = r.summary.residual;
    state.counters["cpu_s"] = r.summary.cpu_seconds;
    state.counters["vertices"] = r.summary.vertices;
    state.counters["starts"] = static_cast<double>(st.attempts.size());
  }
}
BENCHMARK_CAPTURE(BM_DefaultPipeline, trefoil150, "file:trefoil150.vect", 0)->Unit(benchmark::kSecond)->Iterations(1);
BENCHMARK_CAPTURE(BM_DefaultPipeline, fig8_180, "file:fig8_180.vect", 0)->Unit(benchmark::kSecond)->Iterations(1);
BENCHMARK_CAPTURE(BM_DefaultPipeline, torus_2_5, "torus:2,5", 200)->Unit(benchmark::kSecond)->Iterations(1);
BENCHMARK_CAPTURE(BM_DefaultPipeline, knot_7_2, "dt:4 10 14 12 2 8 6", 0)->Unit(benchmark::kSecond)->Iterations(1);
BENCHMARK_CAPTURE(BM_DefaultPipeline, knot_7_4, "dt:6 10 12 14 4 2 8", 0)->Unit(benchmark::kSecond)->Iterations(1);

}  // namespace
}  // namespace taut
