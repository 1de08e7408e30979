// `taut plot contacts|curvature INPUT -o OUT.svg`: the self-contact map and the curvature
// (thickness / MinRad) along the curve. Parsing and printing only: the plots are io::svg_plot's,
// the data thickness's.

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
#include "taut/io/svg_plot.hpp"
#include "taut/thickness/minrad.hpp"
#include "taut/thickness/thickness.hpp"

namespace taut::cli {
namespace {

struct PlotArgs {
  std::string kind, input, format, output;
  bool force = false;
};

// Arc length at the start of each edge, per component, and each component's offset.
struct ArcLengths {
  std::vector<std::vector<double>> edge_start;
  std::vector<double> offset;
  double total = 0;
  double at(int comp, int edge, double s, const geom::Link& link) const {
    const auto& c = link.components[comp];
    const double len = (c.vertex(c.edge_end(edge)) - c.vertex(edge)).norm();
    return offset[comp] + edge_start[comp][edge] + s * len;
  }
};

ArcLengths arc_lengths(const geom::Link& link) {
  ArcLengths a;
  for (const auto& c : link.components) {
    a.offset.push_back(a.total);
    std::vector<double> starts;
    double sum = 0;
    for (int e = 0; e < c.edge_count(); ++e) {
      starts.push_back(sum);
      sum += (c.vertex(c.edge_end(e)) - c.vertex(e)).norm();
    }
    a.edge_start.push_back(std::move(starts));
    a.total += sum;
  }
  return a;
}

std::string contacts(const std::string& name, const geom::Link& link, const thickness::ThicknessReport& r) {
  const ArcLengths a = arc_lengths(link);
  io::ContactMap map;
  map.title = fmt::format("{}: {} struts, {} kinks", name, r.struts.size(), r.kinks.size());
  for (int k = 0; k < link.component_count(); ++k) {
    const double end = k + 1 < link.component_count() ? a.offset[k + 1] : a.total;
    map.components.emplace_back(a.offset[k] / a.total, end / a.total);
  }
  for (const auto& s : r.struts)
    map.struts.push_back({a.at(s.comp_a, s.edge_a, s.s, link) / a.total, a.at(s.comp_b, s.edge_b, s.t, link) / a.total});
  for (const auto& k : r.kinks) map.kinks.push_back(a.at(k.component, k.vertex, 0, link) / a.total);
  return io::contact_map_svg(map);
}

std::string curvature(const std::string& name, const geom::Link& link, const thickness::ThicknessReport& r) {
  const ArcLengths a = arc_lengths(link);
  const auto minrads = thickness::vertex_minrads(link);
  io::LinePlot p;
  p.title = fmt::format("{}: curvature (thickness / MinRad) along the curve", name);
  p.x_label = "arc length / thickness";
  p.y_label = "thickness / MinRad";
  for (int k = 0; k < link.component_count(); ++k) {
    for (int i = 0; i < link.components[k].vertex_count(); ++i) {
      const double x = (a.offset[k] + (i < static_cast<int>(a.edge_start[k].size()) ? a.edge_start[k][i]
                                                                                    : a.edge_start[k].back())) /
                       r.thickness;
      p.x.push_back(x);
      p.y.push_back(r.thickness / minrads[k][i].value());
    }
    p.x.push_back(p.x.back());
    p.y.push_back(std::numeric_limits<double>::quiet_NaN());  // break between components
  }
  for (const auto& kink : r.kinks) {
    const double x = a.at(kink.component, kink.vertex, 0, link) / r.thickness;
    p.highlights.emplace_back(x - 0.5, x + 0.5);
  }
  return io::line_plot_svg(p);
}

// A CSV file written by taut (header line, numbers): the named columns, or a FILE:LINE error.
std::vector<std::vector<double>> read_columns(const std::string& path, const std::vector<std::string>& names) {
  std::ifstream in(path);
  if (!in) throw std::invalid_argument(path + ": cannot be read");
  std::string line;
  std::getline(in, line);
  std::vector<std::string> header;
  {
    std::stringstream ss(line);
    std::string cell;
    while (std::getline(ss, cell, ',')) header.push_back(cell);
  }
  std::vector<int> index;
  for (const std::string& n : names) {
    const auto it = std::find(header.begin(), header.end(), n);
    if (it == header.end()) throw std::invalid_argument(fmt::format("{}:1: expected a column '{}'", path, n));
    index.push_back(static_cast<int>(it - header.begin()));
  }
  std::vector<std::vector<double>> columns(names.size());
  for (int number = 2; std::getline(in, line); ++number) {
    if (line.empty()) continue;
    std::vector<std::string> cells;
    std::stringstream ss(line);
    std::string cell;
    while (std::getline(ss, cell, ',')) cells.push_back(cell);
    for (size_t k = 0; k < index.size(); ++k) {
      double v = 0;
      try {
        size_t used = 0;
        v = std::stod(cells.at(index[k]), &used);
      } catch (const std::exception&) {
        throw std::invalid_argument(fmt::format("{}:{}: expected a number in column '{}'", path, number, names[k]));
      }
      columns[k].push_back(v);
    }
  }
  return columns;
}

// The convergence of a run from its log.csv: Rop_p per step (tighten), the bending energy per
// iteration (adsorb, both steps in sequence), rope-length per outer iteration (inflate).
std::string convergence(const std::string& rundir) {
  const std::string log = (std::filesystem::path(rundir) / "log.csv").string();
  std::ifstream probe(log);
  std::string header;
  std::getline(probe, header);
  io::LinePlot p;
  if (header.rfind("step,", 0) == 0) {
    const auto c = read_columns(log, {"step", "ropelength"});
    p = {fmt::format("{}: ropelength per step", rundir), "step", "Rop_p", c[0], c[1], {}};
  } else if (header.rfind("stage,", 0) == 0) {
    const auto c = read_columns(log, {"stage", "bending"});
    p = {fmt::format("{}: bending energy per iteration (step 1, then step 2 shaded)", rundir), "iteration",
         "bending energy J_b", {}, c[1], {}};
    double first_step2 = -1;
    for (size_t i = 0; i < c[0].size(); ++i) {
      p.x.push_back(static_cast<double>(i + 1));
      if (c[0][i] == 2 && first_step2 < 0) first_step2 = static_cast<double>(i + 1);
    }
    if (first_step2 > 0) p.highlights.emplace_back(first_step2, static_cast<double>(c[0].size()));
  } else if (header.rfind("outer_iteration,", 0) == 0) {
    const auto c = read_columns(log, {"outer_iteration", "ropelength"});
    p = {fmt::format("{}: rope-length |S| / min rho_G per outer iteration", rundir), "outer iteration",
         "rope-length", c[0], c[1], {}};
  } else {
    throw std::invalid_argument(log + ":1: expected the log.csv of taut tighten, adsorb or inflate");
  }
  if (p.x.empty()) throw std::invalid_argument(log + ": no iterations logged");
  return io::line_plot_svg(p);
}

// ρ_G along the curve from an inflation's f.csv (Walker Fig. 14), and f.
std::string rho_along(const std::string& rundir, bool weight) {
  const std::string path = (std::filesystem::path(rundir) / "f.csv").string();
  const auto c = read_columns(path, {"arclength", weight ? "f" : "rho_g"});
  io::LinePlot p{fmt::format("{}: {} along the curve", rundir, weight ? "the penalty weight f" : "rho_G"),
                 "arc length", weight ? "f" : "rho_G", c[0], c[1], {}};
  return io::line_plot_svg(p);
}

int run_plot(const PlotArgs& a) {
  if (a.kind == "convergence" || a.kind == "rho" || a.kind == "f") {
    std::string svg;
    try {
      svg = a.kind == "convergence" ? convergence(a.input) : rho_along(a.input, a.kind == "f");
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
  const std::string svg = a.kind == "contacts" ? contacts(a.input, *loaded, r) : curvature(a.input, *loaded, r);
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
      "plot", "SVG plots: a curve's self-contact map (struts and kinks, as in the Atlas of tight knots) "
              "or curvature along the arc length; a run's convergence (RUNDIR/log.csv of tighten, adsorb, "
              "inflate); rho_G or f along an inflated knot (RUNDIR/f.csv)");
  cmd->add_option("kind", args->kind, "contacts, curvature, convergence, rho or f")
      ->required()
      ->check(CLI::IsMember({"contacts", "curvature", "convergence", "rho", "f"}));
  cmd->add_option("input", args->input, "Curve file or builtin:NAME (contacts, curvature); RUNDIR (the others)")->required();
  cmd->add_option("-o,--output", args->output, "SVG file to write")->required();
  cmd->add_option("--format", args->format, "Input format when the extension does not tell")
      ->check(CLI::IsMember({"vect", "tsv", "xyz", "txt", "json"}));
  cmd->add_flag("--force", args->force, "Replace an existing file");
  return [args] { return run_plot(*args); };
}

}  // namespace taut::cli
