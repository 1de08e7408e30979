#include "taut/topology/pd_code.hpp"

#include <fmt/format.h>

#include <cctype>
#include <cstdint>
#include <map>
#include <nlohmann/json.hpp>
#include <numeric>
#include <sstream>

#include "taut/io/parse_error.hpp"

namespace taut::topology {
namespace {

using io::ParseError;

std::string trim(const std::string& s) {
  std::size_t a = 0, b = s.size();
  while (a < b && std::isspace(static_cast<unsigned char>(s[a]))) ++a;
  while (b > a && std::isspace(static_cast<unsigned char>(s[b - 1]))) --b;
  return s.substr(a, b - a);
}

int line_at(const std::string& text, std::size_t pos) {
  return 1 + static_cast<int>(std::count(text.begin(), text.begin() + static_cast<long>(pos), '\n'));
}

bool is_knottheory(const std::string& t) {
  return t.find("X[") != std::string::npos || t.find("PD[") != std::string::npos ||
         t.find("Loop[") != std::string::npos;
}

// PD[X[1, 4, 2, 5], ...] and Loop[1]: every X[...] with its line.
PdCode parse_knottheory(const std::string& text, const std::string& source) {
  PdCode code;
  for (std::size_t pos = 0; pos < text.size();) {
    const std::size_t x = text.find("X[", pos);
    const std::size_t loop = text.find("Loop[", pos);
    const std::size_t next = std::min(x, loop);
    if (next == std::string::npos) break;
    const std::size_t open = text.find('[', next);
    const std::size_t close = text.find(']', open);
    const int line = line_at(text, next);
    if (close == std::string::npos)
      throw ParseError(source, line, "expected ']' to close " + text.substr(next, open - next + 1));
    const std::string inside = text.substr(open + 1, close - open - 1);
    if (next == loop) {
      ++code.loops;
    } else {
      std::vector<io::Token> tokens;
      std::stringstream ss(inside);
      for (std::string item; std::getline(ss, item, ',');) tokens.push_back({trim(item), line});
      if (tokens.size() != 4)
        throw ParseError(source, line,
                         fmt::format("expected 4 edge labels in X[...], found {}", tokens.size()));
      PdCrossing c;
      c.line = line;
      for (int k = 0; k < 4; ++k)
        c.labels[k] = io::parse_integer(tokens[k], source, "an edge label", -1000000000L, 1000000000L);
      code.crossings.push_back(c);
    }
    pos = close + 1;
  }
  return code;
}

// [[1,5,2,4],[3,1,4,6],...]: nlohmann reads the nesting; we check the shape.
PdCode parse_bracketed(const std::string& text, const std::string& source) {
  nlohmann::json j;
  try {
    j = nlohmann::json::parse(text);
  } catch (const nlohmann::json::parse_error& e) {
    throw ParseError(source, 0,
                     fmt::format("expected a PD code [[a,b,c,d], ...] (byte {}: {})", e.byte,
                                 "not a bracketed list of integers"));
  } catch (const nlohmann::json::exception&) {  // a number beyond double's range (1e999)
    throw ParseError(source, 0, "expected a PD code [[a,b,c,d], ...] of integer edge labels, found a number out of range");
  }
  if (!j.is_array()) throw ParseError(source, 0, "expected a PD code [[a,b,c,d], ...]");
  PdCode code;
  for (std::size_t k = 0; k < j.size(); ++k) {
    const auto& x = j[k];
    const bool with_hand = x.is_array() && x.size() == 5;
    if (!x.is_array() || (x.size() != 4 && !with_hand))
      throw ParseError(source, 0,
                       fmt::format("crossing {}: expected 4 edge labels [a,b,c,d], found {}", k + 1,
                                   x.dump()));
    PdCrossing c;
    c.line = 0;
    for (int s = 0; s < 4; ++s) {
      if (!x[s].is_number_integer() || (x[s].is_number_unsigned() && x[s].get<std::uint64_t>() > 1000000000u) ||
          x[s].get<long>() < -1000000000L || x[s].get<long>() > 1000000000L)
        throw ParseError(source, 0,
                         fmt::format("crossing {}: expected integer edge labels between -1000000000 and 1000000000, found {}",
                                     k + 1, x.dump()));
      c.labels[s] = x[s].get<long>();
    }
    if (with_hand) {
      if (!x[4].is_number_integer() || (x[4].get<long>() != 1 && x[4].get<long>() != -1))
        throw ParseError(source, 0,
                         fmt::format("crossing {}: expected handedness +1 or -1, found {}", k + 1,
                                     x[4].dump()));
      c.handedness = static_cast<int>(x[4].get<long>());
    }
    code.crossings.push_back(c);
  }
  if (code.crossings.empty()) code.loops = 1;  // "[]" is the crossing-free unknot
  return code;
}

// One crossing per line: a b c d [hand], '#' comments.
PdCode parse_rows(const std::string& text, const std::string& source) {
  PdCode code;
  std::stringstream in(text);
  int line = 0;
  for (std::string row; std::getline(in, row);) {
    ++line;
    row = row.substr(0, row.find('#'));
    std::stringstream ss(row);
    std::vector<io::Token> tokens;
    for (std::string t; ss >> t;) tokens.push_back({t, line});
    if (tokens.empty()) continue;
    if (tokens.size() != 4 && tokens.size() != 5)
      throw ParseError(source, line,
                       fmt::format("expected 4 edge labels and an optional handedness, found {} "
                                   "fields",
                                   tokens.size()));
    PdCrossing c;
    c.line = line;
    for (int k = 0; k < 4; ++k)
      c.labels[k] = io::parse_integer(tokens[k], source, "an edge label", -1000000000L, 1000000000L);
    if (tokens.size() == 5) {
      const long h = io::parse_integer(tokens[4], source, "handedness +1 or -1", -1, 1);
      if (h == 0) throw ParseError(source, line, "expected handedness +1 or -1, found '0'");
      c.handedness = static_cast<int>(h);
    }
    code.crossings.push_back(c);
  }
  if (code.crossings.empty()) throw ParseError(source, 0, "expected a PD code, found no crossings");
  return code;
}

std::string where(const PdCode& code, int x) {
  const PdCrossing& c = code.crossings[x];
  return fmt::format("crossing {} [{},{},{},{}]", x + 1, c.labels[0], c.labels[1], c.labels[2],
                     c.labels[3]);
}

// Darts are (crossing, slot) = 4x + s. Directions: +1 the edge leaves the crossing there (tail),
// -1 it arrives (head), 0 not yet known.
struct Darts {
  std::vector<int> partner;
  std::vector<int> direction;
};

Darts pair_darts(const PdCode& code, const std::string& source) {
  const int n = static_cast<int>(code.crossings.size());
  std::map<long, std::vector<int>> by_label;
  for (int x = 0; x < n; ++x)
    for (int s = 0; s < 4; ++s) by_label[code.crossings[x].labels[s]].push_back(4 * x + s);
  Darts d{std::vector<int>(4 * n, -1), std::vector<int>(4 * n, 0)};
  for (const auto& [label, darts] : by_label) {
    if (darts.size() != 2) {
      const int x = darts.front() / 4;
      throw ParseError(source, code.crossings[x].line,
                       fmt::format("{}: edge label {} occurs {} time{}; every edge label must "
                                   "occur exactly twice",
                                   where(code, x), label, darts.size(),
                                   darts.size() == 1 ? "" : "s"));
    }
    d.partner[darts[0]] = darts[1];
    d.partner[darts[1]] = darts[0];
  }
  return d;
}

// Sets a dart's direction and propagates along edges and through over-passes.
void orient(const PdCode& code, const std::string& source, Darts& d, int dart, int dir) {
  std::vector<std::pair<int, int>> stack{{dart, dir}};
  while (!stack.empty()) {
    const auto [k, v] = stack.back();
    stack.pop_back();
    if (d.direction[k] == v) continue;
    if (d.direction[k] == -v) {
      const int x = k / 4;
      throw ParseError(source, code.crossings[x].line,
                       fmt::format("{}: the strand directions disagree (an edge would enter or "
                                   "leave a crossing at both ends)",
                                   where(code, x)));
    }
    d.direction[k] = v;
    stack.emplace_back(d.partner[k], -v);
    const int x = k / 4, s = k % 4;
    stack.emplace_back(4 * x + (s + 2) % 4, -v);
  }
}

void orient_all(const PdCode& code, const std::string& source, Darts& d) {
  const int n = static_cast<int>(code.crossings.size());
  for (int x = 0; x < n; ++x) {
    orient(code, source, d, 4 * x + 0, -1);
    if (const auto& h = code.crossings[x].handedness) orient(code, source, d, 4 * x + 1, *h);
  }
  // Strands that pass over everywhere: KnotTheory's label rule.
  for (int x = 0; x < n; ++x) {
    if (d.direction[4 * x + 1] != 0) continue;
    const long j = code.crossings[x].labels[1], l = code.crossings[x].labels[3];
    orient(code, source, d, 4 * x + 1, (j == l + 1 || l > j + 1) ? 1 : -1);
  }
}

void check_planar(const PdCode& code, const std::string& source, const Darts& d) {
  const int n = static_cast<int>(code.crossings.size());
  std::vector<int> root(n);
  std::iota(root.begin(), root.end(), 0);
  auto find = [&](int a) {
    while (root[a] != a) a = root[a] = root[root[a]];
    return a;
  };
  for (int k = 0; k < 4 * n; ++k) root[find(k / 4)] = find(d.partner[k] / 4);
  int pieces = 0;
  for (int x = 0; x < n; ++x) pieces += find(x) == x;
  std::vector<char> seen(4 * n, 0);
  int faces = 0;
  for (int k = 0; k < 4 * n; ++k) {
    if (seen[k]) continue;
    ++faces;
    for (int e = k; !seen[e];) {
      seen[e] = 1;
      const int other = d.partner[e];
      e = 4 * (other / 4) + (other % 4 + 1) % 4;
    }
  }
  if (faces != n + 2 * pieces)
    throw ParseError(source, 0,
                     fmt::format("the PD code is not planar: {} crossings in {} connected "
                                 "piece{} bound {} faces, a diagram on the sphere has {} (are the "
                                 "labels of each crossing in counter-clockwise order?)",
                                 n, pieces, pieces == 1 ? "" : "s", faces, n + 2 * pieces));
}

}  // namespace

bool looks_like_pd_code(const std::string& text) {
  const std::string t = trim(text);
  if (t.rfind("pd:", 0) == 0 || is_knottheory(t)) return true;
  if (!t.empty() && t.front() == '[') return true;
  std::stringstream in(t);
  int rows = 0;
  for (std::string row; std::getline(in, row);) {
    row = trim(row.substr(0, row.find('#')));
    if (row.empty()) continue;
    std::stringstream ss(row);
    int fields = 0;
    for (std::string f; ss >> f; ++fields) {
      std::size_t used = 0;
      try {
        std::stol(f, &used);
      } catch (const std::exception&) {
        return false;
      }
      if (used != f.size()) return false;
    }
    if (fields != 4 && fields != 5) return false;
    ++rows;
  }
  return rows > 0;
}

PdCode parse_pd_code(const std::string& text, const std::string& source) {
  std::string t = trim(text);
  if (t.rfind("pd:", 0) == 0) t = trim(t.substr(3));
  if (t.empty()) throw ParseError(source, 0, "expected a PD code, found nothing");
  if (is_knottheory(t)) return parse_knottheory(text, source);
  if (t.front() == '[') return parse_bracketed(t, source);
  return parse_rows(text, source);
}

Diagram diagram_from_pd(const PdCode& code, const std::string& source) {
  const int n = static_cast<int>(code.crossings.size());
  Diagram diagram;
  if (n > 0) {
    Darts d = pair_darts(code, source);
    orient_all(code, source, d);
    check_planar(code, source, d);
    diagram.signs.resize(n);
    for (int x = 0; x < n; ++x) {
      diagram.signs[x] = d.direction[4 * x + 1] > 0 ? 1 : -1;
      if (const auto& h = code.crossings[x].handedness; h && *h != diagram.signs[x])
        throw ParseError(source, code.crossings[x].line,
                         fmt::format("{}: handedness {} disagrees with the strand directions",
                                     where(code, x), *h));
    }
    std::vector<char> used(4 * n, 0);
    for (int start = 0; start < 4 * n; ++start) {
      if (used[start] || d.direction[start] != 1) continue;
      std::vector<Pass> seq;
      for (int tail = start; !used[tail];) {
        used[tail] = 1;
        const int head = d.partner[tail];
        const int x = head / 4, s = head % 4;
        seq.push_back({x, s % 2 == 1});
        tail = 4 * x + (s + 2) % 4;
      }
      diagram.components.push_back(std::move(seq));
    }
  }
  for (int k = 0; k < code.loops; ++k) diagram.components.emplace_back();
  validate_diagram(diagram);
  return diagram;
}

}  // namespace taut::topology
