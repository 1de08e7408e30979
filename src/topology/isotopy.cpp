#include "taut/topology/isotopy.hpp"

#include <fmt/format.h>

#include <cmath>
#include <limits>
#include <stdexcept>

#include "taut/geom/chain_tree.hpp"
#include "taut/geom/segment_distance.hpp"

namespace taut::topology {
namespace {

constexpr double kInf = std::numeric_limits<double>::infinity();

bool share_vertex(const geom::Component& c, int e, int f) {
  if (e == f) return true;
  return c.edge_end(e) == f || c.edge_end(f) == e;
}

// Far end of each of two adjacent edges against the other edge.
double fold_clearance(const geom::Component& c) {
  double best = kInf;
  for (int e = 0; e < c.edge_count(); ++e) {
    const int f = c.edge_end(e);  // the next edge starts where e ends
    if (!c.closed && f >= c.edge_count()) continue;
    const geom::Vec3 a = c.vertex(e), b = c.vertex(f), d = c.vertex(c.edge_end(f));
    best = std::min(best, geom::closest_point(a, b, d).distance);
    best = std::min(best, geom::closest_point(d, a, b).distance);
  }
  return best;
}

double largest_displacement(const geom::Link& a, const geom::Link& b) {
  double m = 0;
  for (int k = 0; k < a.component_count(); ++k)
    m = std::max(m,
                 (a.components[k].vertices - b.components[k].vertices).rowwise().norm().maxCoeff());
  return m;
}

geom::Link midpoint(const geom::Link& a, const geom::Link& b) {
  geom::Link m = a;
  for (int k = 0; k < a.component_count(); ++k)
    m.components[k].vertices = 0.5 * (a.components[k].vertices + b.components[k].vertices);
  return m;
}

bool certify(const geom::Link& a, const geom::Link& b, int depth, int max_depth,
             IsotopyCertificate& cert) {
  const double m = largest_displacement(a, b);
  if (2 * m < clearance(a)) {
    ++cert.substeps;
    return true;
  }
  if (depth >= max_depth) return false;
  cert.depth = std::max(cert.depth, depth + 1);
  const geom::Link mid = midpoint(a, b);
  return certify(a, mid, depth + 1, max_depth, cert) && certify(mid, b, depth + 1, max_depth, cert);
}

}  // namespace

void IsotopyOptions::validate() const {
  if (max_depth < 0 || max_depth > 40)
    throw std::invalid_argument("IsotopyOptions.max_depth must be in [0, 40]");
}

std::string IsotopyOptions::to_string() const { return fmt::format("max_depth={}", max_depth); }

double clearance(const geom::Link& link) {
  double best = kInf;
  for (const auto& c : link.components) best = std::min(best, fold_clearance(c));
  const geom::EdgeTree tree(link);
  auto keep = [](const geom::ChainNode&, const geom::ChainNode&, double) { return true; };
  auto visit = [&](int i, int j) {
    const auto [ca, ea] = tree.edge_of(i);
    const auto [cb, eb] = tree.edge_of(j);
    const auto& A = link.components[ca];
    const auto& B = link.components[cb];
    if (ca == cb && share_vertex(A, ea, eb)) return;
    best = std::min(best, geom::closest_points(A.vertex(ea), A.vertex(A.edge_end(ea)), B.vertex(eb),
                                               B.vertex(B.edge_end(eb)))
                              .distance);
  };
  tree.tree().for_each_pair_nearest_first([&] { return best; }, keep, visit);
  return best;
}

IsotopyCertificate certify_isotopy(const geom::Link& before, const geom::Link& after,
                                   const IsotopyOptions& options) {
  options.validate();
  if (before.component_count() != after.component_count())
    throw std::invalid_argument("certify_isotopy: the two links have different components");
  for (int k = 0; k < before.component_count(); ++k) {
    if (before.components[k].vertex_count() != after.components[k].vertex_count() ||
        before.components[k].closed != after.components[k].closed)
      throw std::invalid_argument("certify_isotopy: component " + std::to_string(k) +
                                  " differs in vertex count or closure");
  }
  IsotopyCertificate cert;
  cert.max_displacement = largest_displacement(before, after);
  cert.clearance = clearance(before);
  cert.certified = certify(before, after, 0, options.max_depth, cert);
  return cert;
}

}  // namespace taut::topology
