// `taut measure FILE`: thickness, ropelength, struts and kinks of a polygon; writes no files.

#include <fmt/format.h>

#include <cmath>
#include <iostream>
#include <memory>
#include <nlohmann/json.hpp>
#include <optional>
#include <vector>

#include "commands.hpp"
#include "curve_input.hpp"
#include "taut/catalog/curve_spec.hpp"
#include "taut/io/curve_file.hpp"
#include "taut/io/parse_error.hpp"
#include "taut/report/figures_json.hpp"
#include "taut/thickness/smooth_bound.hpp"
#include "taut/thickness/thickness.hpp"

namespace taut::cli {
namespace {

struct MeasureArgs {
  std::vector<std::string> inputs;
  std::string format;
  bool json = false;
  bool smooth = false;
  bool list = false;
  thickness::ThicknessOptions thickness;
  thickness::SmoothBoundOptions smooth_options;
};

void print_table(const std::string& name, const geom::Link& link,
                 const thickness::ThicknessReport& r,
                 const std::optional<thickness::SmoothBoundReport>& s) {
  auto row = [](const std::string& key, const std::string& value) {
    fmt::print("{:<22}{}\n", key, value);
  };
  row("curve", name);
  row("components", fmt::format("{}", link.component_count()));
  row("vertices", fmt::format("{}", link.vertex_count()));
  row("length", fmt::format("{:.10g}", r.length));
  row("edge length", fmt::format("{:.6g} .. {:.6g}", r.shortest_edge, r.longest_edge));
  row("thickness (Thi_p)", fmt::format("{:.10g}", r.thickness));
  row("ropelength (Rop_p)", fmt::format("{:.10g}", r.ropelength));
  row("min MinRad", fmt::format("{:.10g}  (component {}, vertex {})", r.minrad_min,
                                r.minrad_component, r.minrad_vertex));
  row("shortest chord / 2", fmt::format("{:.10g}", r.strut_min_half));
  row("CThi(tau, l)",
      fmt::format("{:.10g}  (tau {}, VB gap {} edges)", r.constraint_thickness, r.tau, r.vb_gap));
  row("struts", fmt::format("{}", r.struts.size()));
  row("kinks", fmt::format("{}", r.kinks.size()));
  row("min rho_G", fmt::format("{:.10g}", r.rho_g_min));
  if (s) {
    row("smooth thickness >=", fmt::format("{:.10g}", s->thickness));
    row("smooth ropelength <=",
        fmt::format("{:.10g}{}", s->ropelength, s->converged ? "" : "  (box budget reached)"));
  }
}

struct Measured {
  geom::Link link;
  thickness::ThicknessReport report;
  std::optional<thickness::SmoothBoundReport> smooth;
};

std::optional<Measured> measure_one(const MeasureArgs& a, const std::string& input) {
  auto loaded = load_curve_or_report(input, a.format);
  if (!loaded) return std::nullopt;
  Measured m{std::move(*loaded), {}, {}};
  thickness::ThicknessOptions options = a.thickness;
  options.rho_g_per_vertex = a.list;
  m.report = thickness::measure_thickness(m.link, options);
  if (a.smooth && !m.report.self_intersection)
    m.smooth = thickness::smooth_ropelength_bound(m.link, a.smooth_options);
  return m;
}

// "FILE: component A edge I meets component B edge J near (x, y, z)": on stderr; true if it does.
bool report_intersection(const std::string& input, const thickness::ThicknessReport& r) {
  if (!r.self_intersection) return false;
  const auto& x = *r.self_intersection;
  std::cerr << fmt::format(
      "{}: component {} edge {} meets component {} edge {} near ({:.6g}, {:.6g}, {:.6g}): the "
      "curve intersects itself (thickness 0)\n",
      input, x.comp_a, x.edge_a, x.comp_b, x.edge_b, x.point.x(), x.point.y(), x.point.z());
  return true;
}

nlohmann::json json_of(const MeasureArgs& a, const Measured& m) {
  nlohmann::json j = report::measure_json(m.link, m.report, m.smooth);
  if (a.list) report::add_contact_lists(m.report, j);
  return j;
}

int run_one(const MeasureArgs& a, const std::string& input) {
  const auto m = measure_one(a, input);
  if (!m) return kExitBadInput;
  if (a.json)
    std::cout << json_of(a, *m).dump(2) << "\n";
  else
    print_table(input, m->link, m->report, m->smooth);
  return report_intersection(input, m->report) ? kExitBadInput : kExitOk;
}

// Several inputs: a table with one row each, or JSON lines (each object names its input). A bad
// input is reported and skipped; the exit code says some were.
int run_many(const MeasureArgs& a) {
  bool failed = false;
  if (!a.json)
    fmt::print("{:<28} {:>5} {:>8} {:>14} {:>12} {:>14} {:>6} {:>6}{}\n", "curve", "comps", "vertices", "length",
               "thickness", "Rop_p", "struts", "kinks", a.smooth ? fmt::format(" {:>14}", "smooth Rop <=") : "");
  for (const auto& input : a.inputs) {
    const auto m = measure_one(a, input);
    if (!m) {
      failed = true;
      continue;
    }
    if (a.json) {
      nlohmann::json j = json_of(a, *m);
      j["input"] = input;
      std::cout << j.dump() << "\n";
    } else {
      const auto& r = m->report;
      fmt::print("{:<28} {:>5} {:>8} {:>14.10g} {:>12.10g} {:>14.10g} {:>6} {:>6}{}\n", input,
                 m->link.component_count(), m->link.vertex_count(), r.length, r.thickness, r.ropelength,
                 r.struts.size(), r.kinks.size(), m->smooth ? fmt::format(" {:>14.10g}", m->smooth->ropelength) : "");
    }
    failed |= report_intersection(input, m->report);
  }
  return failed ? kExitBadInput : kExitOk;
}

int run(const MeasureArgs& a) {
  if (!options_valid_or_report("measure", a.thickness, a.smooth_options)) return kExitBadInput;
  return a.inputs.size() == 1 ? run_one(a, a.inputs.front()) : run_many(a);
}

}  // namespace

std::function<int()> add_measure_command(CLI::App& app) {
  auto args = std::make_shared<MeasureArgs>();
  CLI::App* cmd = app.add_subcommand(
      "measure",
      "Thickness, ropelength, struts and kinks of a polygonal knot or link. Writes no files.");
  cmd->add_option("inputs", args->inputs,
                  catalog::curve_spec_help() + "; several: one row each (--json: one JSON object per line)")
      ->required();
  cmd->add_option("--format", args->format, "Input format when the extension does not tell")
      ->check(CLI::IsMember({"vect", "tsv", "xyz", "txt", "csv", "json"}));
  cmd->add_flag("--json", args->json, "Print a JSON object instead of a table");
  cmd->add_flag("--list", args->list,
                "With --json: also the strut and kink sets (strut_list, kink_list) and rho_G at "
                "every vertex (rho_g)");
  cmd->add_flag("--smooth", args->smooth,
                "Also bound the smooth ropelength from above (MinRad arcs spliced into corners)");
  cmd->add_option("--tau", args->thickness.tau, "Stiffness tau >= 1 of CThi(tau, l)")
      ->capture_default_str();
  cmd->add_option("--ell", args->thickness.ell,
                  "Edge length l of the VB set (default 0: from the largest turning angle)")
      ->capture_default_str();
  cmd->add_option("--strut-tol", args->thickness.tolerance,
                  "Relative tolerance of the strut and kink sets")
      ->capture_default_str();
  cmd->add_option("--smooth-accuracy", args->smooth_options.accuracy,
                  "Relative accuracy of the smooth bound's chord search")
      ->capture_default_str();
  return [args] { return run(*args); };
}

}  // namespace taut::cli
