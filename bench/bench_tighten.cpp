// Issue 9: the first-order method and `--method newton` side by side in one process, on the same
// inputs, to the same stop rule (residual <= 3.3e-4, ridgerunner's trefoil150 figure), each
// capped at 60 CPU s. Counters: CPU seconds, Rop_p and residual of each, and the ratio of CPU
// times (gradient / newton; a capped gradient run makes the ratio a lower bound).

#include <benchmark/benchmark.h>

#include <chrono>
#include <cstdlib>
#include <filesystem>

#include "taut/io/curve_file.hpp"
#include "taut/thickness/thickness.hpp"
#include "taut/tighten/rigidity.hpp"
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

// The constrained gradient of ridgerunner's 2400-vertex tight trefoil (tight_cc0/3_1.tsv,
// 13 431 struts within 1e-4, more columns than coordinates, nearly dependent): block pivoting
// with raised regularization (the solver before the interior-point method) against the
// interior-point method, in one process. Counters: seconds and residual of each, their ratio.
void BM_NnlsOnTheTightTrefoil(benchmark::State& state) {
  const char* env = std::getenv("TAUT_SHARED");
  const auto path = std::filesystem::path(env && *env ? env : TAUT_DEFAULT_SHARED) /
                    "data/tight_cc0/3_1.tsv";
  if (!std::filesystem::exists(path)) {
    state.SkipWithError((path.string() + " not found (set TAUT_SHARED)").c_str());
    return;
  }
  geom::Link link = io::read_curve_file(path.string());
  thickness::ThicknessOptions t;
  t.contact_radius = 1.0;
  t.rho_g = false;
  const double radius = thickness::measure_thickness(link, t).thickness;
  for (auto& c : link.components) c.vertices /= radius;
  const auto report = thickness::measure_thickness(link, t);
  const auto A = tighten::rigidity_matrix(link, report.struts, report.kinks);
  const Eigen::VectorXd g = tighten::length_gradient(link);
  auto timed = [&](bool interior_point, double& residual) {
    tighten::NnlsOptions o;
    o.interior_point = interior_point;
    const auto t0 = std::chrono::steady_clock::now();
    residual = tighten::constrained_gradient(A, g, o).residual;
    return std::chrono::duration<double>(std::chrono::steady_clock::now() - t0).count();
  };
  for (auto _ : state) {
    double r_ipm = 0, r_piv = 0;
    const double ipm = timed(true, r_ipm);
    const double piv = timed(false, r_piv);
    state.counters["struts"] = static_cast<double>(report.struts.size());
    state.counters["interior_point_s"] = ipm;
    state.counters["pivoting_s"] = piv;
    state.counters["interior_point_residual"] = r_ipm;
    state.counters["pivoting_residual"] = r_piv;
    state.counters["ratio"] = piv / ipm;
  }
}
BENCHMARK(BM_NnlsOnTheTightTrefoil)->Unit(benchmark::kSecond)->Iterations(1);

}  // namespace
}  // namespace taut
