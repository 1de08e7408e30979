#include "taut/thickness/thickness.hpp"

#include <fmt/format.h>

#include <cmath>
#include <limits>
#include <numbers>
#include <stdexcept>

#include "taut/geom/chain_tree.hpp"
#include "taut/thickness/minrad.hpp"
#include "taut/thickness/rho_g.hpp"

namespace taut::thickness {
namespace {

constexpr double kInf = std::numeric_limits<double>::infinity();

void edge_lengths(const geom::Link& link, ThicknessReport& r) {
  r.longest_edge = 0;
  r.shortest_edge = kInf;
  for (const auto& c : link.components) {
    for (int e = 0; e < c.edge_count(); ++e) {
      const double len = (c.vertex(c.edge_end(e)) - c.vertex(e)).norm();
      r.longest_edge = std::max(r.longest_edge, len);
      r.shortest_edge = std::min(r.shortest_edge, len);
    }
  }
}

// A chord this short (relative to the longest edge) between non-adjacent edges is a crossing.
constexpr double kIntersectionScale = 1e-12;

std::vector<Kink> find_kinks(const std::vector<std::vector<VertexMinRad>>& minrads, double tau,
                             double limit) {
  std::vector<Kink> kinks;
  for (int k = 0; k < static_cast<int>(minrads.size()); ++k) {
    for (int i = 0; i < static_cast<int>(minrads[k].size()); ++i) {
      const auto& m = minrads[k][i];
      if (m.minus / tau <= limit) kinks.push_back({k, i, -1, m.minus});
      if (m.plus / tau <= limit) kinks.push_back({k, i, +1, m.plus});
    }
  }
  return kinks;
}

void add_contact_sets(const geom::Link& link, const geom::EdgeTree& tree, const ArcData& arcs,
                      const std::vector<std::vector<VertexMinRad>>& minrads,
                      const ThicknessOptions& options, ThicknessReport& r);

}  // namespace

void ThicknessOptions::validate() const {
  if (!(tau >= 1.0) || !std::isfinite(tau))
    throw std::invalid_argument("ThicknessOptions.tau must be a finite number >= 1");
  if (!(ell >= 0.0) || !std::isfinite(ell))
    throw std::invalid_argument("ThicknessOptions.ell must be a finite number >= 0");
  if (!(tolerance >= 0.0) || !(tolerance < 1.0))
    throw std::invalid_argument("ThicknessOptions.tolerance must be in [0, 1)");
  if (!(kink_tolerance < 1.0) || std::isnan(kink_tolerance))
    throw std::invalid_argument("ThicknessOptions.kink_tolerance must be below 1 (negative: tolerance)");
  if (!(contact_radius >= 0.0) || !std::isfinite(contact_radius))
    throw std::invalid_argument("ThicknessOptions.contact_radius must be a finite number >= 0");
}

std::string ThicknessOptions::to_string() const {
  return fmt::format("tau={} ell={} tolerance={} kink_tolerance={} contact_radius={} "
                     "contact_sets={} rho_g={} rho_g_per_vertex={}",
                     tau, ell, tolerance, kink_tolerance, contact_radius, contact_sets, rho_g,
                     rho_g_per_vertex);
}

int vb_gap(double tau, double ell, double radius) {
  if (!(radius > 0) || !std::isfinite(radius)) return 2;
  const double theta = 2 * std::atan(ell / (2 * tau * radius));
  const double ratio = std::numbers::pi / theta;
  const int gap = static_cast<int>(std::ceil(ratio - 1e-12));
  return std::max(2, gap);
}

int vb_gap_from_turning(const geom::Link& link) {
  double largest = 0;
  for (const auto& comp : turning_angles(link))
    for (const double t : comp) largest = std::max(largest, t);
  if (!(largest > 0)) return 2;
  return std::max(2, static_cast<int>(std::ceil(std::numbers::pi / largest - 1e-12)));
}

Eigen::Matrix<double, 4, 3> strut_gradient(const CriticalPair& pair) {
  Eigen::Matrix<double, 4, 3> g = Eigen::Matrix<double, 4, 3>::Zero();
  if (pair.distance == 0) return g;
  const Vec3 u = (pair.p - pair.q) / (2 * pair.distance);
  g.row(0) = (1 - pair.s) * u.transpose();
  g.row(1) = pair.s * u.transpose();
  g.row(2) = -(1 - pair.t) * u.transpose();
  g.row(3) = -pair.t * u.transpose();
  return g;
}

double stiff_thickness(const ThicknessReport& r, double tau) {
  return std::min(r.thickness, r.minrad_min / tau);
}

ThicknessReport measure_thickness(const geom::Link& link, const ThicknessOptions& options) {
  options.validate();
  geom::validate_link(link);
  ThicknessReport r;
  r.length = link.length();
  edge_lengths(link, r);

  const auto minrads = vertex_minrads(link);
  r.minrad_min = kInf;
  for (int k = 0; k < link.component_count(); ++k) {
    for (int i = 0; i < static_cast<int>(minrads[k].size()); ++i) {
      if (minrads[k][i].value() < r.minrad_min) {
        r.minrad_min = minrads[k][i].value();
        r.minrad_component = k;
        r.minrad_vertex = i;
      }
    }
  }

  const geom::EdgeTree tree(link);
  const ArcData arcs(link);
  r.shortest_chord = shortest_critical_pair(link, tree, arcs);
  r.strut_min_half = r.shortest_chord ? r.shortest_chord->distance / 2 : kInf;
  if (r.shortest_chord && r.shortest_chord->distance <= kIntersectionScale * r.longest_edge) {
    const auto& c = *r.shortest_chord;
    r.self_intersection = SelfIntersection{c.comp_a, c.edge_a, c.comp_b, c.edge_b, c.p};
  }
  r.thickness = r.self_intersection ? 0.0 : std::min(r.minrad_min, r.strut_min_half);
  r.ropelength = r.thickness > 0 ? r.length / r.thickness : kInf;

  if (options.contact_sets) add_contact_sets(link, tree, arcs, minrads, options, r);
  r.rho_g_min = options.rho_g ? min_global_radius_of_curvature(link) : kInf;
  if (options.rho_g_per_vertex) r.rho_g = global_radius_of_curvature(link);
  return r;
}

namespace {
void add_contact_sets(const geom::Link& link, const geom::EdgeTree& tree, const ArcData& arcs,
                      const std::vector<std::vector<VertexMinRad>>& minrads,
                      const ThicknessOptions& options, ThicknessReport& r) {
  // CThi(tau, l) at the scale of the curve: the VB set is set by l relative to the tube radius.
  r.tau = options.tau;
  r.ell = options.ell;
  r.vb_gap =
      options.ell > 0 ? vb_gap(options.tau, options.ell, r.thickness) : vb_gap_from_turning(link);
  const double vb_half = shortest_vb_distance(link, tree, arcs, r.vb_gap) / 2;
  r.constraint_thickness =
      r.self_intersection ? 0.0 : std::min(r.minrad_min / options.tau, vb_half);

  // Struts and kinks are taken against the thickness that sets the (stiff) ropelength,
  // min(Thi_p, min MinRad / tau); it equals CThi whenever Cor. 2.8 holds.
  const double t =
      options.contact_radius > 0 ? options.contact_radius : stiff_thickness(r, options.tau);
  const double limit = t * (1 + options.tolerance);
  if (std::isfinite(limit) && limit > 0) {
    r.struts = critical_pairs_within(link, tree, arcs, 2 * limit, r.vb_gap);
    const double kink_tolerance =
        options.kink_tolerance >= 0 ? options.kink_tolerance : options.tolerance;
    r.kinks = find_kinks(minrads, options.tau, t * (1 + kink_tolerance));
  }
}
}  // namespace

}  // namespace taut::thickness
