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
#include "taut/catalog/curve_spec.hpp"
#include "taut/io/curve_file.hpp"
#include "taut/io/figure_file.hpp"
#include "taut/io/struts_file.hpp"
#include "taut/report/plots.hpp"
#include "taut/thickness/thickness.hpp"

namespace taut::cli {
namespace {

struct PlotArgs {
  std::string kind, input, format, output, struts;
  bool force = false;
};

// The struts and kinks of a strut file (ridgerunner's, or a run's final.struts) in place of the
// measured ones.
thickness::ThicknessReport with_contacts_of(const io::StrutsFile& file, thickness::ThicknessReport r) {
  r.struts.clear();
  r.kinks.clear();
  for (const auto& s : file.struts) {
    thickness::CriticalPair p;
    p.comp_a = s.comp_a;
    p.edge_a = s.edge_a;
    p.s = s.s;
    p.comp_b = s.comp_b;
    p.edge_b = s.edge_b;
    p.t = s.t;
    p.distance = s.length;
    r.struts.push_back(p);
  }
  for (const auto& k : file.kinks) r.kinks.push_back({k.component, k.vertex, 1, k.minrad});
  return r;
}

int run_plot(const PlotArgs& a) {
  // The format from the extension: SVG as drawn, PDF and PNG rendered from it.
  io::FigureFormat format = io::FigureFormat::svg;
  try {
    format = io::figure_format_from_path(a.output);
  } catch (const std::invalid_argument& e) {
    std::cerr << "taut plot: -o " << e.what() << "\n";
    return kExitBadInput;
  }
  if (a.kind == "convergence" || a.kind == "rho" || a.kind == "f") {
    std::string svg;
    try {
      svg = a.kind == "convergence" ? report::convergence_plot(a.input)
                                    : report::along_curve_plot(a.input, a.kind == "f");
      io::write_file_atomically(a.output, io::render_figure(svg, format), a.force);
    } catch (const std::exception& e) {
      std::cerr << e.what() << "\n";
      return kExitBadInput;
    }
    fmt::print("wrote {}\n", a.output);
    return kExitOk;
  }
  const auto loaded = load_curve_or_report(a.input, a.format);
  if (!loaded) return kExitBadInput;
  auto r = thickness::measure_thickness(*loaded);
  if (!a.struts.empty()) {
    if (a.kind != "contacts") {
      std::cerr << "taut plot: --struts draws a contact map; it goes with 'contacts'\n";
      return kExitBadInput;
    }
    try {
      const io::StrutsFile file = io::read_struts_file(a.struts);
      io::check_struts_fit(file, *loaded, a.struts);
      r = with_contacts_of(file, std::move(r));
    } catch (const io::ParseError& e) {
      std::cerr << e.what() << "\n";
      return kExitBadInput;
    }
  }
  if (!(r.thickness > 0)) {
    std::cerr << a.input << ": the curve meets itself (thickness 0): nothing to plot\n";
    return kExitBadInput;
  }
  const std::string svg = a.kind == "contacts" ? report::contact_map_plot(a.input, *loaded, r)
                                               : report::curvature_plot(a.input, *loaded, r);
  try {
    io::write_file_atomically(a.output, io::render_figure(svg, format), a.force);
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
      "Plots (SVG, PDF or PNG by the -o extension): a curve's self-contact map (struts and kinks, as in the Atlas of tight knots) "
      "or curvature along the arc length; a run's convergence (RUNDIR/log.csv of tighten, adsorb, "
      "inflate); rho_G or f along an inflated knot (RUNDIR/f.csv)");
  cmd->add_option("kind", args->kind, "contacts, curvature, convergence, rho or f")
      ->required()
      ->check(CLI::IsMember({"contacts", "curvature", "convergence", "rho", "f"}));
  cmd->add_option("input", args->input,
                  "contacts, curvature: " + catalog::curve_spec_help() + "; the others: RUNDIR")
      ->required();
  cmd->add_option("-o,--output", args->output, "Figure file to write: .svg, .pdf (vector) or .png (300 dpi), by its extension")->required();
  cmd->add_option("--format", args->format, "Input format when the extension does not tell")
      ->check(CLI::IsMember({"vect", "tsv", "xyz", "txt", "csv", "json"}));
  cmd->add_option("--struts", args->struts,
                  "contacts: draw the struts and kinks of this .struts file (a run's final.struts, "
                  "ridgerunner's) instead of measuring them");
  cmd->add_flag("--force", args->force, "Replace an existing file");
  return [args] { return run_plot(*args); };
}

}  // namespace taut::cli
