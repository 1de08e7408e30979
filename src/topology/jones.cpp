#include "taut/topology/jones.hpp"

#include <fmt/format.h>

#include <algorithm>
#include <limits>
#include <map>
#include <set>
#include <utility>
#include <vector>

namespace taut::topology {
namespace {

// The open edges of the part added so far, paired by the arcs of one smoothing: sorted pairs
// (a, b) with a < b, each open edge in exactly one pair.
using Pairing = std::vector<std::pair<int, int>>;

// Joins the arcs x and y of a smoothed crossing to a pairing. Every edge label occurs twice in
// the whole diagram, so in the arcs here an edge met twice is interior: the arcs through it are
// one. What remains are paths between open edges (the new pairing) and closed loops (counted).
Pairing joined(const Pairing& p, std::pair<int, int> x, std::pair<int, int> y, int& loops) {
  std::vector<std::pair<int, int>> arcs(p.begin(), p.end());
  arcs.push_back(x);
  arcs.push_back(y);
  std::map<int, std::vector<size_t>> at;  // label -> the arcs ending there (one arc twice: a kink)
  for (size_t i = 0; i < arcs.size(); ++i) {
    at[arcs[i].first].push_back(i);
    at[arcs[i].second].push_back(i);
  }
  std::vector<bool> seen(arcs.size(), false);
  const auto other_end = [&](size_t arc, int from) { return arcs[arc].first == from ? arcs[arc].second : arcs[arc].first; };
  const auto next_arc = [&](size_t arc, int label) {
    const auto& v = at[label];
    return v.size() < 2 ? arcs.size() : (v[0] == arc ? v[1] : v[0]);
  };
  Pairing out;
  for (const auto& [label, ends] : at) {
    if (ends.size() != 1 || seen[ends[0]]) continue;
    int end = label;
    for (size_t arc = ends[0]; arc < arcs.size() && !seen[arc]; arc = next_arc(arc, end)) {
      seen[arc] = true;
      end = other_end(arc, end);
    }
    out.emplace_back(std::min(label, end), std::max(label, end));
  }
  for (size_t i = 0; i < arcs.size(); ++i) {
    if (seen[i]) continue;
    ++loops;
    int label = arcs[i].first;
    for (size_t arc = i; arc < arcs.size() && !seen[arc]; arc = next_arc(arc, label)) {
      seen[arc] = true;
      label = other_end(arc, label);
    }
  }
  std::sort(out.begin(), out.end());
  return out;
}

// The loop value d = -A^2 - A^-2, to a power.
Laurent loop_power(int n) {
  Laurent d = Laurent::monomial(-1, 2) + Laurent::monomial(-1, -2), out = Laurent::monomial(1, 0);
  for (int k = 0; k < n; ++k) out = out * d;
  return out;
}

// An order of the crossings that keeps few edges open: from a start crossing, each next the one
// with most edges open (ties: most edges shared with the last one added). Returns the order and
// the most edges open at once.
std::pair<std::vector<size_t>, size_t> sweep(const std::vector<std::array<int, 4>>& xs, size_t start) {
  std::vector<bool> used(xs.size(), false);
  std::set<int> open;
  std::vector<size_t> order;
  size_t widest = 0;
  for (size_t c = start; order.size() < xs.size();) {
    order.push_back(c);
    used[c] = true;
    for (const int e : xs[c])
      if (!open.erase(e)) open.insert(e);
    widest = std::max(widest, open.size());
    const std::set<int> last(xs[c].begin(), xs[c].end());
    std::pair<int, int> best_key{-1, -1};
    for (size_t i = 0; i < xs.size(); ++i) {
      if (used[i]) continue;
      std::pair<int, int> key{0, 0};
      for (const int e : xs[i]) {
        key.first += open.count(e) > 0;
        key.second += last.count(e) > 0;
      }
      if (key > best_key) {
        best_key = key;
        c = i;
      }
    }
  }
  return {order, widest};
}

// The narrowest of the sweeps from a few start crossings spread over the diagram.
std::vector<size_t> crossing_order(const std::vector<std::array<int, 4>>& xs) {
  std::vector<size_t> best;
  size_t best_width = std::numeric_limits<size_t>::max();
  const size_t starts = std::min<size_t>(xs.size(), 8);
  for (size_t k = 0; k < starts; ++k) {
    auto [order, width] = sweep(xs, k * xs.size() / starts);
    if (width < best_width) {
      best_width = width;
      best = std::move(order);
    }
  }
  return best;
}

}  // namespace

std::optional<Laurent> jones_polynomial(const Diagram& d, std::size_t max_states, std::string* error) {
  const auto xs = pd_crossings(d);
  std::map<Pairing, Laurent> states = {{Pairing{}, Laurent::monomial(1, 0)}};
  std::set<int> open;
  const std::vector<size_t> order = crossing_order(xs);
  for (size_t step = 0; step < xs.size(); ++step) {
    const size_t c = order[step];
    const auto& [i, j, k, l] = xs[c];
    for (const int e : xs[c])
      if (!open.erase(e)) open.insert(e);
    std::map<Pairing, Laurent> next;
    for (const auto& [pairing, poly] : states) {
      int loops = 0;
      const Pairing a = joined(pairing, {std::min(i, j), std::max(i, j)}, {std::min(k, l), std::max(k, l)}, loops);
      next[a] += poly * Laurent::monomial(1, 1) * loop_power(loops);
      loops = 0;
      const Pairing b = joined(pairing, {std::min(i, l), std::max(i, l)}, {std::min(j, k), std::max(j, k)}, loops);
      next[b] += poly * Laurent::monomial(1, -1) * loop_power(loops);
    }
    std::erase_if(next, [](const auto& kv) { return kv.second.is_zero(); });
    if (next.size() > max_states) {
      if (error)
        *error = fmt::format("the Kauffman bracket needs more than {} pairings at once ({} open edges after {} of {} "
                             "crossings)",
                             max_states, open.size(), step + 1, xs.size());
      return std::nullopt;
    }
    states = std::move(next);
  }
  // Every edge is interior now: one state, the empty pairing; its loops are counted. The bracket
  // of a diagram is normalised so that one circle is 1: divide out one loop, and each split
  // component without crossings is a further loop.
  Laurent bracket = states.count(Pairing{}) ? states[Pairing{}] : Laurent();
  int free_circles = 0;
  for (const auto& component : d.components) free_circles += component.empty();
  if (xs.empty()) {
    bracket = loop_power(free_circles - 1);
  } else {
    // The closed loops were multiplied in as d each; one of them is the normalisation's circle:
    // divide exactly by d, i.e. bracket * A^2 = -(A^4 + 1) q, from the top term down.
    Laurent q;
    Laurent num = bracket.shifted(2);
    const int lowest = num.is_zero() ? 0 : num.min_exponent();
    while (!num.is_zero()) {
      const int top = num.max_exponent();
      if (top < lowest + 4) {
        if (error) *error = "the Kauffman bracket is not divisible by the loop value";
        return std::nullopt;
      }
      const std::int64_t c = num.coefficient(top);
      q.add(top - 4, -c);  // -(A^4 + 1) (-c A^(top-4)) = c A^top + c A^(top-4)
      num -= Laurent::monomial(c, top) + Laurent::monomial(c, top - 4);
    }
    bracket = q * loop_power(free_circles);
  }
  // V = (-A^3)^-w <K>, A = t^(-1/4): A^e is t^(-e/4), in doubled exponents s^(-e/2).
  const int w = writhe(d);
  const Laurent factor = Laurent::monomial((w % 2 == 0) ? 1 : -1, -3 * w);
  const Laurent normalised = bracket * factor;
  Laurent out;
  for (const auto& [e, c] : normalised.terms()) {
    if (e % 2 != 0) {
      if (error) *error = "the Kauffman bracket has odd powers of A";
      return std::nullopt;
    }
    out.add(-e / 2, c);
  }
  return out;
}

}  // namespace taut::topology
