#pragma once
// A tightening run in a directory: the one entry point the CLI, the atlas and other callers share.
// It plans (or reads the plan of a run being resumed), runs the pipeline, stores checkpoints and
// writes the results:
//   final.vect     the tight curve at tube radius 1/2 (the convention of ridgerunner and the atlas)
//   final.struts   ridgerunner's strut format: struts, then kinks, with their multipliers
//   log.csv        one row per step (log_header())
//   summary.json   the figures, the strategy chosen, the stages and the test that ended the run
//   checkpoint.json / checkpoint.vect   the state to resume from (the plan with it)
// A resume reads everything from the directory, never from the caller's options; resuming a
// finished run changes nothing.

#include <nlohmann/json.hpp>
#include <optional>
#include <string>

#include "taut/tighten/pipeline.hpp"

namespace taut::tighten {

/// Files are written at tube radius 1/2.
constexpr double kOutputRadius = 0.5;

/// The files a tightening run directory may hold (besides what other commands add: frames.json,
/// report.html).
const std::vector<std::string>& run_directory_files();

struct RunRequest {
  std::string input_name;  ///< summary.json's "input"
  geom::Link input;        ///< ignored when resuming
  PipelineOptions options;  ///< ignored when resuming
  std::string dir;
  bool resume = false;
  /// Sees every step of a relaxation the run begins with (not called when resuming).
  relax::RelaxCallback relax_progress;
  long checkpoint_every = 1000;  ///< steps between checkpoints (0: only at an interruption); a resume keeps the run's
};

struct RunOutcome {
  PipelineState state;  ///< state.link: the final curve at tube radius 1/2
  PipelineResult result;
  nlohmann::json summary;  ///< what summary.json holds
  bool already_finished = false;  ///< a resume of a finished run: nothing was run or written
};

/// Runs or resumes the tightening in request.dir (created when missing). Throws io::ParseError for
/// an unreadable checkpoint, std::invalid_argument for a refused plan, curve or missing checkpoint,
/// std::runtime_error when a file cannot be written (a directory that cannot be made or written
/// into fails before the run starts). An interrupted run (the callback returned
/// false) leaves a checkpoint at the interruption and its results so far.
RunOutcome tighten_in_directory(const RunRequest& request, const PipelineCallback& progress = {});

/// The checkpoint as JSON and back (throws std::invalid_argument naming what is missing).
nlohmann::json state_to_json(const PipelineState& state);
PipelineState state_from_json(const nlohmann::json& j, const std::string& name);

/// Writes checkpoint.json (in one rename: it carries the curve and the length of the log it
/// belongs to) and, for viewers, checkpoint.vect and log.csv.
void write_checkpoint(const std::string& dir, const PipelineState& state);
/// The text of checkpoint.json read back (io::ParseError for its curves, std::invalid_argument for
/// the rest); `log_bytes`, when given, receives the length of log.csv it belongs to.
PipelineState parse_checkpoint(const std::string& text, const std::string& name, size_t* log_bytes = nullptr);
/// Reads dir/checkpoint.json with log.csv (rows written after the checkpoint are dropped).
PipelineState read_checkpoint(const std::string& dir);

/// summary.json of a run.
nlohmann::json summary_json(const PipelineState& state, const PipelineResult& r);
/// final.struts of a summary at tube radius kOutputRadius.
std::string struts_text(const TightenSummary& s);

}  // namespace taut::tighten
