#pragma once
// The settings of an atlas's runs: what each row's tightening is given, the key that tells rows
// of other settings apart in the database, and the command that repeats one row.

#include <string>
#include <vector>

#include "taut/tighten/pipeline.hpp"

namespace taut::atlas {

struct RunSettings {
  /// Refinement stages (vertices per unit ropelength); empty: the pipeline's default.
  std::vector<double> refine;
  double stop_residual = 1e-3;  ///< each run stops at this residual
  double time_limit = 60;       ///< CPU seconds per run (0: none)
  double stage_time_limit = 0;  ///< CPU seconds per stage (0: none)
  long max_steps = 0;           ///< steps per stage (0: no limit)
  int coarsen = 0;              ///< 0: the pipeline chooses
  double resolution = -1;       ///< < 0: the pipeline chooses
  std::string relax = "auto";   ///< auto (the pipeline relaxes rough starts), yes or no

  /// Throws std::invalid_argument naming the bad field.
  void validate() const;
  /// The key of the database's rows: these settings and the version of the strategy that uses them
  /// (a changed strategy makes rows of its own).
  std::string key() const;
  /// The settings of a key (the inverse of key()); throws std::invalid_argument for a key that is
  /// not one.
  static RunSettings from_key(const std::string& key);
  /// The options of `taut atlas` that give these settings (every one, also the defaults, so that
  /// the command means the same when defaults change).
  std::vector<std::string> arguments() const;
  /// The tightening pipeline's options of each run.
  tighten::PipelineOptions pipeline_options() const;
};

/// The command that makes the row of `input` with these settings: `taut atlas INPUT --db
/// atlas.sqlite ...`.
std::string command_of(const std::string& input, const RunSettings& settings);

/// The machine this process runs on, for the records of a run: CPU model, cores, OS.
std::string machine_description();

}  // namespace taut::atlas
