// `taut adsorb`: Walker's elastic, self-avoiding curves bound to a surface. Writes final.vect,
// final.json, log.csv and summary.json into RUNDIR.

#include <atomic>
#include <chrono>
#include <csignal>
#include <filesystem>
#include <fmt/format.h>
#include <iostream>
#include <memory>
#include <nlohmann/json.hpp>
#include <fstream>
#include <optional>
#include <unistd.h>

#include <muParser.h>

#include "commands.hpp"
#include "curve_input.hpp"
#include "run_dir.hpp"
#include "type_check.hpp"
#include "taut/report/frames.hpp"
#include "taut/fem/global_curvature.hpp"
#include "taut/io/curve_file.hpp"
#include "taut/sqp/adsorb.hpp"
#include "taut/sqp/scenes.hpp"

namespace taut::cli {
namespace {

namespace fs = std::filesystem;

std::atomic<bool> g_stop{false};
void request_stop(int) { g_stop.store(true); }

struct AdsorbArgs {
  std::string scene, surface, curve, format, rundir;
  int elements = 0;
  bool force = false, report = false;
  bool walker_constraints = false;
  bool walker_bending = false;
  bool soft_contact = false, contact_after_penalty = false, isotopy_check = false;
  sqp::AdsorbOptions options;
  // Overrides, applied over the scene's Table 1 parameters when given.
  std::optional<double> thickness, eta, eta_pre, eta_phi, eps0, xi, beta_max, pre_beta_max, beta_min, max_overlap, momentum,
      guard_contact;
  std::optional<int> max_iterations;
};

const std::vector<std::string> kOutputs = {"final.vect", "final.json", "log.csv", "summary.json", "frames.json", "report.html"};

// "param:X;Y;Z": a curve given by three expressions in t ∈ [0, 1] (muparser syntax); closed when
// its ends meet.
fem::P2Curve parametric_curve(const std::string& text, int elements) {
  auto parts = std::make_shared<std::array<mu::Parser, 3>>();
  auto t = std::make_shared<double>(0.0);
  std::array<std::string, 3> exprs;
  size_t start = 0;
  for (int k = 0; k < 3; ++k) {
    const size_t end = k < 2 ? text.find(';', start) : std::string::npos;
    if (k < 2 && end == std::string::npos)
      throw std::invalid_argument("expected param:X;Y;Z with three expressions in t");
    exprs[k] = text.substr(start, end == std::string::npos ? std::string::npos : end - start);
    start = end + 1;
  }
  try {
    for (int k = 0; k < 3; ++k) {
      (*parts)[k].DefineVar("t", t.get());
      (*parts)[k].DefineConst("pi", M_PI);
      (*parts)[k].SetExpr(exprs[k]);
      (*parts)[k].Eval();
    }
  } catch (const mu::Parser::exception_type& e) {
    throw std::invalid_argument(fmt::format("curve expression: {}", e.GetMsg()));
  }
  auto alpha = [&](double s) {
    *t = s;
    return fem::Vec3((*parts)[0].Eval(), (*parts)[1].Eval(), (*parts)[2].Eval());
  };
  const bool closed = (alpha(0) - alpha(1)).norm() < 1e-9 * (1 + alpha(0).norm());
  fem::P2Curve c = fem::interpolate(alpha, elements, closed);
  if (!c.x.allFinite()) throw std::invalid_argument("the curve expression is not finite on [0, 1]");
  return c;
}

// A curve file (any format taut reads; the first component) or builtin:NAME, resampled to
// `elements` P2 elements along a spline; or a final.json of an earlier run as it is.
fem::P2Curve load_p2_curve(const AdsorbArgs& a) {
  const int elements = a.elements > 0 ? a.elements : 200;
  if (a.curve.rfind("param:", 0) == 0) return parametric_curve(a.curve.substr(6), elements);
  if (a.curve.size() > 5 && a.curve.substr(a.curve.size() - 5) == ".json") {
    std::ifstream in(a.curve);
    if (in) {
      const nlohmann::json j = nlohmann::json::parse(in, nullptr, false);
      if (!j.is_discarded() && j.value("format", "") == "taut-p2-curve") {
        fem::P2Curve c;
        c.closed = j.at("closed").get<bool>();
        const auto& nodes = j.at("nodes");
        c.x.resize(3 * static_cast<long>(nodes.size()));
        for (size_t i = 0; i < nodes.size(); ++i)
          for (int k = 0; k < 3; ++k) c.x[3 * static_cast<long>(i) + k] = nodes[i].at(k).get<double>();
        if ((c.closed && c.node_count() % 2) || (!c.closed && c.node_count() % 2 == 0) || c.node_count() < 3 ||
            !c.x.allFinite())
          throw std::invalid_argument("final.json: the P2 nodes do not form whole elements");
        return c;
      }
    }
  }
  const geom::Link link = load_curve(a.curve, a.format);
  if (link.component_count() != 1)
    throw std::invalid_argument(fmt::format("expected one component, found {}", link.component_count()));
  return fem::from_spline(link.components[0], elements);
}

void apply_overrides(const AdsorbArgs& a, sqp::AdsorbOptions& o) {
  if (a.thickness) o.thickness = *a.thickness;
  if (a.eta) o.eta = *a.eta;
  if (a.eta_pre) o.eta_pre = *a.eta_pre;
  if (a.eta_phi) o.eta_phi = *a.eta_phi;
  if (a.eps0) o.eps0 = *a.eps0;
  if (a.xi) o.xi = *a.xi;
  if (a.beta_max) {
    o.beta_max = *a.beta_max;
    o.pre_beta_max = 0;
  }
  if (a.pre_beta_max) o.pre_beta_max = *a.pre_beta_max;
  if (a.guard_contact) o.guard_contact = *a.guard_contact;
  if (a.beta_min) o.beta_min = *a.beta_min;
  if (a.max_overlap) o.max_overlap = *a.max_overlap;
  if (a.max_iterations) o.max_iterations = *a.max_iterations;
  if (a.momentum) o.momentum = *a.momentum;
  if (a.walker_constraints) o.newton_constraints = false;
  if (a.walker_bending) o.exact_bending_gradient = false;
  if (a.soft_contact) {
    // Walker's penalty alone: no guard either, and without the guard no faster step (1).
    o.hard_contact = o.contact_after_penalty = false;
    if (!a.guard_contact) o.guard_contact = 0;
    if (!a.pre_beta_max) o.pre_beta_max = 0;
  }
  if (a.contact_after_penalty) {
    o.hard_contact = false;
    o.contact_after_penalty = true;
  }
  if (a.isotopy_check) o.isotopy_samples = 4;
}

int run_adsorb(AdsorbArgs& a) {
  if (a.scene.empty() == (a.surface.empty() && a.curve.empty())) {
    std::cerr << "taut adsorb: give either --scene NAME or --surface SPEC with --curve SPEC\n";
    return kExitBadInput;
  }
  if (a.scene.empty() && (a.surface.empty() || a.curve.empty())) {
    std::cerr << "taut adsorb: --surface and --curve go together\n";
    return kExitBadInput;
  }
  if (a.elements < 0) {
    std::cerr << "taut adsorb: --elements must be positive\n";
    return kExitBadInput;
  }
  std::optional<sqp::AdsorbScene> scene;
  std::unique_ptr<surface::Surface> own_surface;
  fem::P2Curve curve;
  sqp::AdsorbOptions options;
  std::string surface_name;
  try {
    if (!a.scene.empty()) {
      scene = sqp::adsorb_scene(a.scene, a.elements);
      curve = scene->curve;
      options = scene->options;
      surface_name = scene->surface->name();
    } else {
      own_surface = surface::make_surface(a.surface);
      surface_name = own_surface->name();
    }
  } catch (const std::invalid_argument& e) {
    std::cerr << "taut adsorb: " << e.what() << "\n";
    return kExitBadInput;
  }
  if (!scene) {
    try {
      curve = load_p2_curve(a);
    } catch (const io::ParseError& e) {
      std::cerr << e.what() << "\n";
      return kExitBadInput;
    } catch (const std::exception& e) {
      std::cerr << a.curve << ": " << e.what() << "\n";
      return kExitBadInput;
    }
  }
  const surface::Surface& surface = scene ? *scene->surface : *own_surface;
  apply_overrides(a, options);
  if (!options_valid_or_report("adsorb", options)) return kExitBadInput;
  if (const std::string problem =
          check_run_directory(a.rundir, kOutputs, a.force, "use --force to replace a run's results");
      !problem.empty()) {
    std::cerr << problem << "\n";
    return kExitBadInput;
  }
  if (const std::string problem = check_run_directory_writable(a.rundir, "summary.json"); !problem.empty()) {
    std::cerr << "taut adsorb: " << problem << "\n";
    return kExitRunFailed;
  }

  const bool terminal = isatty(STDERR_FILENO);
  std::string log = "stage,iteration,bending,proximity,attraction,B_inf,C_inf,step,zeta\n";
  const auto t0 = std::chrono::steady_clock::now();
  report::FrameRecorder frames(80);  // for the report's player, numbered by iterations of both steps
  long iterations = 0;
  auto frame = [&](long at, const fem::P2Curve& c) {
    geom::Link l;
    l.components.push_back(fem::sample(c, 1));
    frames.record(at, l);
  };
  frame(0, curve);
  auto progress = [&](const sqp::AdsorbIteration& r) {
    if (frames.wants(++iterations) && r.curve) frame(iterations, *r.curve);
    log += fmt::format("{},{},{:.12g},{:.12g},{:.12g},{:.6e},{:.6e},{:.6e},{:.6e}\n", r.stage, r.iteration,
                       r.bending, r.proximity, r.attraction, r.b_inf, r.c_inf, r.step, r.zeta);
    if (terminal && r.iteration % 10 == 0)
      std::cerr << fmt::format("\rstep ({}) iteration {:>5}  bending {:.6f}  proximity {:.3e}  |B| {:.1e}  |C| {:.1e}   ",
                               r.stage, r.iteration, r.bending, r.proximity, r.b_inf, r.c_inf);
    return !g_stop.load();
  };
  std::signal(SIGINT, request_stop);
  std::signal(SIGTERM, request_stop);
  const double length_initial = fem::element_lengths(curve).sum();
  const auto type_initial = identify_quietly(curve);
  sqp::AdsorbSummary s;
  try {
    s = sqp::adsorb(curve, surface, options, progress, &g_stop);
  } catch (const std::invalid_argument& e) {
    std::cerr << "taut adsorb: " << e.what() << "\n";
    return kExitBadInput;
  }
  if (terminal) std::cerr << "\n";
  const std::string input = scene ? "scene " + a.scene : a.curve;
  if (s.termination == sqp::AdsorbTermination::not_near_surface) {
    std::cerr << fmt::format("{}: the curve is not near the surface {}: after step (1) a node is {:.3g} from it "
                             "(at most {} allowed); nothing written\n",
                             input, surface_name, s.pre_phi_max, options.max_start_distance);
    return kExitBadInput;
  }
  const double wall = std::chrono::duration<double>(std::chrono::steady_clock::now() - t0).count();
  const double rho_g_min = fem::min_global_radius_of_curvature(curve);
  nlohmann::json summary = {
      {"input", input},
      {"surface", surface_name},
      {"elements", curve.element_count()},
      {"closed", curve.closed},
      {"length", fem::element_lengths(curve).sum()},
      {"length_initial", length_initial},
      {"thickness", options.thickness},
      {"penalty_thickness", s.penalty_thickness},
      {"hard_contact", options.hard_contact},
      {"contact_after_penalty", options.contact_after_penalty},
      {"guard_contact", options.guard_contact},
      {"iterations_step2_hard", s.iterations_step2_hard},
      {"B_inf", s.b_inf},
      {"C_inf", s.c_inf},
      {"B_inf_sqp", s.b_inf_sqp},
      {"C_inf_sqp", s.c_inf_sqp},
      {"iterations_step1", s.iterations_step1},
      {"iterations_step2", s.iterations_step2},
      {"termination_step1", sqp::termination_name(s.pre_termination)},
      {"termination", sqp::termination_name(s.termination)},
      {"bending_energy", s.bending_energy},
      {"proximity_energy", s.proximity_energy},
      {"min_self_distance", std::isfinite(s.min_self_distance) ? nlohmann::json(s.min_self_distance) : nlohmann::json(nullptr)},
      {"tube_overlap", std::isfinite(s.min_self_distance) ? nlohmann::json(std::max(0.0, 2 * options.thickness - s.min_self_distance) / (2 * options.thickness)) : nlohmann::json(0.0)},
      {"rho_g_min", rho_g_min},
      {"factorizations", s.factorizations},
      {"wall_seconds", wall},
      {"options", options.to_string()},
  };
  const auto type_final = identify_quietly(curve);
  add_type_check(summary, type_initial, type_final, !curve.closed);
  if (scene)
    summary["paper"] = {{"iterations_step1", scene->paper_iterations_step1},
                        {"iterations_step2", scene->paper_iterations_step2},
                        {"B_inf", scene->paper_b_inf},
                        {"C_inf", scene->paper_c_inf},
                        {"length", scene->paper_length}};
  geom::Link out;
  out.components.push_back(fem::sample(curve, 8));
  fs::create_directories(a.rundir);
  const fs::path dir(a.rundir);
  io::write_curve_file((dir / "final.vect").string(), out, io::CurveFormat::vect, true);
  io::write_file_atomically((dir / "final.json").string(), p2_curve_json(curve, {{"surface", surface_name}, {"thickness", options.thickness},
                                                   {"note", "P2 finite-element curve: element e has nodes 2e (start), 2e+1 (midpoint), 2e+2 (end; 0 for the last element of a closed curve)"}}).dump(1) + "\n", true);
  io::write_file_atomically((dir / "log.csv").string(), log, true);
  io::write_file_atomically((dir / "summary.json").string(), summary.dump(2) + "\n", true);
  frame(iterations, curve);
  io::write_file_atomically((dir / "frames.json").string(), frames.to_json("iteration"), true);
  std::cout << fmt::format("{} on {}: {} + {} iterations ({}), |B| {:.2e}, |C| {:.2e}, bending {:.6f}, "
                           "closest approach {:.4f} (2d = {}), {:.2f} s\n",
                           input, surface_name, s.iterations_step1, s.iterations_step2,
                           sqp::termination_name(s.termination), s.b_inf, s.c_inf, s.bending_energy,
                           s.min_self_distance, 2 * options.thickness, wall);
  if (curve.closed) std::cout << type_line(type_initial, type_final, false);
  std::cout << "results in " << a.rundir << "/ (final.vect, final.json, log.csv, summary.json, frames.json)\n";
  const int report_code = a.report ? write_report_file(a.rundir, "", true) : kExitOk;
  if (std::max(s.b_inf, s.c_inf) > 1e-6) {
    std::cerr << fmt::format("taut adsorb: the constraints are not met (|B| {:.2e}, |C| {:.2e}){}\n", s.b_inf, s.c_inf,
                             s.iterations_step2 == 0 ? ": step (2) found no acceptable step from where step (1) ended "
                                                       "(is the curve longer than fits its shape on the surface?)"
                                                     : "");
    return kExitRunFailed;
  }
  return report_code;
}

}  // namespace

std::function<int()> add_adsorb_command(CLI::App& app) {
  auto args = std::make_shared<AdsorbArgs>();
  CLI::App* cmd = app.add_subcommand(
      "adsorb", "Elastic self-avoiding curve bound to a surface (Walker 2016): P2 finite elements, SQP");
  cmd->add_option("--scene", args->scene,
                  "One of Walker's scenes (sphere-coil, tennis-ball, rounded-cube, equipotential, genus2) "
                  "with the parameters of his Table 1");
  cmd->add_option("--surface", args->surface,
                  "sphere[:R[,cx,cy,cz]], torus[:R,r], rounded-cube, equipotential, genus2, or expr:F(x,y,z) "
                  "(the surface F = 0, muparser syntax)");
  cmd->add_option("--curve", args->curve,
                  "Start curve: a curve file (first component), builtin:NAME, param:X;Y;Z (expressions in t in "
                  "[0,1]; closed when the ends meet), or a final.json of an earlier run");
  cmd->add_option("--format", args->format, "Format of the curve file (default: from the extension)");
  cmd->add_option("--elements", args->elements, "Number of P2 elements (default: the scene's, or 200)");
  cmd->add_option("-o,--output", args->rundir, "Run directory for the results")->required();
  cmd->add_flag("--force", args->force, "Replace the results of an earlier run in RUNDIR");
  cmd->add_option("--thickness", args->thickness, "Tube radius d (default 0.2)");
  cmd->add_option("--eta", args->eta, "Proximity weight in step (2) (default 100)");
  cmd->add_option("--eta-pre", args->eta_pre, "Proximity weight in step (1) (default 10)");
  cmd->add_option("--eta-phi", args->eta_phi, "Weight of the attraction J_phi in step (1) (default 1)");
  cmd->add_option("--eps0", args->eps0, "Regularization of J_phi (default 0.01)");
  cmd->add_option("--xi", args->xi, "Armijo parameter of the line searches (default 0.2)");
  cmd->add_option("--beta-max", args->beta_max, "Largest step size (default 0.03)");
  cmd->add_option("--pre-beta-max", args->pre_beta_max,
                  "Largest step size of step (1) (default: --beta-max; the sphere-coil scene 0.09)");
  cmd->add_option("--beta-min", args->beta_min, "Smallest step size (default 1e-6)");
  cmd->add_option("--max-overlap", args->max_overlap,
                  "Overlap control: allowed tube overlap as a fraction of 2d (default 0.03; 0: Walker's plain penalty)");
  cmd->add_option("--max-iterations", args->max_iterations, "Iteration limit of step (2) (default 3000)");
  cmd->add_option("--momentum", args->momentum,
                  "Heavy-ball momentum with hard contacts: fraction of the last step added to the next trial (default 0.95; 0: plain SQP steps)");
  cmd->add_flag("--report", args->report, "Also write RUNDIR/report.html (as taut report)");
  cmd->add_flag("--walker-constraints", args->walker_constraints,
                "Walker's damped constraint rows b(q,V) = -B instead of Newton corrections -B/beta");
  cmd->add_flag("--soft-contact", args->soft_contact,
                "Walker's proximity penalty alone, without the hard self-contact constraints (strands 2d apart)");
  cmd->add_flag("--contact-after-penalty", args->contact_after_penalty,
                "Step (2) with the penalty alone, then continued with hard self-contact (the sphere-coil scene's schedule)")
      ->excludes("--soft-contact");
  cmd->add_flag("--isotopy-check", args->isotopy_check,
                "Accept only steps certified free of strand passages (the P2 curve: its 4 samples per element, "
                "kept apart by twice the arcs' distance from their chords), "
                "as taut inflate does; for the penalty alone (hard contacts keep strands apart already)");
  cmd->add_option("--guard-contact", args->guard_contact,
                  "With the penalty alone: hard contacts at this fraction of d keep strands from passing through "
                  "each other (default 0: none; the sphere-coil scene 0.5)");
  cmd->add_flag("--walker-bending", args->walker_bending,
                "Walker's bending sensitivity (42) alone as the explicit force instead of the exact gradient of "
                "the discrete J_b");
  return [args] { return run_adsorb(*args); };
}

}  // namespace taut::cli
