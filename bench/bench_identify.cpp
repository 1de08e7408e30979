// Benchmarks of identification: a 2400-vertex curve (the CC0 tight trefoil, or a parametric one
// when the shared data is absent), end to end and by stage. Target: < 100 ms on one core.

#include <benchmark/benchmark.h>

#include <cstdlib>
#include <filesystem>

#include "taut/catalog/builtin.hpp"
#include "taut/io/curve_file.hpp"
#include "taut/topology/homfly.hpp"
#include "taut/topology/identify.hpp"
#include "taut/topology/projection.hpp"
#include "taut/topology/simplify.hpp"

namespace {

using namespace taut;

geom::Link curve_2400() {
  const char* env = std::getenv("TAUT_SHARED");
  const std::filesystem::path p =
      std::filesystem::path(env && *env ? env : TAUT_DEFAULT_SHARED) / "data/tight_cc0/3_1.tsv";
  if (std::filesystem::exists(p)) return io::read_curve_file(p.string());
  return catalog::parametric_trefoil(2400);
}

void BM_Identify2400(benchmark::State& state) {
  const geom::Link link = curve_2400();
  (void)topology::InvariantTable::builtin();  // parsed once per process, as in the CLI
  for (auto _ : state) benchmark::DoNotOptimize(topology::identify(link));
}
BENCHMARK(BM_Identify2400)->Unit(benchmark::kMillisecond);

void BM_Project2400(benchmark::State& state) {
  const geom::Link link = curve_2400();
  for (auto _ : state) benchmark::DoNotOptimize(topology::project(link));
}
BENCHMARK(BM_Project2400)->Unit(benchmark::kMillisecond);

void BM_TableParse(benchmark::State& state) {
  for (auto _ : state)
    benchmark::DoNotOptimize(topology::InvariantTable::parse(topology::InvariantTable::builtin().to_tsv(), "t"));
}
BENCHMARK(BM_TableParse)->Unit(benchmark::kMillisecond);

}  // namespace
