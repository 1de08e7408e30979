// taut: shapes of thick, self-avoiding curves. Parsing and printing only; the work is libtaut's.

#include <malloc.h>

#include <CLI/CLI.hpp>
#include <iostream>

#include "commands.hpp"

int main(int argc, char** argv) {
  // Every tightening step allocates and frees the same large sparse-factorisation buffers; keep
  // them in the heap instead of returning them to the kernel each time (halves the time per step
  // on a 200-vertex Hopf link: page faults were a third of it).
  mallopt(M_MMAP_THRESHOLD, 256 << 20);
  mallopt(M_TRIM_THRESHOLD, 512 << 20);
  CLI::App app{"taut: shapes of thick, self-avoiding curves (ropelength, thickness, tight knots, elastic curves on surfaces)"};
  app.set_version_flag("--version", "taut 0.1.0");
  app.require_subcommand(1);
  const auto run_measure = taut::cli::add_measure_command(app);
  const auto run_tighten = taut::cli::add_tighten_command(app);
  const auto run_adsorb = taut::cli::add_adsorb_command(app);
  const auto run_inflate = taut::cli::add_inflate_command(app);
  const auto run_identify = taut::cli::add_identify_command(app);
  const auto run_make = taut::cli::add_make_command(app);
  const auto run_mesh = taut::cli::add_mesh_command(app);
  const auto run_plot = taut::cli::add_plot_command(app);
  const auto run_report = taut::cli::add_report_command(app);
  const auto run_atlas = taut::cli::add_atlas_command(app);
  const auto run_identify_table = taut::cli::add_identify_table_command(app);
  try {
    app.parse(argc, argv);
  } catch (const CLI::CallForHelp& e) {
    return app.exit(e);
  } catch (const CLI::CallForVersion& e) {
    return app.exit(e);
  } catch (const CLI::ParseError& e) {
    app.exit(e);
    return taut::cli::kExitBadInput;
  }
  if (app.got_subcommand("measure")) return run_measure();
  if (app.got_subcommand("tighten")) return run_tighten();
  if (app.got_subcommand("adsorb")) return run_adsorb();
  if (app.got_subcommand("inflate")) return run_inflate();
  if (app.got_subcommand("identify")) return run_identify();
  if (app.got_subcommand("make")) return run_make();
  if (app.got_subcommand("mesh")) return run_mesh();
  if (app.got_subcommand("plot")) return run_plot();
  if (app.got_subcommand("report")) return run_report();
  if (app.got_subcommand("atlas")) return run_atlas();
  if (app.got_subcommand("identify-table")) return run_identify_table();
  return taut::cli::kExitBadInput;
}
