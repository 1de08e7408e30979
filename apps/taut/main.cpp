// taut: shapes of thick, self-avoiding curves. Parsing and printing only; the work is libtaut's.

#include <malloc.h>

#include <CLI/CLI.hpp>
#include <algorithm>
#include <functional>
#include <utility>
#include <iostream>
#include <string>
#include <vector>

#include "commands.hpp"

namespace {

// Edit distance, for "did you mean" on a mistyped command.
size_t edit_distance(const std::string& a, const std::string& b) {
  std::vector<size_t> row(b.size() + 1);
  for (size_t j = 0; j <= b.size(); ++j) row[j] = j;
  for (size_t i = 1; i <= a.size(); ++i) {
    size_t diagonal = row[0];
    row[0] = i;
    for (size_t j = 1; j <= b.size(); ++j) {
      const size_t up = row[j];
      row[j] = std::min({row[j] + 1, row[j - 1] + 1, diagonal + (a[i - 1] != b[j - 1])});
      diagonal = up;
    }
  }
  return row[b.size()];
}

// The command a first word that is none was probably meant to be ("" when none is close).
std::string nearest_command(const CLI::App& app, const std::string& word) {
  std::string best;
  size_t best_distance = 3;  // at most two edits away
  for (const CLI::App* sub : app.get_subcommands({})) {
    const size_t d = edit_distance(word, sub->get_name());
    if (d < best_distance) best_distance = d, best = sub->get_name();
  }
  return best;
}

// Runs the command that was parsed.
int run_command(const CLI::App& app, const std::vector<std::pair<std::string, std::function<int()>>>& commands) {
  for (const auto& [name, run] : commands)
    if (app.got_subcommand(name)) return run();
  return taut::cli::kExitBadInput;
}

}  // namespace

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
  const auto run_relax = taut::cli::add_relax_command(app);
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
    // A first word that is no command: name the command it is closest to.
    const auto subs = app.get_subcommands({});
    const bool known = argc > 1 && std::any_of(subs.begin(), subs.end(), [&](const CLI::App* sub) {
                         return sub->get_name() == argv[1];
                       });
    if (argc > 1 && argv[1][0] != '-' && !known) {
      const std::string near = nearest_command(app, argv[1]);
      std::cerr << "taut: " << argv[1] << " is not a command"
                << (near.empty() ? "" : "; did you mean " + near + "?") << " (taut --help lists them)\n";
      return taut::cli::kExitBadInput;
    }
    app.exit(e);
    return taut::cli::kExitBadInput;
  }
  // The commands report what they can; whatever escapes them (a file that cannot be written, a
  // full disk) is one line and exit code 1, never an abort.
  try {
    return run_command(app, {{"measure", run_measure},
                             {"tighten", run_tighten},
                             {"relax", run_relax},
                             {"adsorb", run_adsorb},
                             {"inflate", run_inflate},
                             {"identify", run_identify},
                             {"make", run_make},
                             {"mesh", run_mesh},
                             {"plot", run_plot},
                             {"report", run_report},
                             {"atlas", run_atlas},
                             {"identify-table", run_identify_table}});
  } catch (const std::exception& e) {
    std::cerr << "taut: " << e.what() << "\n";
    return taut::cli::kExitRunFailed;
  }
}
