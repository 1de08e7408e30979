#include "taut/topology/table_build.hpp"

#include <fmt/format.h>

#include <algorithm>
#include <cctype>
#include <filesystem>
#include <fstream>
#include <map>
#include <sstream>

#include "taut/io/curve_file.hpp"
#include "taut/io/parse_error.hpp"
#include "taut/topology/alexander.hpp"
#include "taut/topology/homfly.hpp"
#include "taut/topology/identify.hpp"
#include "taut/topology/pd_code.hpp"

namespace taut::topology {
namespace {

namespace fs = std::filesystem;

std::string read_text(const fs::path& path) {
  std::ifstream in(path, std::ios::binary);
  if (!in) throw io::ParseError(path.string(), 0, "cannot read the file");
  std::stringstream ss;
  ss << in.rdbuf();
  return ss.str();
}

// The list "Js = {a, b, ...}" split at top-level commas.
std::vector<std::string> jones_list(const std::string& text, const std::string& source) {
  const std::size_t start = text.find("Js = {");
  if (start == std::string::npos) throw io::ParseError(source, 0, "expected 'Js = {...}'");
  std::vector<std::string> out;
  int depth = 0;
  std::string current;
  for (std::size_t k = start + 6; k < text.size(); ++k) {
    const char c = text[k];
    if (c == '[' || c == '(') ++depth;
    if (c == ']' || c == ')') --depth;
    if (depth == 0 && (c == ',' || c == '}')) {
      out.push_back(current);
      current.clear();
      if (c == '}') return out;
      continue;
    }
    if (!std::isspace(static_cast<unsigned char>(c))) current += c;
  }
  throw io::ParseError(source, 0, "expected '}' to close the Jones list");
}

TableEntry make_entry(const std::string& name, int crossings, int orientation, const Diagram& d) {
  TableEntry e;
  e.name = name;
  e.alias = d.component_count() > 1 ? rolfsen_link_name(name) : "";
  e.components = d.component_count();
  e.crossings = crossings;
  e.orientation = orientation;
  e.homfly = homfly_polynomial(d);
  e.alexander = alexander_polynomial(d);
  e.determinant = knot_determinant(e.alexander);
  e.linking_numbers = linking_numbers(d);
  return e;
}

// Rows of every orientation class of one named code; checks its Jones polynomial.
void add_type(const NamedCode& nc, const std::string& jones_text, const std::string& source,
              InvariantTable& table, TableBuildReport& report) {
  const Diagram d = diagram_from_pd(parse_pd_code(nc.code, source + " " + nc.name), source + " " + nc.name);
  const int c = d.component_count();
  for (int mask = 0; mask < (1 << (c - 1)); ++mask) {
    Diagram o = d;
    for (int k = 1; k < c; ++k)
      if (mask & (1 << (k - 1))) o = reverse_component(o, k);
    table.entries.push_back(make_entry(nc.name, nc.crossings, mask, o));
    ++report.rows;
  }
  const Laurent jones = jones_from_homfly(table.entries[table.entries.size() - (1u << (c - 1))].homfly);
  const Laurent expected = parse_mathematica_polynomial(jones_text);
  if (jones == expected) {
    ++report.jones_checked;
  } else {
    report.problems.push_back(fmt::format("{}: Jones polynomial {} differs from the Atlas' {}", nc.name,
                                          jones.to_string("q", 2), expected.to_string("q", 2)));
  }
}

void add_family(const fs::path& pd_file, const fs::path& jones_file, const std::string& kind,
                InvariantTable& table, TableBuildReport& report) {
  const auto codes = named_pd_codes(read_text(pd_file), kind);
  const auto jones = jones_list(read_text(jones_file), jones_file.string());
  if (codes.size() != jones.size())
    throw io::ParseError(jones_file.string(), 0,
                         fmt::format("expected {} Jones polynomials (one per PD code), found {}",
                                     codes.size(), jones.size()));
  for (std::size_t k = 0; k < codes.size(); ++k) {
    add_type(codes[k], jones[k], pd_file.string(), table, report);
    ++(kind == "Knot" ? report.knots : report.links);
  }
}

// KnotInfo's PD codes must give the Atlas invariants of the same name (up to mirror image).
void check_knotinfo(const fs::path& csv, const InvariantTable& table, TableBuildReport& report) {
  std::stringstream in(read_text(csv));
  std::string line;
  std::getline(in, line);
  std::map<std::string, const TableEntry*> by_name;
  for (const auto& e : table.entries) by_name.emplace(e.name, &e);
  int number = 1;
  while (std::getline(in, line)) {
    ++number;
    std::vector<std::string> f;
    std::stringstream ss(line);
    for (std::string item; std::getline(ss, item, ',');) f.push_back(item);
    if (f.size() < 8 || f[7] == "?") continue;
    std::string pd = f[7];
    std::replace(pd.begin(), pd.end(), ';', ',');
    const std::string where = fmt::format("{}:{}", csv.string(), number);
    const auto it = by_name.find(f[0]);
    if (it == by_name.end()) {
      report.problems.push_back(where + ": " + f[0] + " is not in the Atlas table");
      continue;
    }
    const Laurent2 p = homfly_polynomial(diagram_from_pd(parse_pd_code(pd, where), where));
    if (p == it->second->homfly || p == homfly_mirror(it->second->homfly)) {
      ++report.knotinfo_checked;
    } else {
      report.problems.push_back(where + ": KnotInfo's PD code of " + f[0] + " has another HOMFLY-PT polynomial");
    }
  }
}

void check_curve(const fs::path& file, const std::string& expected, const InvariantTable& table,
                 TableBuildReport& report) {
  const Identification id = identify(io::read_curve_file(file.string()), IdentifyOptions{}, table);
  const bool found = std::any_of(id.candidates.begin(), id.candidates.end(),
                                 [&](const Candidate& c) { return c.name == expected; });
  if (found) {
    ++report.curves_checked;
  } else {
    report.problems.push_back(fmt::format("{}: identified as {}, expected {}", file.string(),
                                          describe(id), expected));
  }
}

void check_curves(const fs::path& data, const InvariantTable& table, TableBuildReport& report) {
  const fs::path sticks = data / "stick_knots_mit" / "mseq_knots_le10";
  if (fs::exists(sticks)) {
    std::vector<fs::path> files;
    for (const auto& entry : fs::directory_iterator(sticks)) files.push_back(entry.path());
    std::sort(files.begin(), files.end());
    for (const auto& f : files) check_curve(f, f.stem().string(), table, report);
  }
  const std::map<std::string, std::string> tight{
      {"3_1.tsv", "3_1"}, {"4_1.tsv", "4_1"}, {"5_1.tsv", "5_1"}, {"2_2_1.tsv", "2^2_1"}};
  for (const auto& [file, type] : tight)
    if (fs::exists(data / "tight_cc0" / file)) check_curve(data / "tight_cc0" / file, type, table, report);
}

}  // namespace

// "PD[Knot[3,1]]= PD[X[...], ...]" and "PD[Link[6,Alternating,4]]= ...", in file order.
std::vector<NamedCode> named_pd_codes(const std::string& text, const std::string& kind) {
  std::vector<NamedCode> out;
  const std::string marker = "PD[" + kind + "[";
  for (std::size_t pos = text.find(marker); pos != std::string::npos;) {
    const std::size_t args = pos + marker.size();
    const std::size_t close = text.find(']', args);
    const std::size_t next = text.find(marker, close);
    std::string inside = text.substr(args, close - args);
    inside.erase(std::remove(inside.begin(), inside.end(), ' '), inside.end());
    std::vector<std::string> parts;
    std::stringstream ss(inside);
    for (std::string p; std::getline(ss, p, ',');) parts.push_back(p);
    NamedCode c;
    c.crossings = std::stoi(parts.at(0));
    if (kind == "Knot") {
      c.name = fmt::format("{}_{}", parts.at(0), parts.at(1));
    } else {
      c.name = fmt::format("L{}{}{}", parts.at(0), parts.at(1) == "Alternating" ? "a" : "n", parts.at(2));
    }
    const std::size_t eq = text.find('=', close);
    c.code = text.substr(eq + 1, (next == std::string::npos ? text.size() : next) - eq - 1);
    const std::size_t end_marker = c.code.find("End[");
    if (end_marker != std::string::npos) c.code.resize(end_marker);
    out.push_back(std::move(c));
    pos = next;
  }
  return out;
}

Laurent parse_mathematica_polynomial(const std::string& raw) {
  std::string s;
  for (char c : raw)
    if (!std::isspace(static_cast<unsigned char>(c))) s += c;
  Laurent p;
  std::size_t i = 0;
  auto fail = [&](const std::string& what) {
    throw std::invalid_argument(fmt::format("'{}': expected {} at character {}", raw, what, i + 1));
  };
  auto integer = [&]() {
    const std::size_t start = i;
    if (i < s.size() && (s[i] == '-' || s[i] == '+')) ++i;
    while (i < s.size() && std::isdigit(static_cast<unsigned char>(s[i]))) ++i;
    if (i == start || !std::isdigit(static_cast<unsigned char>(s[i - 1]))) fail("an integer");
    return std::stoll(s.substr(start, i - start));
  };
  // q, q^k, q^(k), q^(k/2), Sqrt[q]: doubled exponent, or nothing (0, false).
  auto factor = [&](int& exponent) {
    if (s.compare(i, 7, "Sqrt[q]") == 0) {
      i += 7;
      exponent = 1;
      return true;
    }
    if (i < s.size() && s[i] == 'q') {
      ++i;
      exponent = 2;
      if (i < s.size() && s[i] == '^') {
        ++i;
        if (i < s.size() && s[i] == '(') {
          ++i;
          const long long num = integer();
          long long den = 1;
          if (i < s.size() && s[i] == '/') {
            ++i;
            den = integer();
          }
          if (i >= s.size() || s[i] != ')') fail("')'");
          ++i;
          if (den != 1 && den != 2) fail("an exponent in halves");
          exponent = static_cast<int>(num * 2 / den);
        } else {
          exponent = static_cast<int>(2 * integer());
        }
      }
      return true;
    }
    return false;
  };
  if (s.empty()) fail("a polynomial");
  while (i < s.size()) {
    long long sign = 1;
    if (s[i] == '+' || s[i] == '-') {
      sign = s[i] == '-' ? -1 : 1;
      ++i;
    } else if (i != 0) {
      fail("'+' or '-'");
    }
    const bool wrapped = i < s.size() && s[i] == '(';  // "-(1/Sqrt[q])"
    if (wrapped) ++i;
    long long coef = 1;
    if (i < s.size() && std::isdigit(static_cast<unsigned char>(s[i]))) {
      coef = integer();
      if (i < s.size() && s[i] == '*') ++i;
    }
    int exponent = 0;
    if (i < s.size() && s[i] == '/') {
      ++i;
      if (!factor(exponent)) fail("a power of q after '/'");
      exponent = -exponent;
    } else {
      factor(exponent);
    }
    if (wrapped) {
      if (i >= s.size() || s[i] != ')') fail("')'");
      ++i;
    }
    p.add(exponent, sign * coef);
  }
  return p;
}

InvariantTable build_invariant_table(const std::string& data_dir, TableBuildReport& report) {
  const fs::path data(data_dir);
  const fs::path atlas = data / "knot_atlas_gpl";
  InvariantTable table;
  add_family(atlas / "PD4Knots.m", atlas / "Jones4Knots.m", "Knot", table, report);
  for (int c = 2; c <= 3; ++c) {
    Diagram d;
    d.components.resize(c);
    const std::string name = fmt::format("0^{}_1", c);
    for (int mask = 0; mask < (1 << (c - 1)); ++mask) {
      TableEntry e = make_entry(name, 0, mask, d);
      e.alias.clear();
      table.entries.push_back(std::move(e));
      ++report.rows;
    }
  }
  add_family(atlas / "PD4Links.m", atlas / "Jones4Links.m", "Link", table, report);
  const fs::path knotinfo = data / "knotinfo_subset" / "knotinfo_le10.csv";
  if (fs::exists(knotinfo)) check_knotinfo(knotinfo, table, report);
  check_curves(data, table, report);
  return table;
}

}  // namespace taut::topology
