// `taut tighten INPUT -o RUNDIR`: ropelength minimisation; writes final.vect, final.struts,
// log.csv and summary.json into RUNDIR.

#include <fmt/format.h>
#include <unistd.h>

#include <algorithm>
#include <atomic>
#include <csignal>
#include <filesystem>
#include <fstream>
#include <iostream>
#include <map>
#include <memory>
#include <nlohmann/json.hpp>
#include <optional>
#include <sstream>

#include "commands.hpp"
#include "curve_input.hpp"
#include "run_dir.hpp"
#include "type_check.hpp"
#include "eta.hpp"
#include "taut/geom/resample.hpp"
#include "taut/io/curve_file.hpp"
#include "taut/io/parse_error.hpp"
#include "taut/report/frames.hpp"
#include "taut/tighten/tighten.hpp"
#include "taut/tighten/vertex_constraints.hpp"
#include "taut/topology/identify.hpp"

namespace taut::cli {
namespace {

namespace fs = std::filesystem;

// Ctrl-C or SIGTERM ends the run cleanly: the results so far are written, termination
// "interrupted".
std::atomic<bool> g_stop{false};
extern "C" void request_stop(int) { g_stop = true; }

// Files are written at tube radius 1/2, the convention of ridgerunner and the atlas.
constexpr double kOutputRadius = 0.5;

struct TightenArgs {
  std::string input, format, rundir;
  bool force = false, resume = false, report = false;
  long checkpoint_every = 1000;
  std::vector<double> refine;  ///< vertices per unit ropelength of each stage, 0: as it is (empty: one stage)
  int coarsen = 1;             ///< first stage on every K-th vertex of the input
  double stage_time_limit = 0;  ///< CPU seconds per stage (0: none)
  tighten::TightenOptions options;
};

// The stages of a run: an optional coarse start, then refinement stages (or, after a coarse
// start without --refine, one stage back at the input's vertex counts).
struct StagePlan {
  enum class Kind { plain, coarsen, refine, restore } kind = Kind::plain;
  double value = 0;  ///< K of coarsen, vertices per unit ropelength of refine
};

std::vector<StagePlan> plan_stages(const TightenArgs& a) {
  std::vector<StagePlan> plan;
  if (a.coarsen > 1) plan.push_back({StagePlan::Kind::coarsen, static_cast<double>(a.coarsen)});
  for (const double rate : a.refine) plan.push_back({StagePlan::Kind::refine, rate});
  if (a.refine.empty() && a.coarsen <= 1) plan.push_back({StagePlan::Kind::plain, 0});
  // Back to the input's resolution by doublings, each small enough for the tube check.
  if (a.refine.empty() && a.coarsen > 1)
    for (int j = 1; (1 << (j - 1)) < a.coarsen; ++j) plan.push_back({StagePlan::Kind::restore, static_cast<double>(j)});
  return plan;
}

const char* stage_kind_name(StagePlan::Kind k) {
  switch (k) {
    case StagePlan::Kind::coarsen: return "coarsen";
    case StagePlan::Kind::refine: return "refine";
    case StagePlan::Kind::restore: return "restore";
    case StagePlan::Kind::plain: break;
  }
  return "plain";
}

const std::vector<std::string> kOutputs = {"final.vect",   "final.struts",    "log.csv",
                                "summary.json", "checkpoint.vect", "checkpoint.json",
                                "frames.json", "report.html"};
const char* const kLogHeader =
    "step,wall_s,cpu_s,length,thickness,ropelength,residual,struts,kinks,step_size,corrections,"
    "failed_solves,stage\n";

void write_text(const fs::path& path, const std::string& text) {
  io::write_file_atomically(path.string(), text, true);
}

std::string struts_text(const tighten::TightenSummary& s) {
  std::string out = fmt::format("STRUTS\n{} {}\n", s.final_struts.size(), s.final_kinks.size());
  for (size_t k = 0; k < s.final_struts.size(); ++k) {
    const auto& st = s.final_struts[k];
    out += fmt::format("{} {} {} {} {:.17g} {:.17g} {:.17g} {:.17g}\n", st.comp_a, st.comp_b,
                       st.edge_a, st.edge_b, st.s, st.t, st.distance * kOutputRadius,
                       s.multipliers[static_cast<long>(k)]);
  }
  for (size_t k = 0; k < s.final_kinks.size(); ++k) {
    const auto& kk = s.final_kinks[k];
    out +=
        fmt::format("{} {} {:.17g} {:.17g}\n", kk.component, kk.vertex, kk.minrad * kOutputRadius,
                    s.multipliers[static_cast<long>(s.final_struts.size() + k)]);
  }
  return out;
}

std::string read_text(const fs::path& path) {
  std::ifstream in(path, std::ios::binary);
  std::stringstream s;
  s << in.rdbuf();
  return s.str();
}

}  // namespace
}  // namespace taut::cli

// The checkpoint's counters and the method's memory, field by field (nlohmann-json finds these by
// argument lookup; doubles are written so that they read back exactly).
namespace taut::tighten {
NLOHMANN_DEFINE_TYPE_NON_INTRUSIVE_WITH_DEFAULT(TightenStart, steps, certified_steps,
                                                rejected_trials, failed_solves,
                                                failed_corrections, step_size, cpu_seconds,
                                                wall_seconds, ropelength_initial,
                                                previous_positions, previous_direction,
                                                recent_merits, loaded_constraints,
                                                previous_constraints, newton_damping, newton_steps,
                                                newton_wait, newton_backoff)
}  // namespace taut::tighten

namespace taut::cli {
namespace {

// Refinement stages (--refine): the stage being run and what the finished ones reached.
struct Stages {
  int current = 0;
  long first_step = 0;  ///< the step count when the current stage began
  double first_cpu = 0;  ///< and the CPU seconds
  nlohmann::json records = nlohmann::json::array();
};

// A checkpoint: the curve exactly as it is (17 digits round-trip doubles), the counters and
// step size, and the log so far, so that a resumed run repeats the uninterrupted one.
// checkpoint.json alone is what a resume reads, and it is replaced in one rename: it carries the
// curve and the length of the log it belongs to, so a kill between the files' writes cannot pair
// a newer curve or log with older counters. checkpoint.vect is the same curve, for viewers.
void write_checkpoint(const fs::path& dir, const tighten::TightenProgress& p,
                      const std::string& log, const Stages& stages) {
  fs::create_directories(dir);
  const std::string curve = io::write_vect(*p.link);
  nlohmann::json j = p.checkpoint();
  j["stage"] = stages.current;
  j["stage_first_step"] = stages.first_step;
  j["stage_first_cpu"] = stages.first_cpu;
  j["stages"] = stages.records;
  j["curve_vect"] = curve;
  j["log_bytes"] = log.size();
  write_text(dir / "log.csv", log);
  write_text(dir / "checkpoint.json", j.dump(2) + "\n");
  write_text(dir / "checkpoint.vect", curve);
}

// Loads the checkpoint of a run directory into link, start and log; "" or what is wrong.
std::string read_checkpoint(const fs::path& dir, geom::Link& link, tighten::TightenStart& start,
                            std::string& log, Stages& stages) {
  const fs::path cp = dir / "checkpoint.json";
  if (!fs::exists(cp)) return dir.string() + ": no checkpoint to resume from (checkpoint.json)";
  size_t log_bytes = std::string::npos;
  try {
    const auto j = nlohmann::json::parse(read_text(cp));
    // Checkpoints written before the curve moved into checkpoint.json still resume.
    link = j.contains("curve_vect")
               ? io::read_vect(j["curve_vect"].get<std::string>(), cp.string() + " (curve_vect)")
               : io::read_curve_file((dir / "checkpoint.vect").string());
    log_bytes = j.value("log_bytes", std::string::npos);
    start = j.get<tighten::TightenStart>();
    stages.current = j.value("stage", 0);
    stages.first_step = j.value("stage_first_step", 0L);
    stages.first_cpu = j.value("stage_first_cpu", 0.0);
    stages.records = j.value("stages", nlohmann::json::array());
  } catch (const io::ParseError& e) {
    return e.what();
  } catch (const std::exception& e) {
    return cp.string() + ": expected a taut checkpoint (" + e.what() + ")";
  }
  log = read_text(dir / "log.csv");
  // Rows written after the checkpoint (a kill between the two writes) are dropped.
  if (log_bytes < log.size()) log.resize(log_bytes);
  if (log.rfind(kLogHeader, 0) != 0) log = kLogHeader;
  return "";
}

nlohmann::json summary_json(const TightenArgs& a, const tighten::TightenSummary& s,
                            const Stages& stages) {
  nlohmann::json j;
  j["stages"] = stages.records;
  j["input"] = a.input;
  j["termination"] = tighten::termination_name(s.termination);
  j["ropelength_initial"] = s.ropelength_initial;
  j["ropelength"] = s.ropelength;
  j["thickness"] = kOutputRadius;
  j["residual"] = s.residual;
  j["steps"] = s.steps;
  j["certified_steps"] = s.certified_steps;
  j["rejected_trials"] = s.rejected_trials;
  j["failed_solves"] = s.failed_solves;
  j["failed_corrections"] = s.failed_corrections;
  j["method"] = tighten::method_name(a.options.method);
  j["newton_steps"] = s.newton_steps;
  j["cpu_seconds"] = s.cpu_seconds;
  j["wall_seconds"] = s.wall_seconds;
  j["vertices"] = s.vertices;
  j["struts"] = s.struts;
  j["kinks"] = s.kinks;
  j["options"] = a.options.to_string();
  return j;
}

// Thickness and length at stiffness tau, without contact sets or rho_G: all a resampling needs.
thickness::ThicknessReport measure_plain(const geom::Link& link, double tau) {
  thickness::ThicknessOptions o;
  o.tau = tau;
  o.contact_sets = false;
  o.rho_g = false;
  return thickness::measure_thickness(link, o);
}

// A resampled polygon must stay this many tube radii inside the old tube, so that it is the same
// knot.
constexpr double kResampleTube = 0.25;

std::string restore(geom::Link& link, const std::vector<int>& counts, double tau);

// Resamples `link` to `rate` vertices per unit ropelength for a refinement stage; "" or why not.
// The counts are geom::resample's; where its spline leaves the tube, points on the
// polygon itself are used (as after a coarse stage).
std::string refine(geom::Link& link, double rate, double tau) {
  const double t = thickness::stiff_thickness(measure_plain(link, tau), tau);
  if (!(t > 0)) return "the curve intersects itself: cannot refine it";
  // Resampling a coarse polygon thins it a little, so the counts are raised until the new curve
  // has `rate` vertices per unit of its own ropelength (two more tries at most, 10 % each).
  double per_length = rate / t;
  geom::Link next;
  for (int attempt = 0; attempt < 3; ++attempt) {
    next = link;
    if (const std::string problem = restore(next, geom::resample_counts(link, per_length), tau); !problem.empty())
      return fmt::format("at {} vertices per unit ropelength: {}", rate, problem);
    const auto r = measure_plain(next, tau);
    const double thick = thickness::stiff_thickness(r, tau);
    if (!(thick > 0)) return fmt::format("at {} vertices per unit ropelength the resampled curve intersects itself", rate);
    const double rop = r.length / thick;
    if (next.vertex_count() >= rate * rop) break;
    // A little thinner is the usual case (1 % in the atlas); never more than 10 % more vertices.
    per_length *= std::min(1.01 * rate * rop / next.vertex_count(), 1.1);
  }
  link = std::move(next);
  return "";
}

// Every K-th vertex of each component (the coarse start of --coarsen); "" or why not. The
// coarse polygon must have the input's invariants: subsampling an untight curve can change its
// knot type.
std::string coarsen(geom::Link& link, int k, const std::optional<topology::Identification>& type) {
  geom::Link coarse = link;
  for (auto& c : coarse.components) {
    const int n = (c.vertex_count() + k - 1) / k;
    if (n < 8)
      return fmt::format("--coarsen {} leaves {} vertices of a {}-vertex component (at least 8)", k,
                         n, c.vertex_count());
    geom::Vertices v(n, 3);
    for (int i = 0; i < n; ++i) v.row(i) = c.vertices.row(i * k);
    c.vertices = std::move(v);
    c.colors.clear();
  }
  if (!type) return "--coarsen needs the input's knot type, which could not be computed";
  std::optional<topology::Identification> coarse_type;
  try {
    coarse_type = topology::identify(coarse);
  } catch (const std::exception& e) {
    return fmt::format("every {}th vertex does not give a simple curve ({})", k, e.what());
  }
  if (!topology::same_type(*type, *coarse_type))
    return fmt::format("every {}th vertex gives another curve ({}, the input is {}); use a "
                       "smaller --coarsen",
                       k, topology::describe(*coarse_type), topology::describe(*type));
  link = std::move(coarse);
  return "";
}

// Resampled to given vertex counts after a coarse stage, with the refinement's tube check.
std::string restore(geom::Link& link, const std::vector<int>& counts, double tau) {
  const double t = thickness::stiff_thickness(measure_plain(link, tau), tau);
  if (!(t > 0)) return "the curve intersects itself: cannot resample it";
  geom::Link next = link;
  for (size_t k = 0; k < counts.size(); ++k)
    next.components[k] = geom::resample(link.components[k], counts[k]);
  double moved = geom::hausdorff_distance(link, next);
  if (!(moved < kResampleTube * t)) {
    // The spline bulges out of a coarse polygon's tube; points on the polygon itself do not.
    for (size_t k = 0; k < counts.size(); ++k)
      next.components[k] = geom::resample_polygon(link.components[k], counts[k]);
    moved = geom::hausdorff_distance(link, next);
  }
  if (!(moved < kResampleTube * t))
    return fmt::format("resampling to {} vertices moved the curve by {:.3g} tube radii; refusing",
                       next.vertex_count(), moved / t);
  link = std::move(next);
  return "";
}

nlohmann::json stage_record(const StagePlan& stage, const tighten::TightenSummary& s) {
  return {{"kind", stage_kind_name(stage.kind)},
          {"vertices_per_unit_ropelength", stage.kind == StagePlan::Kind::refine ? stage.value : 0.0},
          {"coarsen", stage.kind == StagePlan::Kind::coarsen ? stage.value : 1.0},
          {"vertices", s.vertices},
          {"ropelength", s.ropelength},
          {"residual", s.residual},
          {"steps", s.steps},
          {"termination", tighten::termination_name(s.termination)}};
}

int run(const TightenArgs& a) {
  // From the start: a signal during the set-up (reading, the invariant check) stops the run at
  // its first step, with the results written, instead of killing it.
  std::signal(SIGINT, request_stop);
  std::signal(SIGTERM, request_stop);
  auto loaded = load_curve_or_report(a.input, a.format);
  if (!loaded) return kExitBadInput;
  if (!options_valid_or_report("tighten", a.options)) return kExitBadInput;
  for (const double rate : a.refine) {
    if (!(rate >= 0) || !std::isfinite(rate)) {
      std::cerr << "tighten: --refine expects vertex counts per unit ropelength >= 0\n";
      return kExitBadInput;
    }
  }
  geom::Link& link = *loaded;
  if (!link.constraint_lines.empty() && (a.coarsen > 1 || !a.refine.empty())) {
    std::cerr << a.input
              << ": --refine and --coarsen renumber the vertices, which the curve's constraint "
                 "lines name; not supported for constrained curves\n";
    return kExitBadInput;
  }
  const auto type_initial = identify_quietly(link);
  if (const std::string problem =
          check_run_directory(a.rundir, kOutputs, a.force || a.resume,
                              "use --resume to continue the run, --force to replace it");
      !problem.empty()) {
    std::cerr << problem << "\n";
    return kExitBadInput;
  }
  std::string log = kLogHeader;
  tighten::TightenStart start;
  Stages stages;
  if (a.resume) {
    if (const std::string problem = read_checkpoint(a.rundir, link, start, log, stages);
        !problem.empty()) {
      std::cerr << problem << "\n";
      return kExitBadInput;
    }
  }
  const std::vector<StagePlan> plan = plan_stages(a);
  std::vector<int> input_counts;
  for (const auto& c : loaded->components) input_counts.push_back(c.vertex_count());
  if (!a.resume && a.coarsen > 1) {
    // The run starts from the input, whatever polygon its first stage works on.
    const auto r = measure_plain(link, a.options.tau);
    const double t = thickness::stiff_thickness(r, a.options.tau);
    if (t > 0) start.ropelength_initial = r.length / t;
    // Checked before anything runs, so a refused coarsening writes nothing.
    if (const std::string problem = coarsen(link, a.coarsen, type_initial); !problem.empty()) {
      std::cerr << a.input << ": " << problem << "\n";
      return kExitBadInput;
    }
  }
  const bool terminal = ::isatty(STDERR_FILENO) != 0;
  StopRuleEta eta(a.options.stop_residual, a.options.max_steps, a.options.time_limit);
  report::FrameRecorder frames;  // for the report's player, at the output radius
  auto frame = [&](long step, const geom::Link& curve, double thickness) {
    if (!(thickness > 0)) return;
    geom::Link scaled = curve;
    tighten::scale_link(scaled, kOutputRadius / thickness);
    frames.record(step, scaled);
  };
  frame(start.steps, link, thickness::stiff_thickness(measure_plain(link, a.options.tau), a.options.tau));
  auto progress = [&](const tighten::TightenProgress& p) {
    if (frames.wants(p.step)) frame(p.step, *p.link, p.thickness);
    log += fmt::format("{},{:.6f},{:.6f},{:.12g},{:.12g},{:.12g},{:.6g},{},{},{:.6g},{},{},{}\n",
                       p.step, p.wall_seconds, p.cpu_seconds, p.length, p.thickness, p.ropelength,
                       p.residual, p.struts, p.kinks, p.step_size, p.corrections,
                       p.failed_solves, stages.current);
    if (terminal && p.step % 100 == 0) {
      const double left = eta.update(p.step, p.wall_seconds, p.cpu_seconds, p.residual);
      std::cerr << fmt::format(
          "\rstep {:>8}  Rop {:.6f}  residual {:.2e}  {:.0f} steps/s  ETA {}   ", p.step,
          p.ropelength, p.residual, p.step / std::max(p.wall_seconds, 1e-9),
          StopRuleEta::format(left));
    }
    if (a.checkpoint_every > 0 && p.step % a.checkpoint_every == 0)
      write_checkpoint(a.rundir, p, log, stages);
    return !g_stop.load();
  };
  tighten::TightenSummary s;
  const int first = stages.current;
  for (; stages.current < static_cast<int>(plan.size()); ++stages.current) {
    const StagePlan& stage = plan[static_cast<size_t>(stages.current)];
    // A resumed stage continues from its checkpoint, which is already at its resolution; the
    // coarse start was applied above.
    if (!(a.resume && stages.current == first)) {
      std::string problem;
      // A rate of 0 is a stage at the curve's own resolution (e.g. a coarse start: 0,2,4).
      if (stage.kind == StagePlan::Kind::refine && stage.value > 0)
        problem = refine(link, stage.value, a.options.tau);
      if (stage.kind == StagePlan::Kind::restore) {
        std::vector<int> counts = input_counts;  // the coarse counts doubled j times, at most these
        for (int& n : counts)
          n = std::min(n, ((n + a.coarsen - 1) / a.coarsen) << static_cast<int>(stage.value));
        problem = restore(link, counts, a.options.tau);
      }
      if (!problem.empty()) {
        std::cerr << a.input << ": " << problem << "\n";
        return kExitBadInput;
      }
    }
    if (!(a.resume && stages.current == first)) {
      stages.first_step = start.steps;
      stages.first_cpu = start.cpu_seconds;
    }
    tighten::TightenOptions options = a.options;
    options.max_steps = stages.first_step + a.options.max_steps;  // --max-steps is per stage
    if (a.stage_time_limit > 0) {  // a CPU budget of its own, within --time-limit
      const double stage_end = stages.first_cpu + a.stage_time_limit;
      options.time_limit = a.options.time_limit > 0 ? std::min(a.options.time_limit, stage_end) : stage_end;
    }
    try {
      s = tighten::tighten(link, options, progress, start);
    } catch (const std::invalid_argument& e) {
      std::cerr << a.input << ": " << e.what() << "\n";
      return kExitBadInput;
    }
    stages.records.push_back(stage_record(stage, s));
    // The stage's own budget ends the stage; --time-limit ends the run.
    const bool out_of_time = s.termination == tighten::Termination::time_limit &&
                             (a.options.time_limit > 0 && s.cpu_seconds >= a.options.time_limit);
    if (s.termination == tighten::Termination::interrupted || out_of_time) break;
    start = {};  // counters and clocks carry on; the method's memory does not
    tighten::carry_counters(s, start);
  }
  if (terminal) std::cerr << "\n";
  const auto type_final = identify_quietly(link);
  nlohmann::json summary = summary_json(a, s, stages);
  const bool open = std::any_of(link.components.begin(), link.components.end(),
                                [](const geom::Component& c) { return !c.closed; });
  // The type check covers the whole run: every step is certified an isotopy, the resampling
  // between refinement stages is not.
  add_type_check(summary, type_initial, type_final, open);
  tighten::scale_link(link, kOutputRadius);  // vertices and constraint lines
  fs::create_directories(a.rundir);
  io::write_curve_file((fs::path(a.rundir) / "final.vect").string(), link, io::CurveFormat::vect,
                       true);
  write_text(fs::path(a.rundir) / "final.struts", struts_text(s));
  write_text(fs::path(a.rundir) / "log.csv", log);
  write_text(fs::path(a.rundir) / "summary.json", summary.dump(2) + "\n");
  frames.record(s.steps, link);
  write_text(fs::path(a.rundir) / "frames.json", frames.to_json("step"));
  std::cout << fmt::format(
      "{}: Rop_p {:.6f} -> {:.6f}, residual {:.2e}, {} steps, {:.1f} CPU s ({})\n", a.input,
      s.ropelength_initial, s.ropelength, s.residual, s.steps, s.cpu_seconds,
      tighten::termination_name(s.termination));
  std::cout << type_line(type_initial, type_final, open);
  std::cout << "results in " << a.rundir << "/ (final.vect, final.struts, log.csv, summary.json, frames.json)\n";
  return a.report ? write_report_file(a.rundir, "", true) : kExitOk;
}

}  // namespace

std::function<int()> add_tighten_command(CLI::App& app) {
  auto args = std::make_shared<TightenArgs>();
  CLI::App* cmd = app.add_subcommand(
      "tighten", "Minimise ropelength by constrained gradient descent (Ashton et al. 2011).");
  cmd->add_option("input", args->input, "Curve file or builtin:NAME[:N] (as for measure)")
      ->required();
  cmd->add_option("-o,--output", args->rundir, "Run directory for the results")->required();
  cmd->add_option("--format", args->format, "Input format when the extension does not tell")
      ->check(CLI::IsMember({"vect", "tsv", "xyz", "txt", "json"}));
  cmd->add_option("--tau", args->options.tau, "Stiffness tau >= 1")->capture_default_str();
  cmd->add_option("--stop-residual", args->options.stop_residual,
                  "Stop when |(-grad L)_I| / |grad L| is at most this")
      ->capture_default_str();
  cmd->add_option("--max-steps", args->options.max_steps, "Stop after this many steps")
      ->capture_default_str();
  cmd->add_option("--time-limit", args->options.time_limit,
                  "Stop after this many CPU seconds (0: none)")
      ->capture_default_str();
  cmd->add_option("--stage-time-limit", args->stage_time_limit,
                  "End each --refine/--coarsen stage after this many CPU seconds of its own and go on "
                  "to the next (0: none; --time-limit still ends the run)")
      ->capture_default_str()
      ->check(CLI::NonNegativeNumber);
  cmd->add_option("--active-tolerance", args->options.active_tolerance,
                  "Struts and kinks within this relative distance of the thickness are active")
      ->capture_default_str();
  cmd->add_option("--kink-tolerance", args->options.kink_tolerance,
                  "Vertices within this relative distance of tau x thickness are kinks (negative: "
                  "--active-tolerance); a few per cent for finely sampled curves, whose MinRad is "
                  "stiff (e.g. 0.05 for a 2400-vertex trefoil)")
      ->capture_default_str()
      ->check(CLI::Range(-1.0, 0.5));
  cmd->add_option("--max-step", args->options.max_step,
                  "Largest vertex move of a step, relative to the thickness")
      ->capture_default_str();
  cmd->add_option("--equilateral", args->options.equilateral,
                  "Weight of the equilateral penalty added to length (0: off)")
      ->capture_default_str();
  cmd->add_option("--correction", args->options.correction,
                  "Undo the drift below the thickness by a Newton step on the contacts, or by "
                  "rescaling the curve")
      ->transform(CLI::CheckedTransformer(
          std::map<std::string, tighten::Correction>{{"newton", tighten::Correction::newton},
                                                     {"rescale", tighten::Correction::rescale}}))
      ->default_str("newton");
  cmd->add_option("--method", args->options.method,
                  "Step direction: the constrained gradient (Ashton et al.), or newton: an SQP "
                  "step on the loaded struts and kinks with the Lagrangian Hessian, falling back on "
                  "the gradient step where it fails")
      ->transform(CLI::CheckedTransformer(
          std::map<std::string, tighten::Method>{{"gradient", tighten::Method::gradient},
                                                 {"newton", tighten::Method::newton}}))
      ->default_str("gradient");
  cmd->add_option("--newton-damping", args->options.newton.damping,
                  "First Levenberg-Marquardt damping of --method newton, relative to 1 / mean edge")
      ->capture_default_str();
  cmd->add_option("--newton-from", args->options.newton_switch_residual,
                  "--method newton: try the SQP step once the residual is below this (gradient steps "
                  "before)")
      ->capture_default_str();
  cmd->add_option("--newton-inequality-ratio", args->options.newton_inequality_ratio,
                  "--method newton: once the struts and kinks near contact outnumber R times the "
                  "coordinates, the SQP step takes them all as inequalities (an interior-point QP) "
                  "and is tried from residual --newton-inequalities-from (0: always)")
      ->capture_default_str();
  cmd->add_option("--newton-inequalities-from", args->options.newton_inequality_switch_residual,
                  "--method newton: with inequalities, try the SQP step once the residual is below this")
      ->capture_default_str();
  cmd->add_option("--nonmonotone", args->options.nonmonotone_memory,
                  "Accept a step whose ropelength is below the largest of the last M (1: every "
                  "step lowers it)")
      ->capture_default_str();
  cmd->add_option("--free-boost", args->options.free_boost,
                  "Multiply the step at vertices no strut or kink touches by this factor "
                  "(Ashton et al. 4.8: strut-free segments straighten faster; 1: off)")
      ->capture_default_str();
  cmd->add_flag("!--no-spectral", args->options.spectral_steps,
                "First trial of each line search twice the last step, not the spectral step");
  cmd->add_option("--refine", args->refine,
                  "Refinement stages: resample to this many vertices per unit ropelength before "
                  "each stage, e.g. 2,4,8; 0 keeps the curve's own vertices for that stage, e.g. 0,2,4 "
                  "(--max-steps and --stop-residual apply per stage, --time-limit to the whole run)")
      ->delimiter(',');
  cmd->add_option("--coarsen", args->coarsen,
                  "Start on every K-th vertex of the input (checked to be the same knot type), "
                  "then the --refine stages, or stages doubling the vertex counts back to the input's: "
                  "a coarse polygon escapes stalls of fine ones and converges much faster "
                  "(trefoil150: --coarsen 5; fig8_180: --coarsen 4)")
      ->check(CLI::Range(1, 1000))
      ->capture_default_str();
  cmd->add_flag("--force", args->force, "Replace the files of a previous run in the run directory");
  cmd->add_flag("--report", args->report, "Also write RUNDIR/report.html (as taut report)");
  cmd->add_flag("--resume", args->resume, "Continue the run in RUNDIR from its last checkpoint");
  cmd->add_option("--checkpoint-every", args->checkpoint_every,
                  "Write checkpoint.vect/.json and log.csv every this many steps (0: never)")
      ->capture_default_str();
  return [args] { return run(*args); };
}

}  // namespace taut::cli
