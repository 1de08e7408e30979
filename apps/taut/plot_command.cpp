// `taut plot contacts|curvature INPUT -o OUT.svg`: the self-contact map and the curvature
// (thickness / MinRad) along the curve. Parsing and printing only: the plots are io::svg_plot's,
// the data thickness's.

#include <fmt/format.h>

#include <iostream>
#include <memory>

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

int run_plot(const PlotArgs& a) {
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
      "plot", "SVG plots of a curve: its self-contact map (struts and kinks, as in the Atlas of "
              "tight knots) or its curvature along the arc length");
  cmd->add_option("kind", args->kind, "contacts or curvature")
      ->required()
      ->check(CLI::IsMember({"contacts", "curvature"}));
  cmd->add_option("input", args->input, "Curve file or builtin:NAME")->required();
  cmd->add_option("-o,--output", args->output, "SVG file to write")->required();
  cmd->add_option("--format", args->format, "Input format when the extension does not tell")
      ->check(CLI::IsMember({"vect", "tsv", "xyz", "txt", "json"}));
  cmd->add_flag("--force", args->force, "Replace an existing file");
  return [args] { return run_plot(*args); };
}

}  // namespace taut::cli
