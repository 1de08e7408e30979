#include "taut/tighten/stage_curves.hpp"

#include <fmt/format.h>

#include <algorithm>
#include <stdexcept>

#include "taut/geom/resample.hpp"
#include "taut/thickness/thickness.hpp"

namespace taut::tighten {
namespace {

// Thickness and length at stiffness tau, without contact sets or rho_G: all a resampling needs.
thickness::ThicknessReport measure_plain(const geom::Link& link, double tau) {
  thickness::ThicknessOptions o;
  o.tau = tau;
  o.contact_sets = false;
  o.rho_g = false;
  return thickness::measure_thickness(link, o);
}

double stiff_thickness_of(const geom::Link& link, double tau) {
  return thickness::stiff_thickness(measure_plain(link, tau), tau);
}

}  // namespace

geom::Link coarsened(const geom::Link& link, int k, const std::optional<topology::Identification>& type) {
  geom::Link coarse = link;
  for (auto& c : coarse.components) {
    const int n = (c.vertex_count() + k - 1) / k;
    if (n < 8)
      throw std::invalid_argument(fmt::format(
          "--coarsen {} leaves {} vertices of a {}-vertex component (at least 8)", k, n, c.vertex_count()));
    geom::Vertices v(n, 3);
    for (int i = 0; i < n; ++i) v.row(i) = c.vertices.row(i * k);
    c.vertices = std::move(v);
    c.colors.clear();
  }
  if (!type) throw std::invalid_argument("--coarsen needs the input's knot type, which could not be computed");
  std::optional<topology::Identification> coarse_type;
  try {
    coarse_type = topology::identify(coarse);
  } catch (const std::exception& e) {
    throw std::invalid_argument(fmt::format("every {}th vertex does not give a simple curve ({})", k, e.what()));
  }
  if (!topology::same_type(*type, *coarse_type))
    throw std::invalid_argument(
        fmt::format("every {}th vertex gives another curve ({}, the input is {}); use a smaller --coarsen", k,
                    topology::describe(*coarse_type), topology::describe(*type)));
  return coarse;
}

geom::Link resampled_within_tube(const geom::Link& link, const std::vector<int>& counts, double tau) {
  const double t = stiff_thickness_of(link, tau);
  if (!(t > 0)) throw std::invalid_argument("the curve intersects itself: cannot resample it");
  geom::Link next = link;
  for (size_t k = 0; k < counts.size(); ++k) next.components[k] = geom::resample(link.components[k], counts[k]);
  double moved = geom::hausdorff_distance(link, next);
  if (!(moved < kResampleTube * t)) {
    // The spline bulges out of a coarse polygon's tube; points on the polygon itself do not.
    for (size_t k = 0; k < counts.size(); ++k)
      next.components[k] = geom::resample_polygon(link.components[k], counts[k]);
    moved = geom::hausdorff_distance(link, next);
  }
  const bool more = std::equal(counts.begin(), counts.end(), link.components.begin(), link.components.end(),
                               [](int n, const geom::Component& c) { return n >= c.vertex_count(); });
  if (!(moved < kResampleTube * t) && more) {
    // Equal arc length cuts sharp corners too deep; subdividing the edges moves nothing.
    for (size_t k = 0; k < counts.size(); ++k) next.components[k] = geom::subdivide(link.components[k], counts[k]);
    moved = geom::hausdorff_distance(link, next);
  }
  if (!(moved < kResampleTube * t))
    throw std::invalid_argument(fmt::format("resampling to {} vertices moved the curve by {:.3g} tube radii; refusing",
                                            next.vertex_count(), moved / t));
  return next;
}

geom::Link refined(const geom::Link& link, double rate, double tau) {
  const double t = stiff_thickness_of(link, tau);
  if (!(t > 0)) throw std::invalid_argument("the curve intersects itself: cannot refine it");
  // Resampling a coarse polygon thins it a little, so the counts are raised until the new curve
  // has `rate` vertices per unit of its own ropelength (two more tries at most, 10 % each).
  double per_length = rate / t;
  // A mistyped rate (1e6) must not resample toward 5e7 vertices and gigabytes.
  double length = 0;
  for (const auto& c : link.components) length += geom::component_length(c);
  const double wanted = per_length * length;
  if (!(wanted <= kMaxResampledVertices))
    throw std::invalid_argument(fmt::format("{:g} vertices per unit ropelength would give {:.3g} vertices (at most {})",
                                            rate, wanted, kMaxResampledVertices));
  geom::Link next;
  for (int attempt = 0; attempt < 3; ++attempt) {
    try {
      next = resampled_within_tube(link, geom::resample_counts(link, per_length), tau);
    } catch (const std::invalid_argument& e) {
      throw std::invalid_argument(fmt::format("at {} vertices per unit ropelength: {}", rate, e.what()));
    }
    const auto r = measure_plain(next, tau);
    const double thick = thickness::stiff_thickness(r, tau);
    if (!(thick > 0))
      throw std::invalid_argument(
          fmt::format("at {} vertices per unit ropelength the resampled curve intersects itself", rate));
    const double rop = r.length / thick;
    if (next.vertex_count() >= rate * rop) break;
    // A little thinner is the usual case (1 % in the atlas); never more than 10 % more vertices.
    per_length *= std::min(1.01 * rate * rop / next.vertex_count(), 1.1);
  }
  return next;
}

}  // namespace taut::tighten
