#include "taut/tighten/vertex_constraints.hpp"

#include <fmt/format.h>

#include <algorithm>
#include <cctype>
#include <sstream>
#include <stdexcept>

#include "taut/tighten/rigidity.hpp"

namespace taut::tighten {
namespace {

using geom::Vec3;

std::string lower(std::string s) {
  std::transform(s.begin(), s.end(), s.begin(), [](unsigned char c) { return std::tolower(c); });
  return s;
}

// The 3x3 orthogonal projector onto the directions a constrained vertex may move in.
Eigen::Matrix3d projector(const VertexConstraint& c) {
  switch (c.kind) {
    case VertexConstraint::Kind::fixed: return Eigen::Matrix3d::Zero();
    case VertexConstraint::Kind::plane: return Eigen::Matrix3d::Identity() - c.axis * c.axis.transpose();
    case VertexConstraint::Kind::line: return c.axis * c.axis.transpose();
  }
  return Eigen::Matrix3d::Identity();
}

Vec3 closest_point(const VertexConstraint& c, const Vec3& x) {
  switch (c.kind) {
    case VertexConstraint::Kind::fixed: return c.point;
    case VertexConstraint::Kind::plane: return x - (c.axis.dot(x) - c.offset) * c.axis;
    case VertexConstraint::Kind::line: return c.point + c.axis.dot(x - c.point) * c.axis;
  }
  return x;
}

// Combined projector per flattened vertex index (several constraints on one vertex compose).
std::vector<std::pair<int, Eigen::Matrix3d>> vertex_projectors(
    const std::vector<VertexConstraint>& cons, const geom::Link& link) {
  const auto offsets = vertex_offsets(link);
  std::vector<std::pair<int, Eigen::Matrix3d>> out;
  for (const auto& c : cons) {
    const int v = offsets[c.component] + c.vertex;
    auto it = std::find_if(out.begin(), out.end(), [v](const auto& p) { return p.first == v; });
    if (it == out.end()) {
      out.emplace_back(v, projector(c));
    } else {
      // Two sets: only the motions both allow (exact for fixed, plane+line along the line
      // when it lies in the plane; conservative otherwise).
      it->second = it->second * projector(c) * it->second;
    }
  }
  return out;
}

}  // namespace

std::vector<VertexConstraint> parse_vertex_constraints(const geom::Link& link) {
  std::vector<VertexConstraint> out;
  for (size_t k = 0; k < link.constraint_lines.size(); ++k) {
    const std::string& text = link.constraint_lines[k];
    auto fail = [&](const std::string& what) {
      throw std::invalid_argument(fmt::format("constraint line {} '{}': {}", k + 1, text, what));
    };
    std::string body = text.substr(text.find("onstraint") + 9);
    std::stringstream ss(body);
    std::string kind;
    ss >> kind;
    kind = lower(kind);
    std::vector<double> numbers;
    for (double x; ss >> x;) numbers.push_back(x);
    if (!ss.eof()) fail("expected numbers after the kind");
    VertexConstraint c;
    int params = 0;
    if (kind == "fixed") {
      c.kind = VertexConstraint::Kind::fixed;
      params = 3;
    } else if (kind == "plane") {
      c.kind = VertexConstraint::Kind::plane;
      params = 4;
    } else if (kind == "line") {
      c.kind = VertexConstraint::Kind::line;
      params = 6;
    } else {
      fail("expected the kind fixed, plane or line");
    }
    const int n = static_cast<int>(numbers.size());
    if (n != params + 2 && n != params + 3)
      fail(fmt::format("expected {} numbers for {}, then COMP VERT [COUNT]", params, kind));
    for (double x : numbers)
      if (!std::isfinite(x)) fail("expected finite numbers");
    const Vec3 a(numbers[0], numbers[1], numbers[2]);
    if (c.kind == VertexConstraint::Kind::fixed) c.point = a;
    if (c.kind == VertexConstraint::Kind::plane) {
      if (!(a.norm() > 0)) fail("the plane's normal is zero");
      c.axis = a.normalized();
      c.offset = numbers[3] / a.norm();
    }
    if (c.kind == VertexConstraint::Kind::line) {
      const Vec3 d(numbers[3], numbers[4], numbers[5]);
      if (!(d.norm() > 0)) fail("the line's direction is zero");
      c.point = a;
      c.axis = d.normalized();
    }
    const double comp = numbers[params], vert = numbers[params + 1];
    const double count = n == params + 3 ? numbers[params + 2] : 1;
    if (comp != std::floor(comp) || vert != std::floor(vert) || count != std::floor(count) || count < 1)
      fail("expected integer COMP VERT [COUNT >= 1]");
    c.component = static_cast<int>(comp);
    if (c.component < 0 || c.component >= link.component_count())
      fail(fmt::format("component {} does not exist", c.component));
    const int verts = link.components[c.component].vertex_count();
    if (vert < 0 || vert + count > verts)
      fail(fmt::format("vertices {}..{} of component {} do not exist (it has {})", vert,
                       vert + count - 1, c.component, verts));
    for (int i = 0; i < static_cast<int>(count); ++i) {
      c.vertex = static_cast<int>(vert) + i;
      out.push_back(c);
    }
  }
  return out;
}

std::string constraint_line(const VertexConstraint& c) {
  switch (c.kind) {
    case VertexConstraint::Kind::fixed:
      return fmt::format("# Constraint fixed {:.17g} {:.17g} {:.17g} {} {} 1", c.point.x(),
                         c.point.y(), c.point.z(), c.component, c.vertex);
    case VertexConstraint::Kind::plane:
      return fmt::format("# Constraint plane {:.17g} {:.17g} {:.17g} {:.17g} {} {} 1", c.axis.x(),
                         c.axis.y(), c.axis.z(), c.offset, c.component, c.vertex);
    case VertexConstraint::Kind::line:
      return fmt::format("# Constraint line {:.17g} {:.17g} {:.17g} {:.17g} {:.17g} {:.17g} {} {} 1",
                         c.point.x(), c.point.y(), c.point.z(), c.axis.x(), c.axis.y(), c.axis.z(),
                         c.component, c.vertex);
  }
  return "";
}

void project_motion(const std::vector<VertexConstraint>& cons, const geom::Link& link,
                    Eigen::VectorXd& flat) {
  for (const auto& [v, P] : vertex_projectors(cons, link)) flat.segment<3>(3 * v) = P * flat.segment<3>(3 * v);
}

Eigen::SparseMatrix<double> project_rows(const std::vector<VertexConstraint>& cons,
                                         const geom::Link& link,
                                         const Eigen::SparseMatrix<double>& A) {
  if (cons.empty()) return A;
  Eigen::SparseMatrix<double> P(A.rows(), A.rows());
  std::vector<Eigen::Triplet<double>> t;
  std::vector<char> constrained(static_cast<size_t>(A.rows() / 3), 0);
  for (const auto& [v, M] : vertex_projectors(cons, link)) {
    constrained[v] = 1;
    for (int r = 0; r < 3; ++r)
      for (int c = 0; c < 3; ++c)
        if (M(r, c) != 0) t.emplace_back(3 * v + r, 3 * v + c, M(r, c));
  }
  for (int v = 0; v < static_cast<int>(constrained.size()); ++v)
    if (!constrained[v])
      for (int r = 0; r < 3; ++r) t.emplace_back(3 * v + r, 3 * v + r, 1.0);
  P.setFromTriplets(t.begin(), t.end());
  Eigen::SparseMatrix<double> out = P * A;
  out.prune(0.0);
  return out;
}

double impose(const std::vector<VertexConstraint>& cons, geom::Link& link) {
  double worst = 0;
  for (const auto& c : cons) {
    auto row = link.components[c.component].vertices.row(c.vertex);
    const Vec3 x = row.transpose();
    const Vec3 y = closest_point(c, x);
    worst = std::max(worst, (y - x).norm());
    row = y.transpose();
  }
  return worst;
}

void scale_constraints(std::vector<VertexConstraint>& cons, double factor) {
  for (auto& c : cons) {
    c.point *= factor;
    c.offset *= factor;
  }
}

void scale_link(geom::Link& link, double factor) {
  auto cons = parse_vertex_constraints(link);
  for (auto& comp : link.components) comp.vertices *= factor;
  if (cons.empty()) return;
  scale_constraints(cons, factor);
  write_constraint_lines(cons, link);
}

void write_constraint_lines(const std::vector<VertexConstraint>& cons, geom::Link& link) {
  link.constraint_lines.clear();
  for (const auto& c : cons) link.constraint_lines.push_back(constraint_line(c));
}

}  // namespace taut::tighten
