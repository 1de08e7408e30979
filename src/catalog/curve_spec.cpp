#include "taut/catalog/curve_spec.hpp"

#include <fmt/format.h>

#include <algorithm>
#include <cstdlib>
#include <filesystem>
#include <fstream>
#include <map>
#include <mutex>
#include <regex>
#include <sstream>
#include <stdexcept>

#include "taut/catalog/builtin.hpp"
#include "taut/catalog/diagram_curve.hpp"
#include "taut/io/csv_line.hpp"
#include "taut/io/curve_file.hpp"
#include "taut/io/parse_error.hpp"
#include "taut/topology/invariant_table.hpp"
#include "taut/topology/table_build.hpp"

namespace taut::catalog {
namespace {

namespace fs = std::filesystem;

bool starts_with(const std::string& s, const char* prefix) { return s.rfind(prefix, 0) == 0; }

std::string read_text(const fs::path& path) {
  std::ifstream in(path, std::ios::binary);
  if (!in) throw std::invalid_argument(path.string() + ": cannot be read");
  std::ostringstream buf;
  buf << in.rdbuf();
  return buf.str();
}

// The Atlas's named codes of one kind, read once per file.
const std::map<std::string, std::string>& atlas_codes(const fs::path& file, const std::string& kind) {
  static std::mutex guard;
  static std::map<std::string, std::map<std::string, std::string>> cache;
  std::lock_guard lock(guard);
  auto [it, inserted] = cache.try_emplace(file.string());
  if (inserted)
    for (const auto& nc : topology::named_pd_codes(read_text(file), kind)) it->second[nc.name] = nc.code;
  return it->second;
}

// Rolfsen's link names with their Knot Atlas (Thistlethwaite) names from the reference table's
// columns type,thistlethwaite (empty without the shared data).
const std::map<std::string, std::string>& rolfsen_links(const CurveSpecOptions& options) {
  static std::mutex guard;
  static std::map<std::string, std::map<std::string, std::string>> cache;
  const fs::path file = fs::path(reference_data_dir(options)) / "reference_values" / "ashton2011_ropelength.csv";
  std::lock_guard lock(guard);
  auto [it, inserted] = cache.try_emplace(file.string());
  if (inserted) {
    std::ifstream in(file);
    std::string line;
    std::getline(in, line);
    const auto header = io::csv_fields(line);
    const auto column = [&](const char* name) { return std::find(header.begin(), header.end(), name) - header.begin(); };
    const auto type = static_cast<size_t>(column("type")), atlas = static_cast<size_t>(column("thistlethwaite"));
    while (atlas < header.size() && std::getline(in, line)) {
      const auto f = io::csv_fields(line);
      if (atlas < f.size() && type < f.size() && !f[atlas].empty()) it->second[f[type]] = f[atlas];
    }
  }
  return it->second;
}

// "6^3_2" is the invariant table's alias of L6a4, "6^2_1" the reference table's of L6a3; other
// names are the Knot Atlas's own.
std::string table_name_of(const std::string& name, const CurveSpecOptions& options) {
  for (const auto& e : topology::InvariantTable::builtin().entries)
    if (e.alias == name) return e.name;
  if (name.find('^') != std::string::npos) {
    const auto& links = rolfsen_links(options);
    if (const auto it = links.find(name); it != links.end()) return it->second;
  }
  return name;
}

topology::PdCode code_of_name(const std::string& name, const CurveSpecOptions& options) {
  const std::string table_name = table_name_of(name, options);
  const bool link = table_name[0] == 'L' || table_name.find('^') != std::string::npos;
  const fs::path dir = fs::path(reference_data_dir(options)) / "knot_atlas_gpl";
  const fs::path file = dir / (link ? "PD4Links.m" : "PD4Knots.m");
  std::error_code ec;
  if (!fs::exists(file, ec))
    throw std::invalid_argument(fmt::format(
        "a knot or link name; names are drawn from the Knot Atlas PD codes in {}, which is absent (set "
        "TAUT_SHARED to the shared folder, or give a curve file, dt: or pd: code)",
        dir.string()));
  const auto& codes = atlas_codes(file, link ? "Link" : "Knot");
  const auto it = codes.find(table_name);
  if (it == codes.end())
    throw std::invalid_argument(fmt::format("no {} of that name in {} (knots up to 10 crossings, links up to 11)",
                                            link ? "link" : "knot", file.string()));
  return topology::parse_pd_code(it->second, file.string() + " " + table_name);
}

bool is_catalog_name(const std::string& spec) {
  const std::string head = spec.substr(0, spec.find(':'));
  for (const auto& n : builtin_names())
    if (n.substr(0, n.find(':')) == head) return true;
  return false;
}

}  // namespace

std::string reference_data_dir(const CurveSpecOptions& options) {
  if (!options.reference_data.empty()) return options.reference_data;
  if (const char* env = std::getenv("TAUT_SHARED"); env && *env) return std::string(env) + "/data";
  return "../shared/data";
}

bool is_table_name(const std::string& spec) {
  static const std::regex name(R"(^(\d+_\d+|\d+\^\d+_\d+|L\d+[an]\d+)$)");
  return std::regex_match(spec, name);
}

bool is_curve_name(const std::string& spec) {
  return starts_with(spec, "builtin:") || starts_with(spec, "dt:") || starts_with(spec, "pd:") ||
         starts_with(spec, "PD[") || is_catalog_name(spec) || is_table_name(spec);
}

std::optional<topology::PdCode> diagram_of_spec(const std::string& spec, const CurveSpecOptions& options) {
  std::error_code ec;
  if (spec != "-" && fs::is_regular_file(spec, ec)) {
    const std::string ext = fs::path(spec).extension().string();
    if (!options.format.empty() || ext == ".vect" || ext == ".json") return std::nullopt;
    std::ifstream in(spec, std::ios::binary);
    std::ostringstream buf;
    buf << in.rdbuf();
    if (!topology::looks_like_pd_code(buf.str())) return std::nullopt;
    return topology::parse_pd_code(buf.str(), spec);
  }
  if (starts_with(spec, "pd:") || starts_with(spec, "PD[")) return topology::parse_pd_code(spec, "pd code");
  if (starts_with(spec, "dt:")) return pd_from_dt(parse_dt_code(spec.substr(3)));
  if (is_table_name(spec)) return code_of_name(spec, options);
  return std::nullopt;
}

geom::Link curve_of_spec(const std::string& spec, const CurveSpecOptions& options) {
  std::error_code ec;
  const bool file = spec == "-" || fs::exists(spec, ec);
  geom::Link link;
  if (!file && starts_with(spec, "builtin:")) {
    link = builtin_curve(spec.substr(8));
  } else if (!file && is_catalog_name(spec)) {
    link = builtin_curve(spec);
  } else if (auto code = diagram_of_spec(spec, options)) {
    topology::diagram_from_pd(*code, spec);  // the checks: labels, orientation, planarity
    link = curve_from_pd(*code);
  } else if (options.format.empty()) {
    link = io::read_curve_file(spec);
  } else {
    link = io::read_curve_file(spec, io::parse_format(options.format));
  }
  geom::validate_link(link);
  return link;
}

std::string curve_spec_help() {
  std::string names;
  for (const auto& n : builtin_names()) names += (names.empty() ? "" : ", ") + n;
  return "Curve file (.vect, .tsv/.xyz/.txt/.csv, .json; - for standard input), a catalog curve NAME[:N] (" + names +
         "), dt:CODE, pd:CODE, or a knot or link name (7_4, L6a4, 6^3_2)";
}

}  // namespace taut::catalog
