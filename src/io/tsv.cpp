// TSV/XYZ as in the CC0 atlas files: one vertex "x y z" per line (tabs, spaces or commas: CSV
// too), a blank line between components, every component closed implicitly. '#' starts a
// comment. A component that repeats its first vertex at its end (KnotPlot's and pyknotid's habit
// for closed curves) is read without the repetition.

#include <fmt/format.h>

#include <algorithm>
#include <sstream>

#include "taut/io/curve_file.hpp"
#include "taut/io/parse_error.hpp"

namespace taut::io {

geom::Link read_tsv(const std::string& text, const std::string& name) {
  geom::Link link;
  std::vector<std::array<double, 3>> current;
  auto finish = [&] {
    if (current.size() > 3 && current.back() == current.front()) current.pop_back();
    if (current.empty()) return;
    geom::Component c;
    c.closed = true;
    c.vertices.resize(static_cast<long>(current.size()), 3);
    for (size_t i = 0; i < current.size(); ++i)
      for (int d = 0; d < 3; ++d) c.vertices(static_cast<long>(i), d) = current[i][d];
    link.components.push_back(std::move(c));
    current.clear();
  };
  std::istringstream in(text);
  std::string line;
  int number = 0;
  while (std::getline(in, line)) {
    ++number;
    const size_t hash = line.find('#');
    if (hash != std::string::npos) line.resize(hash);
    std::replace(line.begin(), line.end(), ',', ' ');
    std::vector<Token> fields;
    std::istringstream words(line);
    std::string w;
    while (words >> w) fields.push_back({w, number});
    if (fields.empty()) {
      finish();
      continue;
    }
    if (fields.size() != 3) {
      throw ParseError(
          name, number,
          fmt::format("expected 3 coordinates 'x y z', found {} fields", fields.size()));
    }
    std::array<double, 3> v{};
    for (int d = 0; d < 3; ++d) v[d] = parse_finite(fields[d], name, "a coordinate");
    current.push_back(v);
  }
  finish();
  if (link.components.empty())
    throw ParseError(name, std::max(number, 1), "expected vertices 'x y z', found none");
  return link;
}

std::string write_tsv(const geom::Link& link) {
  std::string out;
  for (int k = 0; k < link.component_count(); ++k) {
    if (k > 0) out += "\n";
    const auto& c = link.components[k];
    for (int i = 0; i < c.vertex_count(); ++i)
      out += fmt::format("{:.17g}\t{:.17g}\t{:.17g}\n", c.vertices(i, 0), c.vertices(i, 1),
                         c.vertices(i, 2));
  }
  return out;
}

}  // namespace taut::io
