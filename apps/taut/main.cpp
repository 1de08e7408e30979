// taut: shapes of thick, self-avoiding curves. Parsing and printing only; the work is libtaut's.

#include <CLI/CLI.hpp>
#include <iostream>

#include "commands.hpp"

int main(int argc, char** argv) {
  CLI::App app{"taut: shapes of thick, self-avoiding curves (ropelength, thickness, tight knots)"};
  app.set_version_flag("--version", "taut 0.1.0");
  app.require_subcommand(1);
  const auto run_measure = taut::cli::add_measure_command(app);
  const auto run_tighten = taut::cli::add_tighten_command(app);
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
  return taut::cli::kExitBadInput;
}
