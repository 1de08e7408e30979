#pragma once
// Sub-commands of the taut CLI. Each registers its options and returns the exit code.

#include <CLI/CLI.hpp>
#include <functional>
#include <string>

namespace taut::cli {

/// Exit codes: 0 success, 1 failure of a run, 2 bad input or usage.
constexpr int kExitOk = 0;
constexpr int kExitRunFailed = 1;
constexpr int kExitBadInput = 2;

/// Adds `measure` to the app; the returned function runs it after parsing.
std::function<int()> add_measure_command(CLI::App& app);
/// Adds `identify` and `identify-table`.
std::function<int()> add_identify_command(CLI::App& app);
std::function<int()> add_identify_table_command(CLI::App& app);
/// Adds `plot`.
std::function<int()> add_plot_command(CLI::App& app);
/// Adds `mesh`.
std::function<int()> add_mesh_command(CLI::App& app);
/// Adds `make`.
std::function<int()> add_make_command(CLI::App& app);
/// Adds `inflate`.
std::function<int()> add_inflate_command(CLI::App& app);
/// Adds `adsorb`.
std::function<int()> add_adsorb_command(CLI::App& app);
/// Adds `atlas`.
std::function<int()> add_atlas_command(CLI::App& app);
/// Adds `report`.
std::function<int()> add_report_command(CLI::App& app);
/// The HTML report of RUNDIR written to output ("": RUNDIR/report.html); prints its path and size.
/// Returns an exit code (kExitBadInput when the run directory cannot be read).
int write_report_file(const std::string& rundir, const std::string& output, bool overwrite);
/// Adds `relax`.
std::function<int()> add_relax_command(CLI::App& app);
/// Adds `tighten`.
std::function<int()> add_tighten_command(CLI::App& app);

}  // namespace taut::cli
