// `taut tighten INPUT -o RUNDIR`: ropelength minimisation by the library's pipeline
// (tighten/run_directory.hpp), which writes final.vect, final.struts, log.csv, summary.json and
// the checkpoints; this command parses arguments, prints progress and adds frames.json (and
// report.html with --report).

#include <fmt/format.h>
#include <unistd.h>

#include <atomic>
#include <csignal>
#include <filesystem>
#include <iostream>
#include <map>
#include <memory>

#include "commands.hpp"
#include "curve_input.hpp"
#include "taut/catalog/curve_spec.hpp"
#include "eta.hpp"
#include "run_dir.hpp"
#include "type_check.hpp"
#include "taut/io/curve_file.hpp"
#include "taut/io/parse_error.hpp"
#include "taut/report/frames.hpp"
#include "taut/thickness/thickness.hpp"
#include "taut/tighten/run_directory.hpp"
#include "taut/tighten/vertex_constraints.hpp"

namespace taut::cli {
namespace {

namespace fs = std::filesystem;

// Ctrl-C or SIGTERM ends the run cleanly: a checkpoint at the interruption, the results so far,
// termination "interrupted", exit code 128 + the signal (130 for SIGINT).
std::atomic<int> g_signal{0};
extern "C" void request_stop(int signal) { g_signal = signal; }

struct TightenArgs {
  std::string input, format, rundir;
  bool force = false, resume = false, report = false;
  long checkpoint_every = 1000;
  double progress_every = 5;  ///< seconds between progress lines without a terminal
  std::string method, coarsen, relax;  ///< "" or "auto": the pipeline chooses
  tighten::PipelineOptions pipeline;
};

// The progress line: every 100 steps in place on a terminal, every few seconds as a line of its
// own otherwise.
class ProgressLine {
 public:
  ProgressLine(const tighten::TightenOptions& o, double batch_seconds)
      : terminal_(::isatty(STDERR_FILENO) != 0),
        batch_seconds_(batch_seconds),
        eta_(o.stop_residual, o.max_steps, o.time_limit),
        next_(batch_seconds) {}
  void update(const tighten::TightenProgress& p, int stage) {
    if (terminal_ ? p.step % 100 != 0 : !(batch_seconds_ > 0) || p.wall_seconds < next_) return;
    next_ = p.wall_seconds + batch_seconds_;
    const double left = eta_.update(p.step, p.wall_seconds, p.cpu_seconds, p.residual);
    std::cerr << fmt::format("{}stage {}  step {:>8}  Rop {:.6f}  residual {:.2e}  {:.0f} steps/s  ETA {}{}",
                             terminal_ ? "\r" : "", stage, p.step, p.ropelength, p.residual,
                             p.step / std::max(p.wall_seconds, 1e-9), StopRuleEta::format(left),
                             terminal_ ? "   " : "\n");
    shown_ = true;
  }
  void finish() const {
    if (terminal_ && shown_) std::cerr << "\n";
  }

 private:
  bool terminal_;
  double batch_seconds_;  ///< without a terminal, a line this often (wall seconds; 0: none)
  StopRuleEta eta_;
  double next_;
  bool shown_ = false;
};

// --method and --coarsen: "auto" (or nothing) leaves the choice to the pipeline.
std::string set_strategy_choices(TightenArgs& a) {
  if (a.method == "gradient") a.pipeline.method = tighten::Method::gradient;
  else if (a.method == "newton") a.pipeline.method = tighten::Method::newton;
  else if (!a.method.empty() && a.method != "auto") return "--method expects gradient, newton or auto";
  if (a.relax == "yes") a.pipeline.relax = true;
  else if (a.relax == "no") a.pipeline.relax = false;
  if (!a.coarsen.empty() && a.coarsen != "auto") {
    try {
      size_t used = 0;
      a.pipeline.coarsen = std::stoi(a.coarsen, &used);
      if (used != a.coarsen.size()) throw std::invalid_argument("trailing characters");
    } catch (const std::exception&) {
      return "--coarsen expects a whole number K >= 1 or auto";
    }
  }
  return "";
}

int run(TightenArgs& a) {
  // From the start: a signal during the set-up (reading, planning) stops the run at its first
  // step, with a checkpoint, instead of killing it.
  std::signal(SIGINT, request_stop);
  std::signal(SIGTERM, request_stop);
  tighten::RunRequest request;
  request.dir = a.rundir;
  request.resume = a.resume;
  request.checkpoint_every = a.checkpoint_every;
  request.input_name = a.input;
  if (!a.resume) {
    if (a.input.empty()) {
      std::cerr << "tighten: give the INPUT curve (or --resume to continue the run in " << a.rundir << ")\n";
      return kExitBadInput;
    }
    auto loaded = load_curve_or_report(a.input, a.format);
    if (!loaded) return kExitBadInput;
    request.input = std::move(*loaded);
    if (const std::string problem = set_strategy_choices(a); !problem.empty()) {
      std::cerr << "tighten: " << problem << "\n";
      return kExitBadInput;
    }
    if (!options_valid_or_report("tighten", a.pipeline)) return kExitBadInput;
    request.options = a.pipeline;
  }
  std::vector<std::string> outputs = tighten::run_directory_files();
  outputs.insert(outputs.end(), {"frames.json", "report.html"});
  if (const std::string problem = check_run_directory(a.rundir, outputs, a.force || a.resume,
                                                      "use --resume to continue the run, --force to replace it");
      !problem.empty()) {
    std::cerr << problem << "\n";
    return kExitBadInput;
  }
  ProgressLine line(a.pipeline.tighten, a.progress_every);
  report::FrameRecorder frames;  // for the report's player, at the output radius
  auto progress = [&](const tighten::TightenProgress& p, int stage) {
    if (frames.wants(p.step) && p.thickness > 0) {
      geom::Link scaled = *p.link;
      tighten::scale_link(scaled, tighten::kOutputRadius / p.thickness);
      frames.record(p.step, scaled);
    }
    line.update(p, stage);
    return g_signal.load() == 0;
  };
  // A relaxation the run begins with leads the player in, at negative steps.
  report::FrameRecorder relax_frames(40);
  long relax_step = 0;
  request.relax_progress = [&](int, int, double, const geom::Link& curve) {
    if (relax_frames.wants(relax_step)) {
      const double thickness = thickness::measure_thickness(curve).thickness;
      geom::Link scaled = curve;
      if (thickness > 0) tighten::scale_link(scaled, tighten::kOutputRadius / thickness);
      relax_frames.record(relax_step, scaled);
    }
    ++relax_step;
    return g_signal.load() == 0;
  };
  tighten::RunOutcome out;
  try {
    out = tighten::tighten_in_directory(request, progress);
  } catch (const io::ParseError& e) {
    std::cerr << e.what() << "\n";
    return kExitBadInput;
  } catch (const std::invalid_argument& e) {
    std::cerr << (a.input.empty() ? a.rundir : a.input) << ": " << e.what() << "\n";
    return kExitBadInput;
  } catch (const std::exception& e) {  // a file that cannot be written (a full disk, no permission)
    line.finish();
    std::cerr << "tighten: " << e.what() << "\n";
    return kExitRunFailed;
  }
  line.finish();
  const auto& j = out.summary;
  std::cout << fmt::format("{}: Rop_p {:.6f} -> {:.6f}, residual {:.2e}, {} steps, {:.1f} CPU s ({}){}\n",
                           j.value("input", a.input), j.value("ropelength_initial", 0.0),
                           j.value("ropelength", 0.0), j.value("residual", 1.0), j.value("steps", 0L),
                           j.value("cpu_seconds", 0.0), j.value("termination", std::string("?")),
                           out.already_finished ? "; finished earlier, nothing to resume" : "");
  if (out.already_finished) return kExitOk;
  std::cout << type_line(out.result.type_initial, out.result.type_final, out.result.open);
  frames.record(out.result.summary.steps, out.state.link);
  io::write_file_atomically((fs::path(a.rundir) / "frames.json").string(),
                            report::frames_to_json(report::with_lead_in(relax_frames.frames(), frames.frames()), "step"),
                            true);
  if (out.result.interrupted) {
    std::cout << "interrupted: resume with taut tighten -o " << a.rundir << " --resume\n";
    return 128 + g_signal.load();
  }
  std::cout << "results in " << a.rundir << "/ (final.vect, final.struts, log.csv, summary.json, frames.json)\n";
  return a.report ? write_report_file(a.rundir, "", true) : kExitOk;
}

}  // namespace

std::function<int()> add_tighten_command(CLI::App& app) {
  auto args = std::make_shared<TightenArgs>();
  CLI::App* cmd = app.add_subcommand(
      "tighten", "Minimise ropelength by constrained gradient descent (Ashton et al. 2011).");
  cmd->add_option("input", args->input,
                  catalog::curve_spec_help() + "; not needed with --resume");
  cmd->add_option("-o,--output", args->rundir, "Run directory for the results")->required();
  cmd->add_option("--format", args->format, "Input format when the extension does not tell")
      ->check(CLI::IsMember({"vect", "tsv", "xyz", "txt", "csv", "json"}));
  cmd->add_option("--tau", args->pipeline.tighten.tau, "Stiffness tau >= 1")->capture_default_str();
  cmd->add_option("--stop-residual", args->pipeline.tighten.stop_residual,
                  "Converged when |(-grad L)_I| / |grad L| is at most this (and the plateau test holds)")
      ->capture_default_str();
  cmd->add_option("--plateau-window", args->pipeline.tighten.plateau_window,
                  "Converged also needs the ropelength to have fallen by at most --plateau-tolerance "
                  "(relative) over the last this many steps of the last stage (0: the residual alone)")
      ->capture_default_str();
  cmd->add_option("--plateau-tolerance", args->pipeline.tighten.plateau_tolerance,
                  "See --plateau-window")
      ->capture_default_str();
  cmd->add_option("--max-steps", args->pipeline.tighten.max_steps, "Stop after this many steps (per stage)")
      ->capture_default_str();
  cmd->add_option("--time-limit", args->pipeline.tighten.time_limit,
                  "Stop after this many CPU seconds (0: none)")
      ->capture_default_str();
  cmd->add_option("--stage-time-limit", args->pipeline.stage_time_limit,
                  "End each stage after this many CPU seconds of its own and go on to the next (0: none; "
                  "--time-limit still ends the run)")
      ->capture_default_str()
      ->check(CLI::NonNegativeNumber);
  cmd->add_option("--active-tolerance", args->pipeline.tighten.active_tolerance,
                  "Struts and kinks within this relative distance of the thickness are active")
      ->capture_default_str();
  cmd->add_option("--kink-tolerance", args->pipeline.tighten.kink_tolerance,
                  "Vertices within this relative distance of tau x thickness are kinks (negative: "
                  "--active-tolerance); a few per cent for finely sampled curves, whose MinRad is "
                  "stiff (e.g. 0.05 for a 2400-vertex trefoil)")
      ->capture_default_str()
      ->check(CLI::Range(-1.0, 0.5));
  cmd->add_option("--max-step", args->pipeline.tighten.max_step,
                  "Largest vertex move of a step, relative to the thickness")
      ->capture_default_str();
  cmd->add_option("--equilateral", args->pipeline.tighten.equilateral,
                  "Weight of the equilateral penalty added to length (0: off)")
      ->capture_default_str();
  cmd->add_option("--correction", args->pipeline.tighten.correction,
                  "Undo the drift below the thickness by a Newton step on the contacts, or by "
                  "rescaling the curve")
      ->transform(CLI::CheckedTransformer(
          std::map<std::string, tighten::Correction>{{"newton", tighten::Correction::newton},
                                                     {"rescale", tighten::Correction::rescale}}))
      ->default_str("newton");
  cmd->add_option("--method", args->method,
                  "Step direction: gradient (the constrained gradient of Ashton et al.), newton (SQP steps "
                  "on the loaded struts and kinks with the Lagrangian Hessian once near critical, gradient "
                  "steps before and where they fail), or auto (default: newton)")
      ->check(CLI::IsMember({"auto", "gradient", "newton"}))
      ->default_str("auto");
  cmd->add_option("--newton-damping", args->pipeline.tighten.newton.damping,
                  "First Levenberg-Marquardt damping of --method newton, relative to 1 / mean edge")
      ->capture_default_str();
  cmd->add_option("--newton-from", args->pipeline.tighten.newton_switch_residual,
                  "--method newton: try the SQP step once the residual is below this (gradient steps "
                  "before)")
      ->capture_default_str();
  cmd->add_option("--newton-inequality-ratio", args->pipeline.tighten.newton_inequality_ratio,
                  "--method newton: once the struts and kinks near contact outnumber R times the "
                  "coordinates, the SQP step takes them all as inequalities (an interior-point QP) "
                  "and is tried from residual --newton-inequalities-from (0: always)")
      ->capture_default_str();
  cmd->add_option("--newton-inequalities-from", args->pipeline.tighten.newton_inequality_switch_residual,
                  "--method newton: with inequalities, try the SQP step once the residual is below this")
      ->capture_default_str();
  cmd->add_option("--nonmonotone", args->pipeline.tighten.nonmonotone_memory,
                  "Accept a step whose ropelength is below the largest of the last M (1: every "
                  "step lowers it)")
      ->capture_default_str();
  cmd->add_option("--free-boost", args->pipeline.tighten.free_boost,
                  "Multiply the step at vertices no strut or kink touches by this factor "
                  "(Ashton et al. 4.8: strut-free segments straighten faster; 1: off)")
      ->capture_default_str();
  cmd->add_flag("!--no-spectral", args->pipeline.tighten.spectral_steps,
                "First trial of each line search twice the last step, not the spectral step");
  cmd->add_option("--refine", args->pipeline.refine,
                  "Refinement stages: resample to this many vertices per unit ropelength before "
                  "each stage, e.g. 2,4,8; 0 keeps the curve's own vertices for that stage, e.g. 0,2,4 "
                  "(--max-steps and --stop-residual apply per stage, --time-limit to the whole run)")
      ->delimiter(',');
  cmd->add_option("--resolution", args->pipeline.resolution,
                  "The result has at least this many vertices per unit ropelength: a last stage refines the "
                  "best start where it has fewer (default 4 unless --refine is given; 0: the input's vertex "
                  "counts; the atlas of Ashton et al. is at 8)")
      ->check(CLI::NonNegativeNumber);
  cmd->add_option("--coarsen", args->coarsen,
                  "Start on every K-th vertex of the input (checked to be the same knot type), then the "
                  "--refine stages, or stages doubling the vertex counts back to the input's: a coarse "
                  "polygon escapes stalls of fine ones and converges much faster. auto (default): K aimed at "
                  "0.6 vertices per unit of the start's ropelength where the start is far from critical "
                  "(trefoil150: 5, fig8_180: 4), 1 otherwise")
      ->default_str("auto");
  cmd->add_option("--relax", args->relax,
                  "Relax the start first (the tangent-point flow of taut relax, at the input's resolution): auto "
                  "(default) where the start is rough - Rop_p above 4 x (16 + 7.3 x its crossing number), as "
                  "a crumpled drawing is - yes or no")
      ->check(CLI::IsMember({"auto", "yes", "no"}))
      ->default_str("auto");
  cmd->add_option("--progress-every", args->progress_every,
                  "Without a terminal (batch logs), a progress line on stderr this often, in wall seconds "
                  "(0: none; on a terminal the line is updated every 100 steps)")
      ->capture_default_str()
      ->check(CLI::NonNegativeNumber);
  cmd->add_flag("--force", args->force, "Replace the files of a previous run in the run directory");
  cmd->add_flag("--report", args->report, "Also write RUNDIR/report.html (as taut report)");
  cmd->add_flag("--resume", args->resume,
                "Continue the run in RUNDIR from its last checkpoint, with the plan and options stored there "
                "(the options given now are not used); a finished run is left as it is");
  cmd->add_option("--checkpoint-every", args->checkpoint_every,
                  "Write checkpoint.vect/.json and log.csv every this many steps (0: only when interrupted; a "
                  "resume keeps the run's)")
      ->capture_default_str()
      ->check(CLI::Range(0L, 1'000'000'000L));
  cmd->footer(
      "With no options the strategy is chosen from the curve (summary.json's \"strategy\"): SQP steps, a "
      "coarse start where the start is far from critical, then back to the input's vertex counts, four "
      "coarse starts (the best kept) from 5 crossings on, at least 4 vertices per unit ropelength; "
      "\"converged\" needs the residual and the plateau test (\"stop_test\"). Exit codes: 0 done, 2 bad "
      "input, 130/143 interrupted by SIGINT/SIGTERM (a checkpoint is left to --resume).");
  return [args] { return run(*args); };
}

}  // namespace taut::cli
