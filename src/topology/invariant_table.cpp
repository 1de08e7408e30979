#include "taut/topology/invariant_table.hpp"

#include <fmt/format.h>

#include <map>
#include <sstream>

#include "taut/io/parse_error.hpp"

namespace taut::topology {

extern const char* const kInvariantTableTsv;  // generated from data/invariants.tsv

namespace {

constexpr const char* kHeader =
    "name\talias\tcomponents\tcrossings\torientation\thomfly\talexander\tdeterminant\tlinking";

std::vector<std::string> split_tabs(const std::string& line) {
  std::vector<std::string> out;
  std::size_t start = 0;
  for (std::size_t k = 0; k <= line.size(); ++k)
    if (k == line.size() || line[k] == '\t') {
      out.push_back(line.substr(start, k - start));
      start = k + 1;
    }
  return out;
}

std::string join_ints(const std::vector<int>& v) {
  std::string s;
  for (std::size_t k = 0; k < v.size(); ++k) {
    if (k) s += ',';
    s += std::to_string(v[k]);
  }
  return s.empty() ? "-" : s;
}

}  // namespace

std::string rolfsen_link_name(const std::string& name) {
  static const std::map<std::string, std::string> known{
      {"L2a1", "2^2_1"}, {"L4a1", "4^2_1"}, {"L5a1", "5^2_1"}, {"L6a4", "6^3_2"}};
  const auto it = known.find(name);
  return it == known.end() ? std::string() : it->second;
}

std::string InvariantTable::to_tsv() const {
  std::string out = std::string(kHeader) + "\n";
  for (const TableEntry& e : entries)
    out += fmt::format("{}\t{}\t{}\t{}\t{}\t{}\t{}\t{}\t{}\n", e.name, e.alias.empty() ? "-" : e.alias,
                       e.components, e.crossings, e.orientation, e.homfly.to_string(),
                       e.alexander.to_string("t"), e.determinant, join_ints(e.linking_numbers));
  return out;
}

InvariantTable InvariantTable::parse(const std::string& text, const std::string& source) {
  InvariantTable table;
  std::stringstream in(text);
  std::string line;
  int number = 0;
  while (std::getline(in, line)) {
    ++number;
    if (number == 1) {
      if (line != kHeader) throw io::ParseError(source, 1, "expected the invariant table header");
      continue;
    }
    if (line.empty()) continue;
    const auto f = split_tabs(line);
    if (f.size() != 9)
      throw io::ParseError(source, number, fmt::format("expected 9 tab-separated fields, found {}", f.size()));
    try {
      TableEntry e;
      e.name = f[0];
      e.alias = f[1] == "-" ? "" : f[1];
      e.components = std::stoi(f[2]);
      e.crossings = std::stoi(f[3]);
      e.orientation = std::stoi(f[4]);
      e.homfly = parse_laurent2(f[5]);
      e.alexander = parse_laurent(f[6], "t");
      e.determinant = std::stoll(f[7]);
      if (f[8] != "-") {
        std::stringstream ls(f[8]);
        for (std::string item; std::getline(ls, item, ',');) e.linking_numbers.push_back(std::stoi(item));
      }
      table.entries.push_back(std::move(e));
    } catch (const std::exception& ex) {
      throw io::ParseError(source, number, ex.what());
    }
  }
  return table;
}

const InvariantTable& InvariantTable::builtin() {
  static const InvariantTable table = parse(kInvariantTableTsv, "data/invariants.tsv");
  return table;
}

}  // namespace taut::topology
