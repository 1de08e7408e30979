#include "taut/atlas/summary.hpp"

#include <fmt/format.h>

#include <algorithm>
#include <fstream>
#include <sstream>
#include <stdexcept>

namespace taut::atlas {

std::map<std::string, double> read_published(const std::string& path) {
  std::ifstream in(path);
  if (!in) throw std::invalid_argument(path + ": cannot be read");
  std::map<std::string, double> out;
  std::string line;
  int number = 0;
  while (std::getline(in, line)) {
    ++number;
    if (line.empty() || line[0] == '#' || line.rfind("knot,", 0) == 0) continue;
    std::stringstream ss(line);
    std::string knot, rop;
    std::getline(ss, knot, ',');
    std::getline(ss, rop, ',');
    try {
      out[knot] = std::stod(rop);
    } catch (const std::exception&) {
      throw std::invalid_argument(
          fmt::format("{}:{}: expected knot,rop_p with a number", path, number));
    }
  }
  return out;
}

std::string summary_table(const std::vector<Row>& rows, const std::string& format,
                          const std::map<std::string, double>& published) {
  const bool against = !published.empty();
  std::vector<std::vector<std::string>> table;
  std::vector<std::string> header = {"name",        "type",          "vertices", "Rop_p",
                                     "smooth Rop",  "residual",      "steps",    "CPU s",
                                     "termination", "type preserved"};
  if (against) header.insert(header.end(), {"published Rop_p", "ours / published"});
  int within1 = 0, within01 = 0, compared = 0, failures = 0;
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
        const double ratio = r.ropelength / it->second;
        cells.push_back(fmt::format("{:.4f}", it->second));
        cells.push_back(fmt::format("{:.5f}", ratio));
        ++compared;
        within1 += ratio <= 1.01;
        within01 += ratio <= 1.001;
      } else {
        cells.insert(cells.end(), {"", ""});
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
  if (against)
    out += fmt::format("; {} compared with the published table: {} within 1 %, {} within 0.1 %",
                       compared, within1, within01);
  return out + "\n";
}

}  // namespace taut::atlas
