// `taut relax INPUT -o OUT`: the curve moved down the tangent-point energy (relax/flow.hpp), its
// type checked at start and end. Parsing and printing only.

#include <fmt/format.h>

#include <iostream>
#include <memory>

#include "commands.hpp"
#include "curve_input.hpp"
#include "taut/catalog/curve_spec.hpp"
#include "taut/io/curve_file.hpp"
#include "taut/relax/relax.hpp"
#include "taut/topology/identify.hpp"

namespace taut::cli {
namespace {

struct RelaxArgs {
  std::string input, output, format, metric = "sobolev";
  bool total_length = false, force = false;
  relax::RelaxOptions options;
};

int run_relax(RelaxArgs& a) {
  a.options.flow.metric = a.metric == "l2" ? relax::Metric::l2 : relax::Metric::sobolev;
  a.options.flow.edge_lengths = !a.total_length;
  if (!options_valid_or_report("relax", a.options)) return kExitBadInput;
  auto loaded = load_curve_or_report(a.input, a.format);
  if (!loaded) return kExitBadInput;
  geom::Link link = std::move(*loaded);
  topology::Identification before;
  relax::RelaxSummary s;
  try {
    before = topology::identify(link);
    s = relax::relax_curve(link, a.options);
  } catch (const std::invalid_argument& e) {
    std::cerr << a.input << ": " << e.what() << "\n";
    return kExitBadInput;
  }
  const topology::Identification after = topology::identify(link);
  const bool kept = topology::same_type(before, after);
  try {
    const auto format = a.format.empty() ? io::format_from_path(a.output) : io::parse_format(a.format);
    io::write_curve_file(a.output, link, format, a.force);
  } catch (const std::exception& e) {
    std::cerr << "taut relax: " << e.what() << "\n";
    return kExitBadInput;
  }
  fmt::print("{}: tangent-point energy {:.6g} -> {:.6g} in {} {} steps ({}{}), Rop_p {:.4f} -> {:.4f}, {} -> {} vertices\n",
             a.input, s.energy_initial, s.energy, s.steps, a.metric, relax::termination_name(s.flow.termination),
             (s.flow.termination == relax::FlowTermination::converged ? "" : fmt::format(" at criticality {:.2g}", s.flow.criticality)) +
                 (s.gap_phase.steps > 0 ? fmt::format("; {} of them opening close strands first", s.gap_phase.steps) : ""),
             s.ropelength_initial, s.ropelength, s.vertices_initial, s.vertices);
  fmt::print("type {} -> {} ({})\nwrote {}\n", topology::describe(before), topology::describe(after),
             kept ? "invariants preserved" : "INVARIANTS CHANGED", a.output);
  return kept ? kExitOk : kExitRunFailed;
}

}  // namespace

std::function<int()> add_relax_command(CLI::App& app) {
  auto args = std::make_shared<RelaxArgs>();
  CLI::App* cmd = app.add_subcommand(
      "relax",
      "Round a start curve: descend the tangent-point energy along its fractional Sobolev gradient (Yu, "
      "Schumacher, Crane 2021) with the edge lengths held, every step certified an isotopy (docs/relax.md)");
  cmd->add_option("input", args->input, catalog::curve_spec_help())->required();
  cmd->add_option("-o,--output", args->output, "Curve file to write (.vect, .tsv, .json)")->required();
  cmd->add_option("--format", args->format, "Format of the input and output when the extension does not tell")
      ->check(CLI::IsMember({"vect", "tsv", "xyz", "txt", "csv", "json"}));
  cmd->add_option("--steps", args->options.flow.max_steps, "Largest number of steps (after the close strands are opened)")
      ->capture_default_str();
  cmd->add_option("--vertices", args->options.vertices,
                  "Vertices of the relaxed curve, over all components (default: the input's; the flow opens close "
                  "strands at the input's resolution first)")
      ->check(CLI::Range(3, 100000));
  cmd->add_option("--metric", args->metric, "sobolev (the fractional Sobolev gradient) or l2 (the plain gradient)")
      ->check(CLI::IsMember({"sobolev", "l2"}))
      ->capture_default_str();
  cmd->add_flag("--total-length", args->total_length, "Hold only the total length, not every edge's");
  cmd->add_option("--tolerance", args->options.flow.tolerance, "Stop when a step lowers the energy by less than this fraction")
      ->capture_default_str();
  cmd->add_option("--alpha", args->options.flow.energy.alpha, "The tangent-point energy's exponent of |T x (x - y)|")
      ->capture_default_str();
  cmd->add_option("--beta", args->options.flow.energy.beta, "The tangent-point energy's exponent of |x - y| (beta > alpha + 1)")
      ->capture_default_str();
  cmd->add_flag("--force", args->force, "Replace an existing file");
  return [args] { return run_relax(*args); };
}

}  // namespace taut::cli
