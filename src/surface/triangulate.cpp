#include "taut/surface/triangulate.hpp"

#include <array>
#include <cmath>
#include <limits>
#include <stdexcept>
#include <unordered_map>

namespace taut::surface {
namespace {

struct Grid {
  Box box;
  std::array<int, 3> n{};  // cells per axis
  double h = 0;
  std::vector<double> value;  // at the (n+1)^3 nodes
  int index(int i, int j, int k) const { return i + (n[0] + 1) * (j + (n[1] + 1) * k); }
  Vec3 point(int node) const {
    const int i = node % (n[0] + 1), j = (node / (n[0] + 1)) % (n[1] + 1),
              k = node / ((n[0] + 1) * (n[1] + 1));
    return box.lo + h * Vec3(i, j, k);
  }
};

Grid sample(const Surface& surface, const Box& box, int cells) {
  Grid g;
  g.box = box;
  const Vec3 size = box.hi - box.lo;
  g.h = size.maxCoeff() / cells;
  for (int a = 0; a < 3; ++a)
    g.n[a] = std::max(1, static_cast<int>(std::ceil(size[a] / g.h - 1e-9)));
  g.value.resize(static_cast<size_t>((g.n[0] + 1) * (g.n[1] + 1) * (g.n[2] + 1)));
  for (size_t node = 0; node < g.value.size(); ++node)
    g.value[node] = surface.value(g.point(static_cast<int>(node)));
  return g;
}

// Whether the value changes sign along the boundary of the grid (the surface leaves the box).
bool crosses_boundary(const Grid& g) {
  bool negative = false, positive = false;
  for (int k = 0; k <= g.n[2]; ++k)
    for (int j = 0; j <= g.n[1]; ++j)
      for (int i = 0; i <= g.n[0]; ++i) {
        if (!(i == 0 || j == 0 || k == 0 || i == g.n[0] || j == g.n[1] || k == g.n[2])) continue;
        const double v = g.value[static_cast<size_t>(g.index(i, j, k))];
        (v < 0 ? negative : positive) = true;
      }
  return negative && positive;
}

class Mesher {
 public:
  explicit Mesher(const Grid& g) : g_(g) {}

  // The six tetrahedra of a cube around its diagonal from corner 0 to corner 6.
  void cube(int i, int j, int k) {
    const std::array<int, 8> c = {g_.index(i, j, k),
                                  g_.index(i + 1, j, k),
                                  g_.index(i + 1, j + 1, k),
                                  g_.index(i, j + 1, k),
                                  g_.index(i, j, k + 1),
                                  g_.index(i + 1, j, k + 1),
                                  g_.index(i + 1, j + 1, k + 1),
                                  g_.index(i, j + 1, k + 1)};
    static constexpr int kTets[6][4] = {{0, 5, 1, 6}, {0, 1, 2, 6}, {0, 2, 3, 6},
                                        {0, 3, 7, 6}, {0, 7, 4, 6}, {0, 4, 5, 6}};
    for (const auto& t : kTets) tetrahedron({c[t[0]], c[t[1]], c[t[2]], c[t[3]]});
  }

  geom::TriangleMesh take() { return std::move(mesh_); }

 private:
  bool inside(int node) const { return g_.value[static_cast<size_t>(node)] < 0; }

  int vertex_on_edge(int a, int b) {
    if (a > b) std::swap(a, b);
    const long long key = static_cast<long long>(a) * static_cast<long long>(g_.value.size()) + b;
    const auto [it, fresh] = edge_vertex_.try_emplace(key, static_cast<int>(mesh_.vertices.size()));
    if (fresh) {
      const double va = g_.value[static_cast<size_t>(a)], vb = g_.value[static_cast<size_t>(b)];
      const double t = va / (va - vb);
      mesh_.vertices.push_back(g_.point(a) + t * (g_.point(b) - g_.point(a)));
    }
    return it->second;
  }

  // One triangle through three crossing edges (node pairs), turned so that its normal points
  // from inside to outside. The turn is decided on the edge midpoints: the orientation is the same
  // for any points inside the edges, and the midpoints never make a sliver (interpolated points
  // near a node with a tiny value do, and their normal's sign would be noise).
  void triangle(const std::array<std::pair<int, int>, 3>& edges, const Vec3& outward) {
    std::array<Vec3, 3> mid;
    std::array<int, 3> v{};
    for (int k = 0; k < 3; ++k) {
      mid[k] = 0.5 * (g_.point(edges[k].first) + g_.point(edges[k].second));
      v[k] = vertex_on_edge(edges[k].first, edges[k].second);
    }
    if ((mid[1] - mid[0]).cross(mid[2] - mid[0]).dot(outward) < 0) std::swap(v[1], v[2]);
    mesh_.triangles.push_back(v);
  }

  void tetrahedron(const std::array<int, 4>& t) {
    std::vector<int> in, out;
    for (int node : t) (inside(node) ? in : out).push_back(node);
    if (in.empty() || out.empty()) return;
    Vec3 outward = Vec3::Zero();
    for (int node : out) outward += g_.point(node) / static_cast<double>(out.size());
    for (int node : in) outward -= g_.point(node) / static_cast<double>(in.size());
    if (in.size() == 1 || out.size() == 1) {
      const int apex = in.size() == 1 ? in[0] : out[0];
      const std::vector<int>& base = in.size() == 1 ? out : in;
      triangle({{{apex, base[0]}, {apex, base[1]}, {apex, base[2]}}}, outward);
      return;
    }
    // Two inside, two outside: a quadrilateral through the four crossing edges, in cyclic order.
    const std::pair<int, int> a{in[0], out[0]}, b{in[0], out[1]}, c{in[1], out[1]},
        d{in[1], out[0]};
    triangle({a, b, c}, outward);
    triangle({a, c, d}, outward);
  }

  const Grid& g_;
  geom::TriangleMesh mesh_;
  std::unordered_map<long long, int> edge_vertex_;
};

}  // namespace

void TriangulateOptions::validate() const {
  if (cells < 2 || cells > 1000)
    throw std::invalid_argument("TriangulateOptions::cells: expected 2 to 1000");
  if (max_growth < 0) throw std::invalid_argument("TriangulateOptions::max_growth: expected >= 0");
}

geom::TriangleMesh triangulate(const Surface& surface, Box box, const TriangulateOptions& options) {
  options.validate();
  if (!((box.hi - box.lo).minCoeff() > 0))
    throw std::invalid_argument("triangulate: the box is empty");
  Grid g = sample(surface, box, options.cells);
  for (int grow = 0; grow < options.max_growth && crosses_boundary(g); ++grow) {
    const Vec3 pad = 0.25 * (box.hi - box.lo);
    box.lo -= pad;
    box.hi += pad;
    g = sample(surface, box, options.cells);
  }
  Mesher mesher(g);
  for (int k = 0; k < g.n[2]; ++k)
    for (int j = 0; j < g.n[1]; ++j)
      for (int i = 0; i < g.n[0]; ++i) mesher.cube(i, j, k);
  return mesher.take();
}

geom::TriangleMesh pieces_near(const geom::TriangleMesh& mesh, const std::vector<Vec3>& points, double distance) {
  // Union-find over vertices joined by triangles.
  std::vector<int> parent(mesh.vertices.size());
  for (size_t i = 0; i < parent.size(); ++i) parent[i] = static_cast<int>(i);
  auto root = [&](int v) {
    while (parent[static_cast<size_t>(v)] != v) v = parent[static_cast<size_t>(v)] = parent[static_cast<size_t>(parent[static_cast<size_t>(v)])];
    return v;
  };
  for (const auto& t : mesh.triangles)
    for (int k = 1; k < 3; ++k) parent[static_cast<size_t>(root(t[k]))] = root(t[0]);
  std::vector<char> near(mesh.vertices.size(), 0);
  const double d2 = distance * distance;
  for (size_t v = 0; v < mesh.vertices.size(); ++v)
    for (const Vec3& p : points)
      if ((mesh.vertices[v] - p).squaredNorm() <= d2) {
        near[static_cast<size_t>(root(static_cast<int>(v)))] = 1;
        break;
      }
  geom::TriangleMesh out;
  std::vector<int> renumbered(mesh.vertices.size(), -1);
  for (const auto& t : mesh.triangles) {
    if (!near[static_cast<size_t>(root(t[0]))]) continue;
    std::array<int, 3> n{};
    for (int k = 0; k < 3; ++k) {
      int& r = renumbered[static_cast<size_t>(t[k])];
      if (r < 0) {
        r = static_cast<int>(out.vertices.size());
        out.vertices.push_back(mesh.vertices[static_cast<size_t>(t[k])]);
      }
      n[k] = r;
    }
    out.triangles.push_back(n);
  }
  return out;
}

Box bounding_box(const geom::TriangleMesh& mesh) {
  Box b{Vec3::Constant(std::numeric_limits<double>::infinity()), Vec3::Constant(-std::numeric_limits<double>::infinity())};
  for (const Vec3& v : mesh.vertices) {
    b.lo = b.lo.cwiseMin(v);
    b.hi = b.hi.cwiseMax(v);
  }
  return b;
}

}  // namespace taut::surface
