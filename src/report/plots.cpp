#include "taut/report/plots.hpp"

#include <fmt/format.h>

#include <algorithm>
#include <cmath>
#include <filesystem>
#include <fstream>
#include <limits>
#include <sstream>
#include <stdexcept>

#include "taut/io/svg_plot.hpp"
#include "taut/thickness/minrad.hpp"
#include "taut/thickness/rho_g.hpp"

namespace taut::report {
namespace {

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
  double at_vertex(int comp, int vertex) const {
    const auto& starts = edge_start[comp];
    return offset[comp] +
           (vertex < static_cast<int>(starts.size()) ? starts[vertex] : starts.back());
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
    if (starts.empty()) starts.push_back(0);
    a.edge_start.push_back(std::move(starts));
    a.total += sum;
  }
  return a;
}

std::string log_path(const std::string& rundir) {
  return (std::filesystem::path(rundir) / "log.csv").string();
}

io::LinePlot make_plot(std::string title, std::string x_label, std::string y_label,
                       std::vector<double> x, std::vector<double> y) {
  io::LinePlot p;
  p.title = std::move(title);
  p.x_label = std::move(x_label);
  p.y_label = std::move(y_label);
  p.x = std::move(x);
  p.y = std::move(y);
  return p;
}

std::vector<double> iteration_numbers(size_t count) {
  std::vector<double> x(count);
  for (size_t i = 0; i < count; ++i) x[i] = static_cast<double>(i + 1);
  return x;
}

}  // namespace

io::ContactMap contact_map_of(const geom::Link& link, const thickness::ThicknessReport& r) {
  const ArcLengths a = arc_lengths(link);
  io::ContactMap map;
  for (int k = 0; k < link.component_count(); ++k) {
    const double end = k + 1 < link.component_count() ? a.offset[k + 1] : a.total;
    map.components.emplace_back(a.offset[k] / a.total, end / a.total);
  }
  for (const auto& s : r.struts)
    map.struts.push_back({a.at(s.comp_a, s.edge_a, s.s, link) / a.total,
                          a.at(s.comp_b, s.edge_b, s.t, link) / a.total});
  for (const auto& k : r.kinks) map.kinks.push_back(a.at_vertex(k.component, k.vertex) / a.total);
  return map;
}

std::string contact_map_plot(const std::string& name, const geom::Link& link,
                             const thickness::ThicknessReport& r) {
  io::ContactMap map = contact_map_of(link, r);
  map.title = fmt::format("{}: {} struts, {} kinks", name, r.struts.size(), r.kinks.size());
  return io::contact_map_svg(map);
}

std::string curvature_plot(const std::string& name, const geom::Link& link,
                           const thickness::ThicknessReport& r) {
  const ArcLengths a = arc_lengths(link);
  const auto minrads = thickness::vertex_minrads(link);
  io::LinePlot p;
  p.title = fmt::format("{}: curvature along the curve, {} kinked regions", name,
                        kinked_regions(link, r));
  p.x_label = "arc length / thickness";
  p.y_label = "thickness / MinRad";
  for (int k = 0; k < link.component_count(); ++k) {
    for (int i = 0; i < link.components[k].vertex_count(); ++i) {
      p.x.push_back(a.at_vertex(k, i) / r.thickness);
      p.y.push_back(r.thickness / minrads[k][i].value());
    }
    p.x.push_back(p.x.back());
    p.y.push_back(std::numeric_limits<double>::quiet_NaN());  // break between components
  }
  for (const auto& kink : r.kinks) {
    const double x = a.at_vertex(kink.component, kink.vertex) / r.thickness;
    p.highlights.emplace_back(x - 0.5, x + 0.5);
  }
  return io::line_plot_svg(p);
}

int kinked_regions(const geom::Link& link, const thickness::ThicknessReport& r) {
  int regions = 0;
  for (int k = 0; k < link.component_count(); ++k) {
    const int n = link.components[k].vertex_count();
    std::vector<char> kinked(static_cast<size_t>(n), 0);
    for (const auto& kink : r.kinks)
      if (kink.component == k) kinked[static_cast<size_t>(kink.vertex)] = 1;
    const bool closed = link.components[k].closed;
    for (int i = 0; i < n; ++i) {
      const bool previous = i > 0 ? kinked[i - 1] : (closed && kinked[n - 1]);
      if (kinked[i] && !previous) ++regions;
    }
    if (closed && n > 0 && std::all_of(kinked.begin(), kinked.end(), [](char c) { return c; }))
      ++regions;
  }
  return regions;
}

RunKind run_kind(const std::string& rundir) {
  const std::string log = log_path(rundir);
  std::ifstream in(log);
  if (!in)
    throw std::invalid_argument(log + ": cannot be read (is " + rundir +
                                " a run directory of taut?)");
  std::string header;
  std::getline(in, header);
  if (header.rfind("step,", 0) == 0) return RunKind::tighten;
  if (header.rfind("stage,", 0) == 0) return RunKind::adsorb;
  if (header.rfind("outer_iteration,", 0) == 0) return RunKind::inflate;
  throw std::invalid_argument(log + ":1: expected the log.csv of taut tighten, adsorb or inflate");
}

const char* run_kind_name(RunKind kind) {
  switch (kind) {
    case RunKind::tighten:
      return "tighten";
    case RunKind::adsorb:
      return "adsorb";
    case RunKind::inflate:
      return "inflate";
  }
  return "?";
}

std::vector<std::vector<double>> read_csv_columns(const std::string& path,
                                                  const std::vector<std::string>& names) {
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
  std::vector<size_t> index;
  for (const std::string& n : names) {
    const auto it = std::find(header.begin(), header.end(), n);
    if (it == header.end())
      throw std::invalid_argument(fmt::format("{}:1: expected a column '{}'", path, n));
    index.push_back(static_cast<size_t>(it - header.begin()));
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
        v = std::stod(cells.at(index[k]));
      } catch (const std::exception&) {
        throw std::invalid_argument(
            fmt::format("{}:{}: expected a number in column '{}'", path, number, names[k]));
      }
      columns[k].push_back(v);
    }
  }
  return columns;
}

std::string convergence_plot(const std::string& rundir) { return run_plots(rundir).front(); }

std::vector<std::string> run_plots(const std::string& rundir) {
  const std::string log = log_path(rundir);
  std::vector<io::LinePlot> plots;
  switch (run_kind(rundir)) {
    case RunKind::tighten: {
      const auto c = read_csv_columns(log, {"step", "ropelength", "residual", "cpu_s"});
      plots.push_back(
          make_plot(fmt::format("{}: ropelength per step", rundir), "step", "Rop_p", c[0], c[1]));
      plots.back().from_zero = false;
      plots.push_back(
          make_plot(fmt::format("{}: residual per step", rundir), "step", "residual", c[0], c[2]));
      plots.back().log_y = true;
      plots.push_back(make_plot(fmt::format("{}: ropelength against CPU time", rundir),
                                "CPU seconds", "Rop_p", c[3], c[1]));
      plots.back().from_zero = false;
      plots.push_back(make_plot(fmt::format("{}: residual against CPU time", rundir), "CPU seconds",
                                "residual", c[3], c[2]));
      plots.back().log_y = true;
      break;
    }
    case RunKind::adsorb: {
      const auto c = read_csv_columns(log, {"stage", "bending", "proximity", "B_inf", "C_inf"});
      const std::vector<double> x = iteration_numbers(c[0].size());
      io::LinePlot energy =
          make_plot(fmt::format("{}: energies per iteration (step 2 shaded)", rundir), "iteration",
                    "energy", x, c[1]);
      energy.y_name = "bending J_b";
      energy.more = {{"proximity J_p", c[2]}};
      const auto first2 = std::find(c[0].begin(), c[0].end(), 2.0);
      if (first2 != c[0].end())
        energy.highlights.emplace_back(static_cast<double>(first2 - c[0].begin() + 1),
                                       static_cast<double>(x.size()));
      io::LinePlot constraints =
          make_plot(fmt::format("{}: constraint violations per iteration", rundir), "iteration",
                    "max norm", x, c[3]);
      constraints.highlights = energy.highlights;
      constraints.y_name = "||B||";
      constraints.more = {{"||C||", c[4]}};
      constraints.log_y = true;
      plots = {energy, constraints};
      break;
    }
    case RunKind::inflate: {
      const auto c =
          read_csv_columns(log, {"outer_iteration", "ropelength", "rho_g_min", "rho_g_spread"});
      plots.push_back(
          make_plot(fmt::format("{}: rope-length |S| / min rho_G per outer iteration", rundir),
                    "outer iteration", "rope-length", c[0], c[1]));
      plots.back().from_zero = false;
      io::LinePlot rho =
          make_plot(fmt::format("{}: min rho_G and its spread per outer iteration", rundir),
                    "outer iteration", "rho_G", c[0], c[2]);
      rho.y_name = "min rho_G";
      rho.more = {{"max - min rho_G", c[3]}};
      plots.push_back(rho);
      break;
    }
  }
  if (plots.front().x.empty()) throw std::invalid_argument(log + ": no iterations logged");
  std::vector<std::string> svgs;
  for (const auto& p : plots) svgs.push_back(io::line_plot_svg(p));
  return svgs;
}

std::string rho_along_polygon_plot(const std::string& name, const geom::Link& link) {
  const ArcLengths a = arc_lengths(link);
  const auto rho = thickness::global_radius_of_curvature(link);
  io::LinePlot p = make_plot("", "arc length", "rho_G", {}, {});
  double smallest = std::numeric_limits<double>::infinity();
  for (int k = 0; k < link.component_count(); ++k) {
    for (int i = 0; i < link.components[k].vertex_count(); ++i) {
      p.x.push_back(a.at_vertex(k, i));
      p.y.push_back(rho[k][i]);
      if (std::isfinite(rho[k][i])) smallest = std::min(smallest, rho[k][i]);
    }
    p.x.push_back(p.x.back());
    p.y.push_back(std::numeric_limits<double>::quiet_NaN());
  }
  p.title = fmt::format("{}: rho_G along the curve (min {:.4g})", name, smallest);
  return io::line_plot_svg(p);
}

std::string along_curve_plot(const std::string& rundir, bool weight) {
  const std::string path = (std::filesystem::path(rundir) / "f.csv").string();
  const auto c = read_csv_columns(path, {"arclength", weight ? "f" : "rho_g"});
  io::LinePlot p = make_plot(
      fmt::format("{}: {} along the curve", rundir, weight ? "the penalty weight f" : "rho_G"),
      "arc length", weight ? "f" : "rho_G", c[0], c[1]);
  return io::line_plot_svg(p);
}

}  // namespace taut::report
