#include "taut/topology/identify.hpp"

#include <algorithm>
#include <map>
#include <stdexcept>

#include <fmt/format.h>

#include "taut/topology/alexander.hpp"
#include "taut/topology/homfly.hpp"
#include "taut/topology/jones.hpp"

namespace taut::topology {
namespace {

std::vector<int> sorted(std::vector<int> v) {
  std::sort(v.begin(), v.end());
  return v;
}

std::vector<int> negated(std::vector<int> v) {
  for (int& x : v) x = -x;
  return v;
}

// Per table name, which chiralities matched.
struct Matches {
  bool as_is = false, mirrored = false;
  const TableEntry* entry = nullptr;
};

void match(const Identification& id, const InvariantTable& table, Identification& out) {
  const Laurent2 mirror_p = homfly_mirror(id.homfly);
  const std::vector<int> lk = sorted(id.linking_numbers);
  const std::vector<int> lk_mirror = sorted(negated(id.linking_numbers));
  std::map<std::string, Matches> found;
  std::vector<std::string> order;
  for (const TableEntry& e : table.entries) {
    if (e.components != id.components || e.crossings > id.crossings) continue;
    const std::vector<int> elk = sorted(e.linking_numbers);
    bool as_is = false, mirrored = false;
    if (id.homfly_known) {
      as_is = e.homfly == id.homfly && elk == lk;
      mirrored = e.homfly == mirror_p && elk == lk_mirror;
    } else if (e.alexander == id.alexander && id.jones_known) {
      // Alexander and Jones (the bracket's): Jones sees chirality, V(t^-1) for the mirror.
      const Laurent v = jones_from_homfly(e.homfly);
      as_is = v == id.jones && (elk == lk || elk == lk_mirror);
      mirrored = v.inverted() == id.jones && (elk == lk || elk == lk_mirror);
    } else if (e.alexander == id.alexander) {
      // The Alexander polynomial does not see chirality: both, so the mirror stays unknown.
      as_is = elk == lk || elk == lk_mirror;
      mirrored = as_is;
    }
    if (!as_is && !mirrored) continue;
    auto [it, inserted] = found.try_emplace(e.name);
    if (inserted) order.push_back(e.name);
    it->second.as_is |= as_is;
    it->second.mirrored |= mirrored;
    it->second.entry = &e;
  }
  for (const std::string& name : order) {
    const Matches& m = found[name];
    Candidate c{m.entry->display_name(), name, m.entry->crossings, std::nullopt};
    if (m.as_is != m.mirrored) c.mirror = m.mirrored;
    out.candidates.push_back(c);
  }
  if (out.candidates.size() == 1) {
    out.type = out.candidates.front().name;
    out.mirror = out.candidates.front().mirror;
  }
}

// A prime factor of a composite knot: a table knot, perhaps mirrored ("3_1*").
struct Factor {
  const TableEntry* entry = nullptr;
  std::string name;
  Laurent2 homfly;
};

struct Factorization {
  std::vector<std::string> names;
  int crossings = 0;
};

// Every multiset of `count` factors from primes[from..] whose product with `so_far` is `target`
// (the polynomial of a connected sum is the product of its summands'; so is the determinant,
// which prunes the search), within `crossings_left` crossings.
void factorizations(const Laurent2& target, std::int64_t determinant_left, int crossings_left, int count,
                    size_t from, const Laurent2& so_far, const std::vector<Factor>& primes,
                    Factorization& partial, std::vector<Factorization>& out) {
  for (size_t i = from; i < primes.size(); ++i) {
    const Factor& f = primes[i];
    const std::int64_t d = std::llabs(f.entry->determinant);
    if (f.entry->crossings > crossings_left || d == 0 || determinant_left % d != 0) continue;
    const Laurent2 product = so_far * f.homfly;
    partial.names.push_back(f.name);
    partial.crossings += f.entry->crossings;
    if (count == 1) {
      if (determinant_left == d && product == target) out.push_back(partial);
    } else {
      factorizations(target, determinant_left / d, crossings_left - f.entry->crossings, count - 1, i, product,
                     primes, partial, out);
    }
    partial.names.pop_back();
    partial.crossings -= f.entry->crossings;
  }
}

// A knot no table type matches may be a connected sum of two or three table knots: named by its
// prime factors ("3_1 # 3_1*", a star marking a mirrored chiral factor) where the HOMFLY-PT
// polynomial allows one factorization, the factorizations listed as candidates where it allows
// several.
void match_composite(Identification& id, const InvariantTable& table) {
  if (id.components != 1 || !id.homfly_known || id.crossings < 6) return;
  std::vector<Factor> primes;
  for (const TableEntry& e : table.entries) {
    if (e.components != 1 || e.crossings < 3 || e.crossings > id.crossings - 3) continue;
    primes.push_back({&e, e.display_name(), e.homfly});
    const Laurent2 mirrored = homfly_mirror(e.homfly);
    if (mirrored != e.homfly) primes.push_back({&e, e.display_name() + "*", mirrored});
  }
  std::vector<Factorization> found;
  Factorization partial;
  for (int factors = 2; factors <= 3 && found.empty(); ++factors)
    factorizations(id.homfly, std::llabs(id.determinant), id.crossings, factors, 0, Laurent2::monomial(1, 0, 0),
                   primes, partial, found);
  for (auto& f : found) {
    std::sort(f.names.begin(), f.names.end());
    std::string name;
    for (const auto& part : f.names) name += (name.empty() ? "" : " # ") + part;
    const bool seen = std::any_of(id.candidates.begin(), id.candidates.end(),
                                  [&](const Candidate& c) { return c.name == name; });
    if (!seen) id.candidates.push_back({name, name, f.crossings, std::nullopt});
  }
  if (id.candidates.size() == 1) id.type = id.candidates.front().name;
}

}  // namespace

Identification identify(const Diagram& input, const IdentifyOptions& options,
                        const InvariantTable& table) {
  Identification id;
  id.projected_crossings = input.crossing_count();
  id.diagram = simplify(input, &id.moves);
  const Diagram& d = id.diagram;
  id.components = d.component_count();
  id.crossings = d.crossing_count();
  id.alexander = alexander_polynomial(d);
  id.determinant = knot_determinant(id.alexander);
  if (auto p = homfly_polynomial_limited(d, options.homfly, &id.homfly_error)) {
    id.homfly = *p;
    id.jones = jones_from_homfly(id.homfly);
  } else {
    id.homfly_known = false;
    if (auto v = jones_polynomial(d, 200'000, &id.jones_error))
      id.jones = *v;
    else
      id.jones_known = false;
  }
  id.linking_numbers = linking_numbers(d);
  id.pd = to_pd_string(d);
  match(id, table, id);
  if (id.candidates.empty()) match_composite(id, table);
  return id;
}

void IdentifyOptions::validate() const {
  projection.validate();
  homfly.validate();
  if (directions < 1 || directions > 1000)
    throw std::invalid_argument("IdentifyOptions.directions must be in [1, 1000]");
  if (max_directions < directions || max_directions > 100000)
    throw std::invalid_argument("IdentifyOptions.max_directions must be in [directions, 100000]");
}

std::string IdentifyOptions::to_string() const {
  return fmt::format("{} directions={} max_directions={} {}", projection.to_string(), directions,
                     max_directions, homfly.to_string());
}

bool crossing_numbers_differ(const Identification& id) {
  for (const Candidate& c : id.candidates)
    if (c.crossings != id.candidates.front().crossings) return true;
  return false;
}

Identification identify(const geom::Link& link, const IdentifyOptions& options,
                        const InvariantTable& table) {
  options.validate();
  Diagram best;
  int best_crossings = -1, projected = 0;
  ProjectionOptions p = options.projection;
  auto try_next = [&] {
    const Diagram d = project(link, p).diagram;
    p.seed += 1;
    const int n = simplify(d).crossing_count();
    if (best_crossings >= 0 && n >= best_crossings) return false;
    best = d;
    best_crossings = n;
    projected = d.crossing_count();
    return true;
  };
  for (int k = 0; k < options.directions; ++k) try_next();
  Identification id = identify(best, options, table);
  id.projected_crossings = projected;
  for (int k = options.directions; k < options.max_directions && crossing_numbers_differ(id); ++k) {
    if (!try_next()) continue;
    id = identify(best, options, table);  // its candidates are those the smaller diagram allows
    id.projected_crossings = projected;
  }
  return id;
}

bool same_type(const Identification& a, const Identification& b) {
  // An isotopy keeps every invariant exactly (with the components' directions and order).
  const bool homfly_agrees = !a.homfly_known || !b.homfly_known || a.homfly == b.homfly;
  return a.components == b.components && homfly_agrees && a.alexander == b.alexander &&
         a.linking_numbers == b.linking_numbers;
}

std::string describe(const Identification& id) {
  if (id.type) return *id.type + (id.mirror == true ? " (mirror)" : "");
  if (id.candidates.empty()) return "unknown";
  std::string s = "one of ";
  for (std::size_t k = 0; k < id.candidates.size(); ++k)
    s += (k ? ", " : "") + id.candidates[k].name;
  return s;
}

}  // namespace taut::topology
