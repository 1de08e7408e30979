#include "taut/catalog/diagram_curve.hpp"

#include <Eigen/SparseLU>
#include <algorithm>
#include <cmath>
#include <map>
#include <numbers>
#include <sstream>
#include <stdexcept>

#include "taut/geom/resample.hpp"
#include "taut/topology/identify.hpp"
#include "taut/topology/projection.hpp"
#include "taut/topology/simplify.hpp"

namespace taut::catalog {
namespace {

using Vec3 = geom::Vec3;

// Darts of the 4-valent map: (crossing, position); positions 0..3 counter-clockwise.
struct Map {
  const topology::PdCode& code;
  std::map<long, std::vector<std::pair<int, int>>> where;  // label -> its two darts

  explicit Map(const topology::PdCode& c) : code(c) {
    for (int x = 0; x < static_cast<int>(c.crossings.size()); ++x)
      for (int i = 0; i < 4; ++i) where[c.crossings[x].labels[i]].push_back({x, i});
    for (const auto& [label, darts] : where)
      if (darts.size() != 2)
        throw std::invalid_argument("pd: label " + std::to_string(label) + " does not occur twice");
  }
  long label(std::pair<int, int> d) const { return code.crossings[d.first].labels[d.second]; }
  std::pair<int, int> other_end(std::pair<int, int> d) const {
    const auto& ds = where.at(label(d));
    return ds[0] == d ? ds[1] : ds[0];
  }
  // Faces: orbits of "go along the edge, then turn to the next position counter-clockwise".
  std::vector<std::vector<std::pair<int, int>>> faces() const {
    std::map<std::pair<int, int>, bool> seen;
    std::vector<std::vector<std::pair<int, int>>> out;
    for (int x = 0; x < static_cast<int>(code.crossings.size()); ++x)
      for (int i = 0; i < 4; ++i) {
        std::pair<int, int> d{x, i};
        if (seen[d]) continue;
        std::vector<std::pair<int, int>> face;
        while (!seen[d]) {
          seen[d] = true;
          face.push_back(d);
          const auto e = other_end(d);
          d = {e.first, (e.second + 1) % 4};
        }
        out.push_back(face);
      }
    return out;
  }
};

// Tutte's embedding of the map's barycentric triangulation: crossings, edge midpoints and face
// centres; the largest face's boundary on the unit circle, every other vertex the average of its
// neighbours. Returns the positions of crossings (first n) and edge midpoints (by label).
struct Layout {
  std::vector<Eigen::Vector2d> crossing;
  std::map<long, Eigen::Vector2d> midpoint;
};

Layout tutte_layout(const Map& m) {
  const int n = static_cast<int>(m.code.crossings.size());
  std::map<long, int> mid_index;
  for (const auto& [label, darts] : m.where)
    mid_index[label] = n + static_cast<int>(mid_index.size());
  const auto faces = m.faces();
  const size_t outer = static_cast<size_t>(
      std::max_element(faces.begin(), faces.end(),
                       [](const auto& a, const auto& b) { return a.size() < b.size(); }) -
      faces.begin());
  const int base = n + static_cast<int>(mid_index.size());
  const int count = base + static_cast<int>(faces.size());
  std::vector<std::vector<int>> neighbours(static_cast<size_t>(count));
  auto join = [&](int a, int b) {
    neighbours[static_cast<size_t>(a)].push_back(b);
    neighbours[static_cast<size_t>(b)].push_back(a);
  };
  for (int x = 0; x < n; ++x)
    for (int i = 0; i < 4; ++i) join(x, mid_index[m.code.crossings[x].labels[i]]);
  std::vector<int> boundary;  // the outer face's vertices in order
  for (size_t f = 0; f < faces.size(); ++f)
    for (const auto& d : faces[f]) {
      if (f == outer) {
        boundary.push_back(d.first);
        boundary.push_back(mid_index[m.label(d)]);
      } else {
        join(base + static_cast<int>(f), d.first);
        join(base + static_cast<int>(f), mid_index[m.label(d)]);
      }
    }
  std::vector<Eigen::Vector2d> at(static_cast<size_t>(count), Eigen::Vector2d::Zero());
  std::vector<char> fixed(static_cast<size_t>(count), 0);
  fixed[static_cast<size_t>(base + static_cast<int>(outer))] =
      1;  // the outer face's centre is not drawn
  for (size_t k = 0; k < boundary.size(); ++k) {
    const double a =
        2 * std::numbers::pi * static_cast<double>(k) / static_cast<double>(boundary.size());
    at[static_cast<size_t>(boundary[k])] = {std::cos(a), std::sin(a)};
    fixed[static_cast<size_t>(boundary[k])] = 1;
  }
  // L x = b over the free vertices, with positive weights on the edges: any such weights give a
  // planar drawing (Tutte; Floater). Uniform weights first; then reweighted by the edge lengths
  // of the last drawing, which spreads out the faces that Tutte's drawing crowds together.
  std::vector<int> free_index(static_cast<size_t>(count), -1);
  int unknowns = 0;
  for (int v = 0; v < count; ++v)
    if (!fixed[static_cast<size_t>(v)]) free_index[static_cast<size_t>(v)] = unknowns++;
  // One reweighting by the lengths (measured on the 249 minimal stick knots' diagrams: mean
  // Rop_p of the lifted curves 1091 with uniform weights, 625 after one round; more rounds or
  // other powers of the length did worse).
  for (int round = 0; round <= 1 && unknowns > 0; ++round) {
    auto weight = [&](int u, int w) {
      if (round == 0) return 1.0;
      return std::max((at[static_cast<size_t>(u)] - at[static_cast<size_t>(w)]).norm(), 1e-12);
    };
    std::vector<Eigen::Triplet<double>> entries;
    Eigen::MatrixX2d rhs = Eigen::MatrixX2d::Zero(unknowns, 2);
    for (int v = 0; v < count; ++v) {
      const int row = free_index[static_cast<size_t>(v)];
      if (row < 0) continue;
      double diagonal = 0;
      for (int w : neighbours[static_cast<size_t>(v)]) {
        const double k = weight(v, w);
        diagonal += k;
        if (free_index[static_cast<size_t>(w)] >= 0)
          entries.emplace_back(row, free_index[static_cast<size_t>(w)], -k);
        else
          rhs.row(row) += k * at[static_cast<size_t>(w)].transpose();
      }
      entries.emplace_back(row, row, diagonal);
    }
    Eigen::SparseMatrix<double> L(unknowns, unknowns);
    L.setFromTriplets(entries.begin(), entries.end());
    Eigen::SparseLU<Eigen::SparseMatrix<double>> lu(L);
    if (lu.info() != Eigen::Success)
      throw std::invalid_argument("pd: the diagram's map is not connected");
    const Eigen::MatrixX2d solution = lu.solve(rhs);
    for (int v = 0; v < count; ++v)
      if (free_index[static_cast<size_t>(v)] >= 0)
        at[static_cast<size_t>(v)] = solution.row(free_index[static_cast<size_t>(v)]).transpose();
  }
  Layout out;
  for (int x = 0; x < n; ++x) out.crossing.push_back(at[static_cast<size_t>(x)]);
  for (const auto& [label, index] : mid_index) out.midpoint[label] = at[static_cast<size_t>(index)];
  return out;
}

int count_faces(const topology::PdCode& code) { return static_cast<int>(Map(code).faces().size()); }

}  // namespace

std::vector<int> parse_dt_code(const std::string& text) {
  std::string t = text;
  for (char& c : t)
    if (c == '[' || c == ']' || c == ',' || c == ';' || c == '(' || c == ')') c = ' ';
  std::stringstream ss(t);
  std::vector<int> out;
  std::string word;
  while (ss >> word) {
    try {
      size_t used = 0;
      out.push_back(std::stoi(word, &used));
      if (used != word.size()) throw std::invalid_argument("");
    } catch (const std::exception&) {
      throw std::invalid_argument("dt: expected even integers, found '" + word + "'");
    }
  }
  if (out.empty()) throw std::invalid_argument("dt: the code is empty");
  return out;
}

topology::PdCode pd_from_dt(const std::vector<int>& dt) {
  const int n = static_cast<int>(dt.size());
  if (n < 3 || n > 20) throw std::invalid_argument("dt: expected 3 to 20 crossings");
  std::vector<int> partner(static_cast<size_t>(2 * n + 1),
                           0);  // pass -> the other pass of its crossing
  for (int i = 0; i < n; ++i) {
    const int e = std::abs(dt[static_cast<size_t>(i)]), o = 2 * i + 1;
    if (e % 2 != 0 || e < 2 || e > 2 * n || partner[static_cast<size_t>(e)] != 0)
      throw std::invalid_argument("dt: expected a permutation of the even numbers 2 ... " +
                                  std::to_string(2 * n));
    partner[static_cast<size_t>(o)] = e;
    partner[static_cast<size_t>(e)] = o;
  }
  // Edge k runs from pass k to pass k + 1 (edge 2n back to pass 1): the pass p is entered by edge
  // p - 1 and left by edge p.
  auto in = [&](int p) { return static_cast<long>(p == 1 ? 2 * n : p - 1); };
  auto out = [&](int p) { return static_cast<long>(p); };
  // At crossing i the odd strand is under when the entry is positive (alternating codes then
  // alternate); the under strand runs from position 0 to 2, the over strand through 1 and 3 in one
  // of two turning senses: tried until the map is planar.
  for (long senses = 0; senses < (1L << n); ++senses) {
    topology::PdCode code;
    for (int i = 0; i < n; ++i) {
      const int o = 2 * i + 1, e = std::abs(dt[static_cast<size_t>(i)]);
      const bool odd_under = dt[static_cast<size_t>(i)] > 0;
      const int u = odd_under ? o : e, v = odd_under ? e : o;
      topology::PdCrossing x;
      x.labels = (senses >> i) & 1 ? std::array<long, 4>{in(u), in(v), out(u), out(v)}
                                   : std::array<long, 4>{in(u), out(v), out(u), in(v)};
      x.line = 1;
      code.crossings.push_back(x);
    }
    if (count_faces(code) == n + 2) return code;
  }
  throw std::invalid_argument("dt: no planar diagram has this code");
}

geom::Link curve_from_pd(const topology::PdCode& code, int vertices_per_crossing) {
  if (code.crossings.empty()) throw std::invalid_argument("pd: a diagram without crossings");
  if (vertices_per_crossing < 3)
    throw std::invalid_argument("vertices per crossing must be at least 3");
  const Map m(code);
  const Layout layout = tutte_layout(m);
  double shortest = std::numeric_limits<double>::infinity();
  for (int x = 0; x < static_cast<int>(code.crossings.size()); ++x)
    for (int i = 0; i < 4; ++i)
      shortest = std::min(shortest, (layout.crossing[static_cast<size_t>(x)] -
                                     layout.midpoint.at(code.crossings[x].labels[i]))
                                        .norm());
  const double h = 0.25 * shortest;
  // Walk each component: along an edge to its other end, straight through the crossing.
  geom::Link link;
  std::map<long, bool> walked;
  for (const auto& [start_label, darts] : m.where) {
    if (walked[start_label]) continue;
    std::vector<Vec3> points;
    std::pair<int, int> d = darts[0];  // leave crossing d.first through position d.second
    while (!walked[m.label(d)]) {
      walked[m.label(d)] = true;
      const Eigen::Vector2d mid = layout.midpoint.at(m.label(d));
      points.emplace_back(mid.x(), mid.y(), 0.0);
      const auto e = m.other_end(d);
      const Eigen::Vector2d p = layout.crossing[static_cast<size_t>(e.first)];
      const bool under = e.second % 2 == 0;  // positions 0 and 2 are the under strand
      points.emplace_back(p.x(), p.y(), under ? -h : h);
      d = {e.first, (e.second + 2) % 4};
    }
    geom::Component c;
    c.closed = true;
    c.vertices.resize(static_cast<Eigen::Index>(points.size()), 3);
    for (size_t k = 0; k < points.size(); ++k)
      c.vertices.row(static_cast<Eigen::Index>(k)) = points[k].transpose();
    link.components.push_back(std::move(c));
  }
  // Smooth each component by a spline; where that changes the type, resample on the polygon
  // itself; where that does too, keep the polygon as drawn.
  const auto type = topology::identify(link);
  for (const bool spline : {true, false}) {
    geom::Link candidate = link;
    for (auto& c : candidate.components) {
      const int vertices = vertices_per_crossing * c.vertex_count() / 2;
      c = spline ? geom::resample(c, vertices) : geom::resample_polygon(c, vertices);
    }
    try {
      if (topology::same_type(type, topology::identify(candidate))) return candidate;
    } catch (const std::exception&) {
    }
  }
  return link;
}

geom::Link redraw_from_diagram(const geom::Link& link, int vertices_per_crossing, int directions) {
  if (directions < 1) throw std::invalid_argument("redraw_from_diagram: directions must be >= 1");
  // The simplifier makes only Reidemeister I/II moves, so the view matters: a minimal stick
  // 10_100 seen along the first direction keeps 18 crossings, along the best of 50 12.
  topology::ProjectionOptions view;
  topology::Diagram d;
  for (int k = 0; k < directions; ++k, ++view.seed) {
    topology::Diagram next = topology::simplify(topology::project(link, view).diagram);
    if (k == 0 || next.crossing_count() < d.crossing_count()) d = std::move(next);
  }
  if (d.crossing_count() == 0)
    throw std::invalid_argument("the diagram has no crossings (an unlink)");
  return curve_from_pd(topology::parse_pd_code(topology::to_pd_string(d), "projection"),
                       vertices_per_crossing);
}

}  // namespace taut::catalog
