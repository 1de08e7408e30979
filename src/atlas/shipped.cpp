#include "taut/atlas/shipped.hpp"

#include <fmt/format.h>

#include <algorithm>
#include <filesystem>
#include <fstream>
#include <map>
#include <stdexcept>

#include "taut/atlas/settings.hpp"
#include "taut/io/csv_line.hpp"
#include "taut/io/curve_file.hpp"
#include "taut/io/parse_error.hpp"
#include "taut/thickness/smooth_bound.hpp"
#include "taut/thickness/thickness.hpp"
#include "taut/topology/identify.hpp"

namespace taut::atlas {
namespace {

namespace fs = std::filesystem;

const std::vector<std::string> kHeader = {
    "name",  "input", "type",     "components",  "vertices",    "rop_p",    "smooth_rop", "residual",
    "struts", "kinks",   "steps",       "cpu_seconds", "termination", "type_preserved", "curve",
    "settings", "command", "machine", "finished_at"};

std::string quoted(const std::string& field) {
  if (field.find_first_of(",\"\n") == std::string::npos) return field;
  std::string out = "\"";
  for (char c : field) out += c == '"' ? std::string("\"\"") : std::string(1, c);
  return out + "\"";
}

std::string csv_line(const ShippedRow& r) {
  const std::vector<std::string> fields = {
      r.name, r.input, r.type, std::to_string(r.components), std::to_string(r.vertices),
      fmt::format("{:.10f}", r.rop_p), fmt::format("{:.10f}", r.smooth_rop), fmt::format("{:.3e}", r.residual),
      std::to_string(r.struts), std::to_string(r.kinks), std::to_string(r.steps),
      fmt::format("{:.1f}", r.cpu_seconds), r.termination, r.type_preserved ? "yes" : "no", r.curve,
      r.settings, r.command, r.machine, r.finished_at};
  std::string line;
  for (const auto& f : fields) {
    if (!line.empty()) line += ',';
    line += quoted(f);
  }
  return line + "\n";
}

ShippedRow parse_line(const std::vector<std::string>& f, const std::string& file, int line) {
  if (f.size() != kHeader.size())
    throw io::ParseError(file, line, fmt::format("expected {} fields, found {}", kHeader.size(), f.size()));
  ShippedRow r;
  r.name = f[0];
  r.input = f[1];
  r.type = f[2];
  try {
    r.components = std::stoi(f[3]);
    r.vertices = std::stoi(f[4]);
    r.rop_p = std::stod(f[5]);
    r.smooth_rop = std::stod(f[6]);
    r.residual = std::stod(f[7]);
    r.struts = std::stoi(f[8]);
    r.kinks = std::stoi(f[9]);
    r.steps = std::stol(f[10]);
    r.cpu_seconds = std::stod(f[11]);
  } catch (const std::logic_error&) {
    throw io::ParseError(file, line, "expected numbers in the columns components ... cpu_seconds");
  }
  r.termination = f[12];
  if (f[13] != "yes" && f[13] != "no") throw io::ParseError(file, line, "expected yes or no as type_preserved");
  r.type_preserved = f[13] == "yes";
  r.curve = f[14];
  r.settings = f[15];
  r.command = f[16];
  r.machine = f[17];
  r.finished_at = f[18];
  return r;
}

// The curve scaled so that its polygonal thickness is 1/2.
geom::Link at_thickness_half(const geom::Link& curve) {
  thickness::ThicknessOptions thickness_only;  // the scale only: no contact sets, no rho_G
  thickness_only.contact_sets = false;
  thickness_only.rho_g = false;
  const double thickness = thickness::measure_thickness(curve, thickness_only).thickness;
  if (!(thickness > 0)) throw std::invalid_argument("the final curve has no thickness (it meets itself)");
  geom::Link out = curve;
  for (auto& c : out.components) c.vertices *= 0.5 / thickness;
  return out;
}

}  // namespace

ShippedRow measure_shipped(const geom::Link& curve) {
  ShippedRow r;
  thickness::ThicknessOptions options;
  options.rho_g = false;
  const auto report = thickness::measure_thickness(curve, options);
  r.components = curve.component_count();
  r.vertices = curve.vertex_count();
  r.rop_p = report.ropelength;
  r.struts = static_cast<int>(report.struts.size());
  r.kinks = static_cast<int>(report.kinks.size());
  r.smooth_rop = thickness::smooth_ropelength_bound(curve).ropelength;
  r.type = topology::describe(topology::identify(curve));
  return r;
}

ShippedCurve ship(const Row& row, const geom::Link& final_curve) {
  if (!row.error.empty() || row.termination == "failed" || row.termination == "refused")
    throw std::invalid_argument(row.name + ": the row has no result (" + row.termination + ")");
  ShippedCurve out;
  out.vect = io::write_vect(at_thickness_half(final_curve), kShippedDigits);
  out.row = measure_shipped(io::read_vect(out.vect, row.name));
  out.row.name = row.name;
  out.row.input = row.input;
  out.row.residual = row.residual;
  out.row.steps = row.steps;
  out.row.cpu_seconds = row.cpu_seconds;
  out.row.termination = row.termination;
  out.row.type_preserved = row.type_preserved;
  out.row.curve = "curves/" + row.name + ".vect";
  out.row.settings = row.settings;
  out.row.command = command_of(row.input, RunSettings::from_key(row.settings));
  out.row.machine = row.machine;
  out.row.finished_at = row.finished_at;
  return out;
}

std::vector<ShippedRow> read_shipped(const std::string& dir) {
  const std::string file = (fs::path(dir) / "atlas.csv").string();
  std::ifstream in(file);
  if (!in) throw io::ParseError(file, 0, "cannot open the shipped atlas's table");
  int line_number = 0;
  std::vector<ShippedRow> rows;
  for (std::string line; std::getline(in, line);) {
    ++line_number;
    if (line.empty() || line[0] == '#') continue;
    const auto fields = io::csv_fields(line);
    if (fields.empty() || fields[0].empty()) continue;
    if (fields[0] == "name") {
      if (fields != kHeader) throw io::ParseError(file, line_number, "expected the header name,input,type,...,finished_at");
      continue;
    }
    rows.push_back(parse_line(fields, file, line_number));
  }
  return rows;
}

void write_shipped(const std::string& dir, const std::vector<ShippedCurve>& curves) {
  fs::create_directories(fs::path(dir) / "curves");
  std::map<std::string, ShippedRow> rows;
  if (fs::exists(fs::path(dir) / "atlas.csv"))
    for (auto& r : read_shipped(dir)) rows[r.name] = std::move(r);
  for (const auto& c : curves) {
    io::write_file_atomically((fs::path(dir) / c.row.curve).string(), c.vect, true);
    rows[c.row.name] = c.row;
  }
  std::string text;
  for (const auto& h : kHeader) {
    if (!text.empty()) text += ',';
    text += h;
  }
  text += "\n";
  for (const auto& [name, row] : rows) text += csv_line(row);
  io::write_file_atomically((fs::path(dir) / "atlas.csv").string(), text, true);
}

Row row_of_shipped(const ShippedRow& s) {
  Row r;
  r.input = s.input;
  r.name = s.name;
  r.settings = s.settings;
  r.knot_type = s.type;
  r.components = s.components;
  r.vertices = s.vertices;
  r.ropelength = s.rop_p;
  r.smooth_ropelength = s.smooth_rop;
  r.residual = s.residual;
  r.steps = s.steps;
  r.cpu_seconds = s.cpu_seconds;
  r.termination = s.termination;
  r.type_preserved = s.type_preserved;
  r.machine = s.machine;
  r.finished_at = s.finished_at;  // (a database stores its own time instead)
  return r;
}

}  // namespace taut::atlas
