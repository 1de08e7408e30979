// `taut plot contacts|curvature INPUT -o OUT.svg`: the self-contact map and the curvature
// (thickness / MinRad) along the curve; a run's convergence. Parsing and printing only: the plots
// are report::plots'.

#include <fmt/format.h>

#include <algorithm>
#include <filesystem>
#include <fstream>
#include <iostream>
#include <memory>
#include <sstream>

#include "commands.hpp"
#include "curve_input.hpp"
#include "taut/io/curve_file.hpp"
#include "taut/report/plots.hpp"
#include "taut/thickness/thickness.hpp"

namespace taut::cli {
namespace {

struct PlotArgs {
  std::string kind, input, format, output;
  bool force = false;
};

int run_plot(const PlotArgs& a) {
  // The plots are SVG: another extension would put SVG into a file named as something else.
  if (std::filesystem::path(a.output).extension() != ".svg") {
    std::cerr << "taut plot: -o " << a.output << ": the plots are SVG; expected a file name ending in .svg\n";
    return kExitBadInput;
  }
  if (a.kind == "convergence" || a.kind == "rho" || a.kind == "f") {
    std::string svg;
    try {
      svg = a.kind == "convergence" ? report::convergence_plot(a.input)
                                    : report::along_curve_plot(a.input, a.kind == "f");
      io::write_file_atomically(a.output, svg, a.force);
    } catch (const std::exception& e) {
      std::cerr << e.what() << "\n";
      return kExitBadInput;
    }
    fmt::print("wrote {}\n", a.output);
    return kExitOk;
  }
  const auto loaded = load_curve_or_report(a.input, a.format);
  if (!loaded) return kExitBadInput;
  const auto r = thickness::measure_thickness(*loaded);
  if (!(r.thickness > 0)) {
    std::cerr << a.input << ": the curve meets itself (thickness 0): nothing to plot\n";
    return kExitBadInput;
  }
  const std::string svg = a.kind == "contacts" ? report::contact_map_plot(a.input, *loaded, r)
                                               : report::curvature_plot(a.input, *loaded, r);
  try {
    io::write_file_atomically(a.output, svg, a.force);
  } catch (const std::exception& e) {
    std::cerr << "taut plot: " << e.what() << "\n";
    return kExitBadInput;
  }
  fmt::print("wrote {}\n", a.output);
  return kExitOk;
}

}  // namespace

std::function<int()> add_plot_command(CLI::App& app) {
  auto args = std::make_shared<PlotArgs>();
  CLI::App* cmd = app.add_subcommand(
      "plot",
      "SVG plots: a curve's self-contact map (struts and kinks, as in the Atlas of tight knots) "
      "or curvature along the arc length; a run's convergence (RUNDIR/log.csv of tighten, adsorb, "
      "inflate); rho_G or f along an inflated knot (RUNDIR/f.csv)");
  cmd->add_option("kind", args->kind, "contacts, curvature, convergence, rho or f")
      ->required()
      ->check(CLI::IsMember({"contacts", "curvature", "convergence", "rho", "f"}));
  cmd->add_option("input", args->input,
                  "Curve file or builtin:NAME (contacts, curvature); RUNDIR (the others)")
      ->required();
  cmd->add_option("-o,--output", args->output, "SVG file to write")->required();
  cmd->add_option("--format", args->format, "Input format when the extension does not tell")
      ->check(CLI::IsMember({"vect", "tsv", "xyz", "txt", "csv", "json"}));
  cmd->add_flag("--force", args->force, "Replace an existing file");
  return [args] { return run_plot(*args); };
}

}  // namespace taut::cli
