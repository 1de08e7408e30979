#include "taut/report/report.hpp"

#include <fmt/format.h>

#include <cmath>
#include <filesystem>
#include <fstream>
#include <functional>
#include <limits>
#include <optional>
#include <nlohmann/json.hpp>
#include <stdexcept>

#include "curve_json.hpp"
#include "html_text.hpp"
#include "taut/io/curve_file.hpp"
#include "taut/report/frames.hpp"
#include "taut/surface/triangulate.hpp"
#include "taut/thickness/minrad.hpp"
#include "taut/thickness/smooth_bound.hpp"

namespace taut::report {

extern const char* const kViewerScript;  // viewer/src/viewer.js with three.js (build time)

namespace {

namespace fs = std::filesystem;
using geom::Vec3;
using nlohmann::json;

json summary_of(const fs::path& dir) {
  const fs::path path = dir / "summary.json";
  std::ifstream in(path);
  if (!in)
    throw std::invalid_argument(path.string() + ": cannot be read (the run wrote no summary)");
  try {
    return json::parse(in);
  } catch (const json::exception& e) {  // syntax, or a number beyond double's range
    throw std::invalid_argument(fmt::format("{}: expected JSON ({})", path.string(), e.what()));
  }
}

std::string scalar_text(const json& v) {
  if (v.is_string()) return v.get<std::string>();
  if (v.is_number_float()) return fmt::format("{:.10g}", v.get<double>());
  return v.dump();
}

// The summary as a table: scalars as rows, objects as dotted rows, arrays of objects as tables.
std::string summary_table(const json& summary) {
  std::string rows, tables;
  std::function<void(const std::string&, const json&)> add = [&](const std::string& key,
                                                                 const json& v) {
    if (v.is_object()) {
      for (const auto& [k, w] : v.items()) add(key + "." + k, w);
    } else if (v.is_array() && !v.empty() && v.front().is_object()) {
      std::vector<std::string> columns;
      for (const auto& [k, w] : v.front().items()) columns.push_back(k);
      tables += fmt::format("<h3>{}</h3>\n<table class=\"rows\"><tr>", detail::escape_html(key));
      for (const auto& c : columns) tables += "<th>" + detail::escape_html(c) + "</th>";
      tables += "</tr>\n";
      for (const auto& row : v) {
        tables += "<tr>";
        for (const auto& c : columns)
          tables += "<td>" + detail::escape_html(row.contains(c) ? scalar_text(row[c]) : "") + "</td>";
        tables += "</tr>\n";
      }
      tables += "</table>\n";
    } else {
      const std::string text = v.is_array() ? v.dump() : scalar_text(v);
      const bool code = key == "options" || text.size() > 60;
      rows += fmt::format("<tr><th>{}</th><td>{}{}{}</td></tr>\n", detail::escape_html(key),
                          code ? "<code>" : "", detail::escape_html(text), code ? "</code>" : "");
    }
  };
  for (const auto& [k, v] : summary.items()) add(k, v);
  return "<table class=\"summary\">\n" + rows + "</table>\n" + tables;
}

// What the run found, at the top of the page: the figures of summary.json a reader looks for
// first (those the run has), each as <dd data-field="KEY"> so that tests can compare them.
std::string headline_html(const json& summary, RunKind kind, const std::optional<double>& smooth_ropelength) {
  struct Item {
    const char* key;
    const char* label;
  };
  static const std::vector<Item> tighten = {{"ropelength", "Rop_p"},     {"residual", "residual"},
                                            {"termination", "end"},      {"vertices", "vertices"},
                                            {"steps", "steps"},          {"cpu_seconds", "CPU s"}};
  static const std::vector<Item> adsorb = {{"termination", "end"},         {"bending_energy", "bending energy"},
                                           {"B_inf", "|B|∞"},              {"C_inf", "|C|∞"},
                                           {"min_self_distance", "closest approach"}, {"wall_seconds", "wall s"}};
  static const std::vector<Item> inflate = {{"termination", "end"},        {"ropelength", "rope-length |Σ| / min ρ_G"},
                                            {"rho_g_min", "min ρ_G"},      {"outer_iterations", "outer iterations"},
                                            {"wall_seconds", "wall s"}};
  const auto& items = kind == RunKind::tighten ? tighten : kind == RunKind::adsorb ? adsorb : inflate;
  std::string out = "<dl class=\"headline\">\n";
  auto add = [&](const std::string& key, const std::string& label, const std::string& value) {
    out += fmt::format("<div><dt>{}</dt><dd data-field=\"{}\">{}</dd></div>\n", detail::escape_html(label), detail::escape_html(key),
                       detail::escape_html(value));
  };
  if (summary.contains("type_final") && summary["type_final"].is_string()) {
    const bool kept = summary.value("type_preserved", false);
    add("type_final", "type", summary["type_final"].get<std::string>() + (kept ? " (preserved)" : " (CHANGED)"));
  }
  for (const auto& item : items) {
    if (!summary.contains(item.key)) continue;
    const json& v = summary[item.key];
    std::string text = scalar_text(v);
    if (v.is_number_float()) text = fmt::format("{:.6g}", v.get<double>());
    if (std::string(item.key) == "termination" && summary.contains("stop_test") && summary["stop_test"].is_string())
      text += " — " + summary["stop_test"].get<std::string>();
    add(item.key, item.label, text);
  }
  if (smooth_ropelength) add("smooth_ropelength", "smooth Rop ≤", fmt::format("{:.6g}", *smooth_ropelength));
  return out + "</dl>\n";
}

geom::Link read_final_curve(const fs::path& dir) {
  const fs::path path = dir / "final.vect";
  if (!fs::exists(path))
    throw std::invalid_argument(path.string() + ": missing (the run wrote no final curve)");
  return io::read_curve_file(path.string());
}

// The triangulated surface of a Walker run, in a box around the curve.
json surface_json(const std::string& spec, const geom::Link& curve, const ReportOptions& options,
                  Report& report) {
  std::unique_ptr<surface::Surface> s;
  try {
    s = surface::make_surface(spec);
  } catch (const std::invalid_argument& e) {
    report.notes.push_back(fmt::format("surface '{}' not shown: {}", spec, e.what()));
    return nullptr;
  }
  surface::Box box{Vec3::Constant(std::numeric_limits<double>::infinity()),
                   Vec3::Constant(-std::numeric_limits<double>::infinity())};
  for (const auto& c : curve.components)
    for (int i = 0; i < c.vertex_count(); ++i) {
      box.lo = box.lo.cwiseMin(c.vertex(i));
      box.hi = box.hi.cwiseMax(c.vertex(i));
    }
  const Vec3 pad = Vec3::Constant(0.15 * (box.hi - box.lo).maxCoeff() + 1e-3);
  box.lo -= pad;
  box.hi += pad;
  // The pieces of the level set near the curve, found in a box grown until it holds them, then
  // meshed again at full resolution in their own box.
  std::vector<Vec3> points;
  for (const auto& c : curve.components)
    for (int i = 0; i < c.vertex_count(); ++i) points.push_back(c.vertex(i));
  const double near = 0.1 * (box.hi - box.lo).maxCoeff();
  geom::TriangleMesh mesh = surface::pieces_near(
      surface::triangulate(*s, box, {.cells = options.surface_cells}), points, near);
  if (!mesh.triangles.empty()) {
    surface::Box around = surface::bounding_box(mesh);
    const Vec3 margin = Vec3::Constant(0.03 * (around.hi - around.lo).maxCoeff());
    around.lo -= margin;
    around.hi += margin;
    mesh = surface::pieces_near(
        surface::triangulate(*s, around, {.cells = options.surface_cells, .max_growth = 0}), points,
        near);
  }
  report.surface_triangles = static_cast<int>(mesh.triangles.size());
  std::vector<double> vertices;
  std::vector<int> triangles;
  for (const Vec3& v : mesh.vertices)
    for (int a = 0; a < 3; ++a) vertices.push_back(detail::rounded(v[a], 1e-4));
  for (const auto& t : mesh.triangles) triangles.insert(triangles.end(), t.begin(), t.end());
  return {{"spec", spec}, {"vertices", vertices}, {"triangles", triangles}};
}

json frames_json(const fs::path& dir, Report& report, std::string& unit) {
  const fs::path path = dir / "frames.json";
  json out = json::array();
  if (!fs::exists(path)) {
    report.notes.push_back("no frames.json: the player has only the final curve");
    return out;
  }
  for (const Frame& f : read_frames(path.string(), &unit))
    out.push_back({{"step", f.step}, {"components", detail::components_json(f.curve)}});
  report.frames = static_cast<int>(out.size());
  return out;
}

std::string figure(const std::string& svg) {
  const size_t start = svg.find("<svg");  // drop the XML declaration inside HTML
  return "<figure>" + (start == std::string::npos ? svg : svg.substr(start)) + "</figure>\n";
}

constexpr const char* kStyle = R"(
body { font-family: system-ui, sans-serif; margin: 0 auto; max-width: 1100px; padding: 0 16px 40px; color: #222; }
h1 { font-size: 1.4em; margin: 18px 0 4px; } h2 { font-size: 1.15em; margin-top: 28px; } h3 { font-size: 1em; }
#taut-view { width: 100%; height: 560px; border: 1px solid #ccc; background: #f7f7f4; }
#taut-view canvas { width: 100%; height: 100%; display: block; }
.controls { display: flex; flex-wrap: wrap; gap: 14px; align-items: center; margin: 8px 0; font-size: 0.95em; }
.controls input[type=range] { width: 320px; }
figure { display: inline-block; margin: 6px; } figure svg { max-width: 100%; height: auto; }
table { border-collapse: collapse; font-size: 0.9em; } th, td { border: 1px solid #ddd; padding: 3px 8px; text-align: left; }
table.summary th { background: #f3f3f0; font-weight: normal; white-space: nowrap; } code { font-size: 0.85em; word-break: break-all; }
.notes { color: #8a5a00; }
dl.headline { display: flex; flex-wrap: wrap; gap: 6px 22px; margin: 10px 0 14px; padding: 10px 14px; background: #f3f3f0; border: 1px solid #ddd; }
dl.headline div { display: flex; flex-direction: column; } dl.headline dt { font-size: 0.8em; color: #666; } dl.headline dd { margin: 0; font-size: 1.1em; font-weight: 600; }
details.all-fields { margin-top: 18px; } details.all-fields summary { cursor: pointer; font-size: 1.05em; }
)";

}  // namespace

void ReportOptions::validate() const {
  if (surface_cells < 8 || surface_cells > 400)
    throw std::invalid_argument("ReportOptions::surface_cells: expected 8 to 400");
}

Report build_report(const std::string& rundir, const ReportOptions& options) {
  options.validate();
  const fs::path dir(rundir);
  Report report;
  report.kind = run_kind(rundir);
  const json summary = summary_of(dir);
  const geom::Link curve = read_final_curve(dir);

  json data;
  data["kind"] = run_kind_name(report.kind);
  std::string plots;
  std::optional<double> smooth_ropelength;  // the certified bound of the final polygon (tighten runs)
  if (report.kind == RunKind::tighten) {
    const auto r = thickness::measure_thickness(curve);
    if (!(r.thickness > 0))
      throw std::invalid_argument(rundir + "/final.vect: the curve meets itself (thickness 0)");
    data["radius"] = r.thickness;
    data["struts"] = detail::struts_json(r, detail::coordinate_quantum(curve));
    report.struts = static_cast<int>(r.struts.size());
    report.kinked_regions = kinked_regions(curve, r);
    plots += figure(contact_map_plot("final curve", curve, r)) +
             figure(curvature_plot("final curve", curve, r));
    smooth_ropelength = thickness::smooth_ropelength_bound(curve).ropelength;
  } else {
    data["radius"] = summary.value("thickness", 0.0);
    if (!(data["radius"].get<double>() > 0))
      throw std::invalid_argument((dir / "summary.json").string() +
                                  ": expected a positive \"thickness\"");
    data["struts"] = json::array();
  }
  for (const std::string& svg : run_plots(rundir)) plots += figure(svg);
  if (report.kind == RunKind::adsorb) plots += figure(rho_along_polygon_plot("final curve", curve));
  if (report.kind == RunKind::inflate && fs::exists(dir / "f.csv"))
    plots += figure(along_curve_plot(rundir, false)) + figure(along_curve_plot(rundir, true));

  data["curve"] = {{"components", detail::components_json(curve)},
                   {"curvature", detail::curvature_json(curve, data["radius"].get<double>(),
                                                report.kind == RunKind::tighten ? 0 : 4)}};
  data["surface"] = nullptr;
  if (report.kind == RunKind::adsorb && summary.contains("surface") &&
      summary["surface"].is_string())
    data["surface"] = surface_json(summary["surface"].get<std::string>(), curve, options, report);
  std::string unit = "step";
  data["frames"] = frames_json(dir, report, unit);
  data["frame_unit"] = unit;

  const std::string input = summary.value("input", rundir);
  const std::string title = fmt::format("taut {}: {}", run_kind_name(report.kind), input);
  std::string notes;
  for (const std::string& n : report.notes) notes += "<li>" + detail::escape_html(n) + "</li>";
  std::string& h = report.html;
  h = detail::page_head(title, kStyle);
  h += fmt::format(
      "<h1>{}</h1>\n<p>Run directory <code>{}</code>. Drag to rotate, scroll to zoom, right-drag "
      "to "
      "pan.</p>\n",
      detail::escape_html(title), detail::escape_html(rundir));
  h += headline_html(summary, report.kind, smooth_ropelength);
  h += "<div id=\"taut-view\"></div>\n<div class=\"controls\">\n"
       "<label><input type=\"checkbox\" id=\"taut-struts\" checked> struts</label>\n"
       "<label><input type=\"checkbox\" id=\"taut-see-through\"> see-through tube</label>\n"
       "<label><input type=\"checkbox\" id=\"taut-colour\" checked> colour by curvature (radius / "
       "MinRad)</label>\n"
       "<label><input type=\"checkbox\" id=\"taut-surface\" checked> surface</label>\n"
       "<button id=\"taut-play\" type=\"button\">play</button>\n"
       "<input type=\"range\" id=\"taut-frame\" min=\"0\" max=\"0\" step=\"1\" value=\"0\">\n"
       "<span id=\"taut-frame-label\"></span>\n</div>\n";
  if (!notes.empty()) h += "<ul class=\"notes\">" + notes + "</ul>\n";
  if (summary.contains("stages") && summary["stages"].is_array() && !summary["stages"].empty() &&
      summary["stages"].front().is_object()) {
    json stages_only;
    stages_only["stages"] = summary["stages"];
    h += "<h2>Stages</h2>\n" + summary_table(stages_only);
  }
  h += "<details class=\"all-fields\"><summary>All fields of summary.json</summary>\n" + summary_table(summary) +
       "</details>\n";
  h += "<h2>Plots</h2>\n" + plots;
  h += "<script id=\"taut-data\" type=\"application/json\">" + detail::inside_script(data.dump()) +
       "</script>\n";
  h += detail::page_end(kViewerScript);
  return report;
}

}  // namespace taut::report
