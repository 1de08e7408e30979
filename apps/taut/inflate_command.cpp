// `taut inflate`: Walker's knot inflation (Algorithm 3), optionally handed to `taut tighten`.
// Writes final.vect, final.json, log.csv, f.csv and summary.json into RUNDIR (and with
// --then-tighten the tightener's run in RUNDIR/tighten/).

#include <atomic>
#include <chrono>
#include <csignal>
#include <filesystem>
#include <fmt/format.h>
#include <fstream>
#include <iostream>
#include <memory>
#include <nlohmann/json.hpp>
#include <unistd.h>

#include "commands.hpp"
#include "curve_input.hpp"
#include "taut/catalog/curve_spec.hpp"
#include "run_dir.hpp"
#include "type_check.hpp"
#include "taut/report/frames.hpp"
#include "taut/fem/global_curvature.hpp"
#include "taut/geom/resample.hpp"
#include "taut/io/curve_file.hpp"
#include "taut/sqp/inflate.hpp"

namespace taut::cli {
namespace {

namespace fs = std::filesystem;

std::atomic<bool> g_stop{false};
void request_stop(int) { g_stop.store(true); }

struct InflateArgs {
  std::string input, format, rundir;
  int elements = 200;
  double phase = 0;
  int tighten_vertices = 150;
  bool then_tighten = false, force = false, walker_sensitivity = true, report = false;
  sqp::InflateOptions options;
};

const std::vector<std::string> kOutputs = {"final.vect", "final.json", "log.csv", "f.csv",
                                           "summary.json", "inflated.vect", "tighten", "frames.json", "report.html"};

// The scene `trefoil` (Walker (82)) or a closed curve file resampled to P2 elements.
fem::P2Curve load_knot(const InflateArgs& a) {
  if (a.input == "trefoil") return sqp::walker_trefoil(a.elements, a.phase);
  const geom::Link link = load_curve(a.input, a.format);
  if (link.component_count() != 1 || !link.components[0].closed)
    throw std::invalid_argument("expected one closed component (a knot)");
  return fem::from_spline(link.components[0], a.elements);
}

// The coarse start of `tighten --coarsen K` keeps about 30 vertices (5 for the 150-gon).
nlohmann::json run_tighten(const fs::path& dir, int vertices, bool report) {
  const std::string self = fs::read_symlink("/proc/self/exe").string();
  const int coarsen = std::max(1, vertices / 30);
  const std::string cmd = fmt::format("'{}' tighten '{}' --coarsen {} -o '{}'{} > '{}' 2>&1", self,
                                      (dir / "inflated.vect").string(), coarsen, (dir / "tighten").string(),
                                      report ? " --report" : "",
                                      (dir / "tighten.log").string());
  const int status = std::system(cmd.c_str());
  std::ifstream in(dir / "tighten" / "summary.json");
  fs::remove(dir / "tighten.log");
  if (status != 0 || !in) return nullptr;
  return nlohmann::json::parse(in, nullptr, false);
}

int run_inflate(InflateArgs& a) {
  if (a.elements < 6) {
    std::cerr << "taut inflate: --elements must be at least 6\n";
    return kExitBadInput;
  }
  if (!(a.phase >= 0 && a.phase < 1) || (a.phase != 0 && a.input != "trefoil")) {
    std::cerr << "taut inflate: --phase must lie in [0, 1) and is for the scene trefoil only\n";
    return kExitBadInput;
  }
  a.options.inner.walker_sensitivity = a.walker_sensitivity;
  a.options.inner.exact_bending_gradient = !a.walker_sensitivity;
  if (!options_valid_or_report("inflate", a.options)) return kExitBadInput;
  fem::P2Curve curve;
  try {
    curve = load_knot(a);
  } catch (const io::ParseError& e) {
    std::cerr << e.what() << "\n";
    return kExitBadInput;
  } catch (const std::exception& e) {
    std::cerr << a.input << ": " << e.what() << "\n";
    return kExitBadInput;
  }
  if (const std::string problem =
          check_run_directory(a.rundir, kOutputs, a.force, "use --force to replace a run's results");
      !problem.empty()) {
    std::cerr << problem << "\n";
    return kExitBadInput;
  }
  if (const std::string problem = check_run_directory_writable(a.rundir, "summary.json"); !problem.empty()) {
    std::cerr << "taut inflate: " << problem << "\n";
    return kExitRunFailed;
  }
  const bool terminal = isatty(STDERR_FILENO);
  std::string log = "outer_iteration,inner_iterations,ropelength,rho_g_min,rho_g_spread,gamma\n";
  report::FrameRecorder frames(100);  // for the report's player, one per accepted outer iteration
  auto frame = [&](long at, const fem::P2Curve& c) {
    geom::Link l;
    l.components.push_back(fem::sample(c, 1));
    frames.record(at, l);
  };
  frame(-1, curve);  // the start, before the first minimization (outer iteration 0)
  const auto type_initial = identify_quietly(curve);
  long last_outer = 0;
  auto progress = [&](const sqp::InflateIteration& it) {
    last_outer = it.outer;
    if (frames.wants(it.outer) && it.curve) frame(it.outer, *it.curve);
    log += fmt::format("{},{},{:.12g},{:.12g},{:.6e},{:.6e}\n", it.outer, it.inner_iterations, it.ropelength,
                       it.rho_min, it.rho_spread, it.gamma);
    if (terminal)
      std::cerr << fmt::format("\router {:>4}  rope-length {:.6f}  min rho_G {:.6f}  spread {:.2e}   ", it.outer,
                               it.ropelength, it.rho_min, it.rho_spread);
    return !g_stop.load();
  };
  std::signal(SIGINT, request_stop);
  std::signal(SIGTERM, request_stop);
  const auto t0 = std::chrono::steady_clock::now();
  const sqp::InflateSummary s = sqp::inflate(curve, a.options, progress);
  if (terminal) std::cerr << "\n";
  const double wall = std::chrono::duration<double>(std::chrono::steady_clock::now() - t0).count();

  const fs::path dir(a.rundir);
  fs::create_directories(dir);
  geom::Link out;
  out.components.push_back(fem::sample(curve, 8));
  io::write_curve_file((dir / "final.vect").string(), out, io::CurveFormat::vect, true);
  io::write_file_atomically((dir / "final.json").string(), p2_curve_json(curve, {{"thickness", a.options.thickness}}).dump(1) + "\n", true);
  io::write_file_atomically((dir / "log.csv").string(), log, true);
  std::string fcsv = "node,arclength,f,rho_g\n";
  {
    const Eigen::VectorXd len = fem::element_lengths(curve);
    double s_at = 0;
    for (int i = 0; i < curve.node_count(); ++i) {
      fcsv += fmt::format("{},{:.10g},{:.12g},{:.12g}\n", i, s_at, s.f[i], s.rho_g[i]);
      s_at += 0.5 * len[i / 2];  // nodes are at the ends and parameter midpoints of the elements
    }
  }
  io::write_file_atomically((dir / "f.csv").string(), fcsv, true);
  nlohmann::json summary = {
      {"input", a.input},
      {"elements", curve.element_count()},
      {"length", s.length},
      {"thickness", a.options.thickness},
      {"eta", a.options.eta},
      {"ropelength_initial", s.ropelength_initial},
      {"ropelength_final", s.ropelength_final},
      {"rho_g_min", s.rho_g_min},
      {"rho_g_spread", s.rho_g_spread},
      {"outer_iterations", s.outer_iterations},
      {"inner_iterations", s.inner_iterations},
      {"wall_seconds", wall},
      {"termination", sqp::termination_name(s.termination)},
      {"options", a.options.to_string()},
  };
  const auto type_final = identify_quietly(curve);
  add_type_check(summary, type_initial, type_final, false);
  if (a.input == "trefoil") {
    summary["phase"] = a.phase;
    summary["paper"] = {{"ropelength_initial", 37.4971539641}, {"ropelength_final", 33.7484406674},
                        {"outer_iterations", 56}, {"inner_iterations", 1126}};
  }
  if (a.then_tighten) {
    // The polygon: the inflated curve resampled at equal arc length, scaled to thickness 1/2
    // as the tightener's outputs are.
    geom::Link polygon;
    polygon.components.push_back(geom::resample(fem::sample(curve, 8), a.tighten_vertices));
    io::write_curve_file((dir / "inflated.vect").string(), polygon, io::CurveFormat::vect, true);
    const nlohmann::json t = run_tighten(dir, a.tighten_vertices, a.report);
    if (t.is_null() || t.is_discarded()) {
      std::cerr << "taut inflate: the tightening run in " << (dir / "tighten").string() << " failed\n";
      summary["tighten"] = nullptr;
    } else {
      summary["tighten"] = t;
      summary["ropelength_tightened"] = t.value("ropelength", 0.0);
    }
  }
  io::write_file_atomically((dir / "summary.json").string(), summary.dump(2) + "\n", true);
  frame(last_outer, curve);
  io::write_file_atomically((dir / "frames.json").string(), frames.to_json("outer iteration"), true);
  std::cout << fmt::format("{}: rope-length {:.6f} -> {:.6f} (|Σ| / min ρ_G), {} outer / {} inner iterations ({}), {:.1f} s\n",
                           a.input, s.ropelength_initial, s.ropelength_final, s.outer_iterations, s.inner_iterations,
                           sqp::termination_name(s.termination), wall);
  std::cout << type_line(type_initial, type_final, false);
  if (s.rho_g_min < 0.25 * a.options.thickness)
    std::cerr << fmt::format("taut inflate: warning: strands pressed into each other (min rho_G {:.3g} < d / 4 = {:.3g}): "
                             "the tube is too thick for this curve's length; try a smaller --thickness\n",
                             s.rho_g_min, 0.25 * a.options.thickness);
  if (summary.contains("ropelength_tightened"))
    std::cout << fmt::format("tightened: Rop_p {:.6f} ({} vertices, {}/tighten/)\n",
                             summary["ropelength_tightened"].get<double>(), a.tighten_vertices, a.rundir);
  std::cout << "results in " << a.rundir << "/ (final.vect, final.json, log.csv, f.csv, summary.json, frames.json)\n";
  if (a.report) {
    if (const int code = write_report_file(a.rundir, "", true); code != kExitOk) return code;
  }
  return summary.contains("tighten") && summary["tighten"].is_null() ? kExitRunFailed : kExitOk;
}

}  // namespace

std::function<int()> add_inflate_command(CLI::App& app) {
  auto a = std::make_shared<InflateArgs>();
  CLI::App* cmd = app.add_subcommand("inflate", "Walker's knot inflation toward an ideal shape (Algorithm 3)");
  cmd->add_option("input", a->input, "trefoil (Walker's eq. 82) or a closed curve: " + catalog::curve_spec_help())->required();
  cmd->add_option("-o,--output", a->rundir, "Run directory for the results")->required();
  cmd->add_option("--format", a->format, "Format of the curve file (default: from the extension)");
  cmd->add_option("--elements", a->elements, "Number of P2 elements (default 200)");
  cmd->add_option("--phase", a->phase,
                 "Scene trefoil: element ends at t = (k + PHASE) / N, PHASE in [0, 1) (default 0; moves the nodes "
                 "along the same curve)");
  cmd->add_option("--thickness", a->options.thickness, "Tube radius d of the penalty (default 0.5)");
  cmd->add_option("--eta", a->options.eta, "Penalty weight (default 10)");
  cmd->add_option("--gamma0", a->options.gamma0, "First step of f per outer iteration (default 0.1)");
  cmd->add_option("--tolerance", a->options.tolerance, "Stop when the step of f falls below this (default 1e-5)");
  cmd->add_option("--max-outer", a->options.max_outer_iterations, "Outer iteration limit (default 1000)");
  cmd->add_flag("!--exact-gradient", a->walker_sensitivity,
                "Minimize with the exact gradients of J_b and J_p instead of Walker's sensitivities (42), (43)");
  cmd->add_flag("--then-tighten", a->then_tighten,
                "Sample the inflated curve as a polygon and run `taut tighten --coarsen K` on it in RUNDIR/tighten "
                "(K = vertices / 30)");
  cmd->add_option("--tighten-vertices", a->tighten_vertices, "Vertices of that polygon (default 150)");
  cmd->add_flag("--force", a->force, "Replace the results of an earlier run in RUNDIR");
  cmd->add_flag("--report", a->report, "Also write RUNDIR/report.html (as taut report; with --then-tighten also "
                                       "RUNDIR/tighten/report.html)");
  return [a] { return run_inflate(*a); };
}

}  // namespace taut::cli
