#pragma once
// One row of an atlas: the whole job of one input, as the local pool's workers, MPI ranks and
// Python run it.

#include <functional>
#include <string>

#include "taut/atlas/jobs.hpp"
#include "taut/atlas/settings.hpp"
#include "taut/atlas/store.hpp"

namespace taut::atlas {

/// The folder of a row's run under RUNS: NAME.DIGEST, DIGEST eight hex digits of the settings key
/// (FNV-1a), so that a run with other settings does not take up the results of the first.
std::string run_folder_name(const std::string& name, const std::string& settings_key);

/// Runs one job: the input read (a curve file or a curve name) and identified, its start made
/// (atlas_start), the tightening pipeline of `taut tighten` with these settings in
/// RUNS/run_folder_name (resumed from its checkpoint when an earlier atlas was stopped during it;
/// a checkpoint of an older taut starts it again), the final curve measured (Rop_p, the smooth
/// bound) and identified again. Never throws for a bad input or a failed run: the row says so
/// (termination "refused" or "failed", `error`). `keep_going` false stops the run with a
/// checkpoint (termination "interrupted").
Row run_row(const Job& job, const RunSettings& settings, const std::string& runs_dir,
            const std::function<bool()>& keep_going = {});

}  // namespace taut::atlas
