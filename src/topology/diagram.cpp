#include "taut/topology/diagram.hpp"

#include <fmt/format.h>

#include <algorithm>
#include <array>
#include <stdexcept>

namespace taut::topology {

void validate_diagram(const Diagram& d) {
  std::vector<int> over(d.signs.size(), 0), under(d.signs.size(), 0);
  for (int c = 0; c < d.component_count(); ++c) {
    for (const Pass& p : d.components[c]) {
      if (p.crossing < 0 || p.crossing >= d.crossing_count())
        throw std::invalid_argument(
            fmt::format("diagram: component {} passes crossing {}, which does not exist", c,
                        p.crossing));
      ++(p.over ? over : under)[p.crossing];
    }
  }
  for (int x = 0; x < d.crossing_count(); ++x) {
    if (over[x] != 1 || under[x] != 1)
      throw std::invalid_argument(fmt::format(
          "diagram: crossing {} is passed {} times over and {} times under (expected once each)",
          x, over[x], under[x]));
    if (d.signs[x] != 1 && d.signs[x] != -1)
      throw std::invalid_argument(
          fmt::format("diagram: crossing {} has sign {} (expected +1 or -1)", x, d.signs[x]));
  }
}

Diagram mirror(const Diagram& d) {
  Diagram m = d;
  for (auto& comp : m.components)
    for (Pass& p : comp) p.over = !p.over;
  for (int& s : m.signs) s = -s;
  return m;
}

std::vector<std::pair<int, int>> crossing_components(const Diagram& d) {
  std::vector<std::pair<int, int>> owner(d.signs.size(), {-1, -1});
  for (int c = 0; c < d.component_count(); ++c)
    for (const Pass& p : d.components[c]) (p.over ? owner[p.crossing].first : owner[p.crossing].second) = c;
  return owner;
}

Diagram reverse_component(const Diagram& d, int c) {
  if (c < 0 || c >= d.component_count())
    throw std::invalid_argument(fmt::format("reverse_component: no component {}", c));
  Diagram r = d;
  std::vector<Pass>& seq = r.components[c];
  std::reverse(seq.begin(), seq.end());
  const auto owner = crossing_components(d);
  for (int x = 0; x < d.crossing_count(); ++x)
    if ((owner[x].first == c) != (owner[x].second == c)) r.signs[x] = -r.signs[x];
  return r;
}

std::vector<int> linking_numbers(const Diagram& d) {
  const int n = d.component_count();
  std::vector<int> twice(static_cast<std::size_t>(n) * n, 0);
  const auto owner = crossing_components(d);
  for (int x = 0; x < d.crossing_count(); ++x) {
    const auto [a, b] = owner[x];
    if (a != b) {
      twice[std::min(a, b) * n + std::max(a, b)] += d.signs[x];
    }
  }
  std::vector<int> lk;
  for (int i = 0; i < n; ++i)
    for (int j = i + 1; j < n; ++j) lk.push_back(twice[i * n + j] / 2);
  return lk;
}

int writhe(const Diagram& d) {
  int w = 0;
  for (int s : d.signs) w += s;
  return w;
}

std::vector<std::array<int, 4>> pd_crossings(const Diagram& d) {
  // Edge k of a component runs from pass k to pass k+1; label edges consecutively from 1.
  struct Ends {
    int in = 0, out = 0;
  };
  std::vector<Ends> over(d.signs.size()), under(d.signs.size());
  int label = 1;
  for (const auto& seq : d.components) {
    const int m = static_cast<int>(seq.size());
    const int first = label;
    for (int k = 0; k < m; ++k) {
      const int in = k == 0 ? first + m - 1 : first + k - 1;  // edge arriving at pass k
      const int out = first + k;
      Ends& e = (seq[k].over ? over : under)[seq[k].crossing];
      e.in = in;
      e.out = out;
    }
    label += m;
  }
  std::vector<std::array<int, 4>> out;
  for (int x = 0; x < d.crossing_count(); ++x)
    out.push_back(d.signs[x] > 0 ? std::array<int, 4>{under[x].in, over[x].out, under[x].out, over[x].in}
                                 : std::array<int, 4>{under[x].in, over[x].in, under[x].out, over[x].out});
  return out;
}

std::string to_pd_string(const Diagram& d) {
  std::string out = "[";
  bool first = true;
  for (const auto& pd : pd_crossings(d)) {
    out += fmt::format("{}[{},{},{},{}]", first ? "" : ",", pd[0], pd[1], pd[2], pd[3]);
    first = false;
  }
  return out + "]";
}

}  // namespace taut::topology
