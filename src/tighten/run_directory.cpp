#include "taut/tighten/run_directory.hpp"

#include <fmt/format.h>

#include <filesystem>
#include <fstream>
#include <sstream>

#include "taut/io/curve_file.hpp"
#include "taut/io/struts_file.hpp"
#include "taut/io/parse_error.hpp"
#include "taut/tighten/vertex_constraints.hpp"
#include "taut/topology/type_check.hpp"

// The checkpoint's parts, field by field (nlohmann-json finds these by argument lookup; doubles
// are written with 17 digits, so that they read back exactly).
namespace taut::topology {
NLOHMANN_DEFINE_TYPE_NON_INTRUSIVE_WITH_DEFAULT(IsotopyOptions, max_depth, exact_fallback)
}  // namespace taut::topology

namespace taut::tighten {
NLOHMANN_JSON_SERIALIZE_ENUM(Method, {{Method::gradient, "gradient"}, {Method::newton, "newton"}})
NLOHMANN_JSON_SERIALIZE_ENUM(Correction, {{Correction::newton, "newton"}, {Correction::rescale, "rescale"}})
NLOHMANN_JSON_SERIALIZE_ENUM(StageKind, {{StageKind::plain, "plain"},
                                         {StageKind::coarsen, "coarsen"},
                                         {StageKind::refine, "refine"},
                                         {StageKind::restore, "restore"},
                                         {StageKind::polish, "polish"}})
NLOHMANN_JSON_SERIALIZE_ENUM(Termination, {{Termination::converged, "converged"},
                                           {Termination::max_steps, "max_steps"},
                                           {Termination::time_limit, "time_limit"},
                                           {Termination::stalled, "stalled"},
                                           {Termination::interrupted, "interrupted"}})
NLOHMANN_DEFINE_TYPE_NON_INTRUSIVE_WITH_DEFAULT(NnlsOptions, max_iterations, tolerance, regularization,
                                                max_proximal_steps, interior_point, interior_point_columns,
                                                start_all_free, max_dense_entries)
NLOHMANN_DEFINE_TYPE_NON_INTRUSIVE_WITH_DEFAULT(NewtonStepOptions, damping, dual_regularization, load_threshold,
                                                tau, violation_tolerance, rounds, inequality)
NLOHMANN_DEFINE_TYPE_NON_INTRUSIVE_WITH_DEFAULT(TightenOptions, tau, stop_residual, plateau_window,
                                                plateau_tolerance, max_steps, time_limit, active_tolerance,
                                                kink_tolerance, max_step, min_step, equilateral, correction,
                                                correction_tolerance, spectral_steps, nonmonotone_memory,
                                                free_boost, method, newton, newton_max_step,
                                                newton_switch_residual, newton_inequality_ratio,
                                                newton_inequality_switch_residual, nnls, isotopy)
NLOHMANN_DEFINE_TYPE_NON_INTRUSIVE_WITH_DEFAULT(Stage, kind, value, attempt, coarsen)
NLOHMANN_DEFINE_TYPE_NON_INTRUSIVE_WITH_DEFAULT(RelaxRecord, done, steps, ropelength_before, ropelength_after,
                                                cpu_seconds)
NLOHMANN_DEFINE_TYPE_NON_INTRUSIVE_WITH_DEFAULT(Plan, stages, tighten, coarsen, input_counts, stage_time_limit,
                                                strategy, relax)
NLOHMANN_DEFINE_TYPE_NON_INTRUSIVE_WITH_DEFAULT(TightenStart, steps, certified_steps, isotopy_refusals, rejected_trials,
                                                failed_solves, failed_corrections, step_size, cpu_seconds,
                                                wall_seconds, ropelength_initial, previous_positions,
                                                previous_direction, recent_merits, loaded_constraints,
                                                previous_constraints, newton_damping, newton_steps, newton_wait,
                                                newton_backoff, recent_ropelengths)

namespace {

namespace fs = std::filesystem;

constexpr const char* kCheckpointFormat = "taut-tighten-checkpoint-2";

// A stage record as summary.json and the checkpoint spell it (the fields are the user's contract).
nlohmann::json record_json(const StageRecord& r) {
  return {{"kind", stage_kind_name(r.stage.kind)},
          {"vertices_per_unit_ropelength",
           r.stage.kind == StageKind::refine || r.stage.kind == StageKind::polish ? r.stage.value : 0.0},
          {"coarsen", r.stage.kind == StageKind::coarsen ? r.stage.value : 1.0},
          {"value", r.stage.value},
          {"attempt", r.stage.attempt},
          {"start_coarsen", r.stage.coarsen},
          {"vertices", r.vertices},
          {"ropelength", r.ropelength},
          {"residual", r.residual},
          {"steps", r.steps},
          {"termination", termination_name(r.termination)},
          {"stop_test", r.stop_test}};
}

StageRecord record_from_json(const nlohmann::json& j) {
  StageRecord r;
  r.stage = {j.at("kind").get<StageKind>(), j.at("value").get<double>(), j.at("attempt").get<int>(),
             j.at("start_coarsen").get<int>()};
  r.vertices = j.at("vertices").get<int>();
  r.ropelength = j.at("ropelength").get<double>();
  r.residual = j.at("residual").get<double>();
  r.steps = j.at("steps").get<long>();
  r.termination = j.at("termination").get<Termination>();
  r.stop_test = j.value("stop_test", "");
  return r;
}

// The stage records of one start (attempt), or of all (-1).
nlohmann::json records_json(const std::vector<StageRecord>& records, int attempt = -1) {
  nlohmann::json a = nlohmann::json::array();
  for (const auto& r : records)
    if (attempt < 0 || r.stage.attempt == attempt || r.stage.attempt == kPolishAttempt) a.push_back(record_json(r));
  return a;
}

nlohmann::json attempt_json(const AttemptRecord& a, bool chosen) {
  return {{"coarsen", a.coarsen},       {"ropelength", a.ropelength},
          {"residual", a.residual},     {"steps", a.steps},
          {"termination", termination_name(a.termination)},
          {"type_preserved", a.type_preserved ? nlohmann::json(*a.type_preserved) : nlohmann::json()},
          {"chosen", chosen}};
}

// Every start so far, the chosen one marked (the checkpoint's "attempts", summary.json's "starts").
nlohmann::json attempts_json(const PipelineState& st) {
  nlohmann::json a = nlohmann::json::array();
  for (size_t k = 0; k < st.attempts.size(); ++k)
    a.push_back(attempt_json(st.attempts[k], static_cast<int>(k) == st.best_attempt));
  return a;
}

AttemptRecord attempt_from_json(const nlohmann::json& j) {
  AttemptRecord a;
  a.coarsen = j.at("coarsen").get<int>();
  a.ropelength = j.at("ropelength").get<double>();
  a.residual = j.at("residual").get<double>();
  a.steps = j.at("steps").get<long>();
  a.termination = j.at("termination").get<Termination>();
  if (!j.at("type_preserved").is_null()) a.type_preserved = j.at("type_preserved").get<bool>();
  return a;
}

std::string read_text(const fs::path& path) {
  std::ifstream in(path, std::ios::binary);
  std::stringstream s;
  s << in.rdbuf();
  return s.str();
}

void write_text(const fs::path& path, const std::string& text) {
  io::write_file_atomically(path.string(), text, true);
}

// The results of a run that ended (or was interrupted), and for a finished one the checkpoint
// that says so, last: a kill before it resumes from the older checkpoint and writes the same.
void write_results(const fs::path& dir, const PipelineState& st, const PipelineResult& r,
                   const nlohmann::json& summary) {
  geom::Link out = st.link;
  scale_link(out, kOutputRadius);  // vertices and constraint lines
  io::write_curve_file((dir / "final.vect").string(), out, io::CurveFormat::vect, true);
  write_text(dir / "final.struts", struts_text(r.summary));
  write_text(dir / "log.csv", st.log);
  write_text(dir / "summary.json", summary.dump(2) + "\n");
  if (st.finished) write_checkpoint(dir.string(), st);
}

// A curve stored in a checkpoint as VECT text: a ParseError names the field.
geom::Link checkpoint_curve(const nlohmann::json& j, const char* field, const std::string& name) {
  geom::Link link = io::read_vect(j.at(field).get<std::string>(), name + " (" + field + ")");
  try {
    geom::validate_link(link);
  } catch (const std::invalid_argument& e) {
    throw io::ParseError(name + " (" + field + ")", 0, e.what());
  }
  return link;
}

}  // namespace

const std::vector<std::string>& run_directory_files() {
  static const std::vector<std::string> files = {"final.vect", "final.struts", "log.csv", "summary.json",
                                                 "checkpoint.vect", "checkpoint.json"};
  return files;
}

nlohmann::json state_to_json(const PipelineState& st) {
  nlohmann::json j = st.start;  // the engine's counters and memory at the top level
  j["format"] = kCheckpointFormat;
  j["plan"] = st.plan;
  j["input_vect"] = io::write_vect(st.input);
  j["curve_vect"] = io::write_vect(st.link);
  j["stage"] = st.stage;
  j["stage_started"] = st.stage_started;
  j["stage_first_step"] = st.stage_first_step;
  j["stage_first_cpu"] = st.stage_first_cpu;
  j["stages"] = records_json(st.records);
  j["log_bytes"] = st.log.size();
  j["finished"] = st.finished;
  j["input_name"] = st.input_name;
  j["checkpoint_every"] = st.checkpoint_every;
  j["attempts"] = attempts_json(st);
  j["best_attempt"] = st.best_attempt;
  if (st.best_attempt >= 0) j["best_vect"] = io::write_vect(st.best_link);
  return j;
}

PipelineState state_from_json(const nlohmann::json& j, const std::string& name) {
  if (!j.is_object() || j.value("format", nlohmann::json()) != kCheckpointFormat)
    throw std::invalid_argument(name + ": a checkpoint of another taut version (no plan in it); start the run "
                                       "again with --force");
  PipelineState st;
  try {
    st.start = j.get<TightenStart>();
    st.plan = j.at("plan").get<Plan>();
    st.stage = j.at("stage").get<int>();
    st.stage_started = j.at("stage_started").get<bool>();
    st.stage_first_step = j.at("stage_first_step").get<long>();
    st.stage_first_cpu = j.at("stage_first_cpu").get<double>();
    for (const auto& r : j.at("stages")) st.records.push_back(record_from_json(r));
    st.finished = j.at("finished").get<bool>();
    st.input_name = j.value("input_name", "");
    st.checkpoint_every = j.at("checkpoint_every").get<long>();
    for (const auto& a : j.at("attempts")) st.attempts.push_back(attempt_from_json(a));
    st.best_attempt = j.at("best_attempt").get<int>();
    st.input = checkpoint_curve(j, "input_vect", name);
    st.link = checkpoint_curve(j, "curve_vect", name);
    if (st.best_attempt >= 0) st.best_link = checkpoint_curve(j, "best_vect", name);
  } catch (const nlohmann::json::exception& e) {
    throw std::invalid_argument(name + ": expected a taut checkpoint (" + e.what() + ")");
  }
  if (st.stage < 0 || st.stage > static_cast<int>(st.plan.stages.size()))
    throw std::invalid_argument(name + ": expected a stage of the plan");
  if (st.best_attempt >= static_cast<int>(st.attempts.size()))
    throw std::invalid_argument(name + ": expected best_attempt to be one of the attempts");
  if (st.checkpoint_every < 0) throw std::invalid_argument(name + ": expected checkpoint_every >= 0");
  st.plan.tighten.validate();
  return st;
}

PipelineState parse_checkpoint(const std::string& text, const std::string& name, size_t* log_bytes) {
  nlohmann::json j;
  try {
    j = nlohmann::json::parse(text);
  } catch (const nlohmann::json::exception& e) {
    throw std::invalid_argument(name + ": expected a taut checkpoint (" + e.what() + ")");
  }
  PipelineState st = state_from_json(j, name);
  if (log_bytes) *log_bytes = j.value("log_bytes", std::string::npos);
  return st;
}

void write_checkpoint(const std::string& dir, const PipelineState& st) {
  fs::create_directories(dir);
  write_text(fs::path(dir) / "log.csv", st.log);
  write_text(fs::path(dir) / "checkpoint.json", state_to_json(st).dump(2) + "\n");
  write_text(fs::path(dir) / "checkpoint.vect", io::write_vect(st.link));
}

PipelineState read_checkpoint(const std::string& dir) {
  const fs::path cp = fs::path(dir) / "checkpoint.json";
  if (!fs::exists(cp)) throw std::invalid_argument(dir + ": no checkpoint to resume from (checkpoint.json)");
  size_t log_bytes = std::string::npos;
  PipelineState st = parse_checkpoint(read_text(cp), cp.string(), &log_bytes);
  std::string log = read_text(fs::path(dir) / "log.csv");
  // Rows written after the checkpoint (a kill between the two writes) are dropped.
  if (log_bytes < log.size()) log.resize(log_bytes);
  st.log = log.rfind(log_header(), 0) == 0 ? log : log_header();
  return st;
}

std::string struts_text(const TightenSummary& s) {
  io::StrutsFile file;
  for (size_t k = 0; k < s.final_struts.size(); ++k) {
    const auto& st = s.final_struts[k];
    file.struts.push_back({st.comp_a, st.comp_b, st.edge_a, st.edge_b, st.s, st.t, st.distance * kOutputRadius,
                           s.multipliers[static_cast<long>(k)]});
  }
  for (size_t k = 0; k < s.final_kinks.size(); ++k) {
    const auto& kk = s.final_kinks[k];
    file.kinks.push_back({kk.component, kk.vertex, kk.minrad * kOutputRadius,
                          s.multipliers[static_cast<long>(s.final_struts.size() + k)]});
  }
  return io::write_struts(file);
}

nlohmann::json summary_json(const PipelineState& st, const PipelineResult& r) {
  const TightenSummary& s = r.summary;
  nlohmann::json j;
  // The stages of the start the result is from; every start in "starts".
  const int chosen = std::max(st.best_attempt, 0);
  j["stages"] = records_json(st.records, st.attempts.empty() ? -1 : chosen);
  j["starts"] = attempts_json(st);
  j["input"] = st.input_name;
  j["termination"] = termination_name(s.termination);
  j["stop_test"] = s.stop_test;
  j["strategy"] = st.plan.strategy;
  if (st.plan.relax.done)
    j["relax"] = {{"steps", st.plan.relax.steps},
                  {"ropelength_before", st.plan.relax.ropelength_before},
                  {"ropelength_after", st.plan.relax.ropelength_after},
                  {"cpu_seconds", st.plan.relax.cpu_seconds}};
  j["coarsen"] = st.attempts.empty() ? st.plan.coarsen : st.attempts[static_cast<size_t>(chosen)].coarsen;
  j["ropelength_initial"] = s.ropelength_initial;
  j["ropelength"] = s.ropelength;
  j["thickness"] = kOutputRadius;
  j["residual"] = s.residual;
  j["steps"] = s.steps;
  j["certified_steps"] = s.certified_steps;
  j["isotopy_refusals"] = s.isotopy_refusals;
  j["rejected_trials"] = s.rejected_trials;
  j["failed_solves"] = s.failed_solves;
  j["failed_corrections"] = s.failed_corrections;
  j["method"] = method_name(st.plan.tighten.method);
  j["newton_steps"] = s.newton_steps;
  j["cpu_seconds"] = s.cpu_seconds;
  j["wall_seconds"] = s.wall_seconds;
  j["vertices"] = s.vertices;
  j["struts"] = s.struts;
  j["kinks"] = s.kinks;
  j["options"] = st.plan.tighten.to_string();
  // The type check covers the whole run: every step is certified an isotopy, the resampling
  // between stages keeps the curve inside its tube.
  topology::add_type_check(j, r.type_initial, r.type_final, r.open);
  return j;
}

RunOutcome tighten_in_directory(const RunRequest& request, const PipelineCallback& progress) {
  RunOutcome out;
  const fs::path dir(request.dir);
  if (request.resume) {
    out.state = read_checkpoint(request.dir);
    if (out.state.finished) {
      out.already_finished = true;
      out.summary = nlohmann::json::parse(read_text(dir / "summary.json"));
      scale_link(out.state.link, kOutputRadius);
      return out;
    }
  } else {
    request.options.validate();
    const auto type = topology::identify_quietly(request.input);
    out.state = begin_pipeline(request.input, request.options, type, request.relax_progress);
    out.state.input_name = request.input_name;
    out.state.checkpoint_every = request.checkpoint_every;
  }
  // Before any work: a folder that cannot be made or written fails now, not after the run.
  std::error_code ec;
  const bool made_dir = !fs::exists(dir, ec);
  fs::create_directories(dir, ec);
  if (ec) throw std::runtime_error(request.dir + ": cannot create the run directory (" + ec.message() + ")");
  try {
    write_text(dir / "log.csv", out.state.log);
  } catch (const std::exception&) {
    throw std::runtime_error(request.dir + ": cannot write into the run directory");
  }
  CheckpointSink sink{out.state.checkpoint_every,
                      [&](const PipelineState& st) { write_checkpoint(request.dir, st); }};
  try {
    out.result = run_pipeline(out.state, progress, sink);
  } catch (const std::invalid_argument&) {
    // Refused before its first step (a stage's curve could not be made): a fresh run leaves
    // nothing behind, as a refused input does.
    if (!request.resume && out.state.start.steps == 0) {
      for (const auto& f : run_directory_files()) fs::remove(dir / f, ec);
      if (made_dir) fs::remove(dir, ec);
    }
    throw;
  }
  out.summary = summary_json(out.state, out.result);
  write_results(dir, out.state, out.result, out.summary);
  scale_link(out.state.link, kOutputRadius);
  return out;
}

}  // namespace taut::tighten
