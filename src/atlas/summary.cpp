#include "taut/atlas/summary.hpp"

#include <fmt/format.h>

#include <algorithm>
#include <cmath>
#include <fstream>
#include <sstream>
#include <stdexcept>

#include "taut/io/csv_line.hpp"

namespace taut::atlas {

namespace {

double number_of(const std::string& text, const std::string& where, const std::string& what) {
  try {
    size_t used = 0;
    const double v = std::stod(text, &used);
    if (used == text.size() && std::isfinite(v)) return v;
  } catch (const std::exception&) {
  }
  throw std::invalid_argument(where + ": expected " + what);
}

}  // namespace

std::map<std::string, Published> read_published(const std::string& path) {
  std::ifstream in(path);
  if (!in) throw std::invalid_argument(path + ": cannot be read");
  std::map<std::string, Published> out;
  std::map<std::string, size_t> column;  // from a header naming `type`
  std::string line;
  int number = 0;
  while (std::getline(in, line)) {
    ++number;
    if (line.empty() || line[0] == '#' || line.rfind("knot,", 0) == 0) continue;
    const auto fields = io::csv_fields(line);
    if (column.empty() && fields[0] == "type") {
      for (size_t k = 0; k < fields.size(); ++k) column[fields[k]] = k;
      if (!column.count("rop_p")) throw std::invalid_argument(fmt::format("{}:{}: expected a rop_p column", path, number));
      continue;
    }
    const std::string where = fmt::format("{}:{}", path, number);
    auto field = [&](const std::string& name) -> std::string {
      const auto it = column.find(name);
      return it == column.end() || it->second >= fields.size() ? "" : fields[it->second];
    };
    Published p;
    std::vector<std::string> names;
    if (column.empty()) {
      if (fields.size() < 2) throw std::invalid_argument(where + ": expected knot,rop_p with a number");
      p.rop_p = number_of(fields[1], where, "knot,rop_p with a number");
      if (fields.size() > 2 && !fields[2].empty()) p.rop = number_of(fields[2], where, "a number for rop");
      names = {fields[0]};
    } else {
      p.rop_p = number_of(field("rop_p"), where, "a number in the rop_p column");
      if (!field("rop").empty()) p.rop = number_of(field("rop"), where, "a number in the rop column");
      p.counted = field("confidence") != "doubtful" && field("note").find("PAPER-INCONSISTENT") == std::string::npos;
      names = {field("type"), field("thistlethwaite")};
    }
    for (const auto& n : names)
      if (!n.empty()) out[n] = p;
  }
  return out;
}

std::string summary_table(const std::vector<Row>& rows, const std::string& format,
                          const std::map<std::string, Published>& published) {
  const bool against = !published.empty();
  std::vector<std::vector<std::string>> table;
  std::vector<std::string> header = {"name",        "type",          "vertices", "Rop_p",
                                     "smooth Rop",  "residual",      "steps",    "CPU s",
                                     "termination", "type preserved"};
  if (against)
    header.insert(header.end(), {"published Rop_p", "ours / published", "published Rop", "smooth / published Rop",
                                 "lower"});
  int within1 = 0, within01 = 0, compared = 0, failures = 0, uncounted = 0;
  int smooth_compared = 0, smooth05 = 0, smooth01 = 0, lower = 0;
  for (const auto& r : rows) {
    // A failed run has no curve: its numbers are blank, not zeros, and its type is not "lost".
    const bool failed = !r.error.empty();
    auto number = [&](std::string text) { return failed ? std::string("-") : text; };
    std::vector<std::string> cells = {r.name,
                                      r.knot_type.empty() ? "-" : r.knot_type,
                                      number(std::to_string(r.vertices)),
                                      number(fmt::format("{:.5f}", r.ropelength)),
                                      number(fmt::format("{:.5f}", r.smooth_ropelength)),
                                      number(fmt::format("{:.2e}", r.residual)),
                                      number(std::to_string(r.steps)),
                                      fmt::format("{:.1f}", r.cpu_seconds),
                                      failed ? (r.termination == "refused" ? "refused: " : "failed: ") + r.error
                                             : r.termination,
                                      failed ? "-" : r.type_preserved ? "yes" : "NO"};
    failures += failed;
    if (against) {
      const auto it =
          published.find(r.knot_type.substr(0, r.knot_type.find(' ')));  // "8_19 (mirror)" is 8_19
      if (it != published.end() && r.error.empty()) {
        const Published& p = it->second;
        const double ratio = r.ropelength / p.rop_p;
        cells.push_back(fmt::format("{:.4f}{}", p.rop_p, p.counted ? "" : " (not counted)"));
        cells.push_back(fmt::format("{:.5f}", ratio));
        const bool smooth = p.rop > 0 && r.smooth_ropelength > 0;
        const double sratio = smooth ? r.smooth_ropelength / p.rop : 0;
        cells.push_back(p.rop > 0 ? fmt::format("{:.4f}", p.rop) : "");
        cells.push_back(smooth ? fmt::format("{:.5f}", sratio) : "");
        cells.push_back(smooth ? (sratio < 1 ? "yes" : "no") : "");
        if (!p.counted) {
          ++uncounted;
        } else {
          ++compared;
          within1 += ratio <= 1.01;
          within01 += ratio <= 1.001;
          if (smooth) {
            ++smooth_compared;
            smooth05 += std::abs(sratio - 1) <= 0.005;
            smooth01 += std::abs(sratio - 1) <= 0.001;
            lower += sratio < 1;
          }
        }
      } else {
        cells.insert(cells.end(), {"", "", "", "", ""});
      }
    }
    table.push_back(cells);
  }
  std::string out;
  if (format == "csv") {
    auto csv = [](const std::vector<std::string>& cells) {
      std::string line;
      for (const auto& c : cells)
        line +=
            (line.empty() ? "" : ",") + (c.find(',') == std::string::npos ? c : "\"" + c + "\"");
      return line + "\n";
    };
    out = csv(header);
    for (const auto& r : table) out += csv(r);
    return out;
  }
  if (format == "html") {
    out = "<table>\n<tr>";
    for (const auto& h : header) out += "<th>" + h + "</th>";
    out += "</tr>\n";
    for (const auto& r : table) {
      out += "<tr>";
      for (const auto& c : r) out += "<td>" + c + "</td>";
      out += "</tr>\n";
    }
    out += "</table>\n";
  } else {
    std::vector<size_t> width(header.size());
    for (size_t k = 0; k < header.size(); ++k) width[k] = header[k].size();
    for (const auto& r : table)
      for (size_t k = 0; k < r.size(); ++k) width[k] = std::max(width[k], r[k].size());
    auto line = [&](const std::vector<std::string>& cells) {
      std::string l;
      for (size_t k = 0; k < cells.size(); ++k) l += fmt::format("{:<{}}  ", cells[k], width[k]);
      return l + "\n";
    };
    out = line(header);
    for (const auto& r : table) out += line(r);
  }
  out += fmt::format("{} runs", rows.size());
  if (failures > 0) out += fmt::format(" ({} failed)", failures);
  if (against) {
    out += fmt::format("; {} compared with the published table: {} within 1 %, {} within 0.1 %", compared, within1,
                       within01);
    if (smooth_compared > 0)
      out += fmt::format("; smooth bound against the published Rop ({} rows): {} within 0.5 %, {} within 0.1 %, {} "
                         "lower",
                         smooth_compared, smooth05, smooth01, lower);
    if (uncounted > 0) out += fmt::format("; {} shown, not counted (doubtful or inconsistent in the paper)", uncounted);
  }
  return out + "\n";
}

}  // namespace taut::atlas
