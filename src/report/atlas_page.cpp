#include "taut/report/atlas_page.hpp"

#include <fmt/format.h>

#include <filesystem>
#include <stdexcept>
#include <nlohmann/json.hpp>

#include "curve_json.hpp"
#include "html_text.hpp"
#include "taut/atlas/shipped.hpp"
#include "taut/io/curve_file.hpp"
#include "taut/report/plots.hpp"
#include "taut/thickness/thickness.hpp"

namespace taut::report {

extern const char* const kViewerScript;  // viewer/src/viewer.js with three.js (build time)

namespace {

namespace fs = std::filesystem;
using nlohmann::json;

double rounded4(double x) { return detail::rounded(x, 1e-4); }

// What the panel of one type shows: the viewer's data (as a report's), the contact map's
// positions and the figures.
json panel_json(const atlas::ShippedRow& row, const geom::Link& curve,
                const std::map<std::string, atlas::Published>& published) {
  const auto r = thickness::measure_thickness(curve);
  json viewer;
  viewer["kind"] = "tighten";
  viewer["radius"] = r.thickness;
  viewer["struts"] = detail::struts_json(r, detail::coordinate_quantum(curve));
  viewer["curve"] = {{"components", detail::components_json(curve)},
                     {"curvature", detail::curvature_json(curve, r.thickness, 0)}};
  viewer["surface"] = nullptr;
  viewer["frames"] = json::array();
  const io::ContactMap map = contact_map_of(curve, r);
  json contacts = {{"struts", json::array()}, {"kinks", json::array()}, {"components", json::array()}};
  for (const auto& [s, t] : map.struts) contacts["struts"].push_back({rounded4(s), rounded4(t)});
  for (double k : map.kinks) contacts["kinks"].push_back(rounded4(k));
  for (const auto& [a, b] : map.components) contacts["components"].push_back({rounded4(a), rounded4(b)});
  // In the order a reader scans them (an array: JSON objects have none).
  json figures = json::array({json::array({"type", row.type}),
                              json::array({"Rop_p", fmt::format("{:.5f}", row.rop_p)}),
                              json::array({"smooth bound", fmt::format("{:.5f}", row.smooth_rop)}),
                              json::array({"residual", fmt::format("{:.2e}", row.residual)}),
                              json::array({"termination", row.termination}),
                              json::array({"vertices", row.vertices}),
                              json::array({"struts", row.struts}),
                              json::array({"kinks", row.kinks}),
                              json::array({"CPU s", fmt::format("{:.1f}", row.cpu_seconds)})});
  const auto it = published.find(row.type.substr(0, row.type.find(' ')));
  if (it != published.end()) {
    figures.push_back({"published Rop_p", fmt::format("{:.4f}", it->second.rop_p)});
    figures.push_back({"ours / published Rop_p", fmt::format("{:.5f}", row.rop_p / it->second.rop_p)});
    if (it->second.rop > 0) {
      figures.push_back({"published Rop", fmt::format("{:.4f}", it->second.rop)});
      figures.push_back({"smooth bound / published Rop", fmt::format("{:.5f}", row.smooth_rop / it->second.rop)});
    }
  }
  return {{"name", row.name}, {"figures", figures}, {"contacts", contacts}, {"viewer", viewer}};
}

constexpr const char* kStyle = R"(
body { font-family: system-ui, sans-serif; margin: 0 auto; max-width: 1400px; padding: 0 16px 40px; color: #222; }
h1 { font-size: 1.4em; margin: 18px 0 4px; } h2 { font-size: 1.15em; margin: 10px 0 6px; }
.atlas { display: grid; grid-template-columns: minmax(420px, 1fr) minmax(380px, 1fr); gap: 18px; align-items: start; }
.panel { position: sticky; top: 8px; }
#taut-view { width: 100%; height: 420px; border: 1px solid #ccc; background: #f7f7f4; }
#taut-view canvas { width: 100%; height: 100%; display: block; }
.controls { display: flex; flex-wrap: wrap; gap: 14px; align-items: center; margin: 6px 0; font-size: 0.95em; }
.hidden { display: none; }
.plots { display: grid; grid-template-columns: 1fr 1fr; gap: 8px; } .plots svg { width: 100%; height: auto; }
table { border-collapse: collapse; font-size: 0.82em; } th, td { border: 1px solid #ddd; padding: 2px 6px; text-align: left; }
#taut-atlas-table tr[data-index] { cursor: pointer; } #taut-atlas-table tr.chosen { background: #fdf1c7; }
.rows { max-height: 88vh; overflow: auto; }
dl.headline { display: flex; flex-wrap: wrap; gap: 4px 18px; margin: 6px 0; padding: 8px 12px; background: #f3f3f0; border: 1px solid #ddd; }
dl.headline div { display: flex; flex-direction: column; } dl.headline dt { font-size: 0.75em; color: #666; } dl.headline dd { margin: 0; font-weight: 600; }
)";

}  // namespace

AtlasPage build_atlas_page(const std::string& shipped_dir, const std::map<std::string, atlas::Published>& published) {
  const auto rows = atlas::read_shipped(shipped_dir);
  if (rows.empty()) throw std::invalid_argument(shipped_dir + "/atlas.csv: expected at least one row");
  AtlasPage page;
  json panels = json::array();
  std::vector<atlas::Row> table_rows;
  for (const auto& row : rows) {
    const geom::Link curve = io::read_curve_file((fs::path(shipped_dir) / row.curve).string());
    panels.push_back(panel_json(row, curve, published));
    table_rows.push_back(atlas::row_of_shipped(row));
  }
  page.types = static_cast<int>(rows.size());
  std::string table = atlas::summary_table(table_rows, "html", published);
  table.replace(table.find("<table>"), 7, "<table id=\"taut-atlas-table\">");
  // Each data row names its panel (the order of the table is the shipped one: both by name).
  size_t at = table.find("</tr>") + 5;  // after the header
  for (int i = 0; i < page.types; ++i) {
    at = table.find("<tr>", at);
    table.replace(at, 4, fmt::format("<tr data-index=\"{}\">", i));
    at = table.find("</tr>", at) + 5;
  }
  const json first = panels.front()["viewer"];
  const std::string title = fmt::format("taut atlas: {} tight knots and links", page.types);
  std::string& h = page.html;
  h = detail::page_head(title, kStyle);
  h += fmt::format("<h1>{}</h1>\n<p>From <code>{}</code>: each type's final curve (tube of diameter 1), measured "
                   "again. Click a row (or open the page at <code>#NAME</code>) to see it; drag to rotate, scroll to "
                   "zoom.</p>\n",
                   detail::escape_html(title), detail::escape_html(shipped_dir));
  h += "<div class=\"atlas\">\n<div class=\"panel\">\n<h2 id=\"taut-atlas-title\"></h2>\n"
       "<dl class=\"headline\" id=\"taut-atlas-figures\"></dl>\n<div id=\"taut-view\"></div>\n"
       "<div class=\"controls\">\n"
       "<label><input type=\"checkbox\" id=\"taut-struts\" checked> struts</label>\n"
       "<label><input type=\"checkbox\" id=\"taut-see-through\"> see-through tube</label>\n"
       "<label><input type=\"checkbox\" id=\"taut-colour\" checked> colour by curvature</label>\n"
       "<span class=\"hidden\"><input type=\"checkbox\" id=\"taut-surface\"><button id=\"taut-play\" "
       "type=\"button\">play</button><input type=\"range\" id=\"taut-frame\" min=\"0\" max=\"0\" value=\"0\"></span>\n"
       "<span id=\"taut-frame-label\" class=\"hidden\"></span>\n</div>\n"
       "<div class=\"plots\"><div id=\"taut-atlas-contacts\"></div><div id=\"taut-atlas-curvature\"></div></div>\n"
       "</div>\n<div class=\"rows\">\n" +
       table + "</div>\n</div>\n";
  h += "<script id=\"taut-atlas\" type=\"application/json\">" + detail::inside_script(panels.dump()) + "</script>\n";
  h += "<script id=\"taut-data\" type=\"application/json\">" + detail::inside_script(first.dump()) + "</script>\n";
  h += detail::page_end(kViewerScript);
  return page;
}

}  // namespace taut::report
