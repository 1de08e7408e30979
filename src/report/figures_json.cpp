#include "taut/report/figures_json.hpp"

#include <cmath>

namespace taut::report {
namespace {

// JSON has no infinity: unbounded values are null.
nlohmann::json number(double x) { return std::isfinite(x) ? nlohmann::json(x) : nlohmann::json(); }

}  // namespace

nlohmann::json measure_json(const geom::Link& link, const thickness::ThicknessReport& r,
                            const std::optional<thickness::SmoothBoundReport>& s) {
  nlohmann::json j;
  j["components"] = link.component_count();
  j["vertices"] = link.vertex_count();
  j["edges"] = link.edge_count();
  j["length"] = r.length;
  j["thickness"] = r.thickness;
  j["ropelength"] = number(r.ropelength);
  j["minrad_min"] = number(r.minrad_min);
  j["strut_min_half"] = number(r.strut_min_half);
  j["struts"] = r.struts.size();
  j["kinks"] = r.kinks.size();
  j["rho_g_min"] = number(r.rho_g_min);
  j["constraint_thickness"] = r.constraint_thickness;
  j["tau"] = r.tau;
  j["vb_gap"] = r.vb_gap;
  j["edge_length_max"] = r.longest_edge;
  j["edge_length_min"] = r.shortest_edge;
  j["self_intersecting"] = r.self_intersection.has_value();
  if (s) {
    j["smooth_thickness"] = s->thickness;
    j["smooth_ropelength"] = number(s->ropelength);
    j["smooth_length"] = s->length;
    j["smooth_converged"] = s->converged;
  }
  return j;
}

void add_contact_lists(const thickness::ThicknessReport& r, nlohmann::json& j) {
  nlohmann::json struts = nlohmann::json::array();
  for (const auto& c : r.struts) {
    struts.push_back({{"components", {c.comp_a, c.comp_b}},
                      {"edges", {c.edge_a, c.edge_b}},
                      {"positions", {c.s, c.t}},
                      {"length", c.distance}});
  }
  nlohmann::json kinks = nlohmann::json::array();
  for (const auto& k : r.kinks)
    kinks.push_back({{"component", k.component}, {"vertex", k.vertex}, {"side", k.side}, {"minrad", k.minrad}});
  j["strut_list"] = std::move(struts);
  j["kink_list"] = std::move(kinks);
  j["rho_g"] = r.rho_g;
}

nlohmann::json identification_json(const topology::Identification& id) {
  nlohmann::json j;
  j["components"] = id.components;
  j["crossings"] = id.crossings;
  j["projected_crossings"] = id.projected_crossings;
  j["type"] = id.type ? nlohmann::json(*id.type) : nlohmann::json();
  nlohmann::json names = nlohmann::json::array(), details = nlohmann::json::array();
  for (const auto& c : id.candidates) {
    names.push_back(c.name);
    details.push_back({{"name", c.name},
                       {"table_name", c.table_name},
                       {"mirror", c.mirror ? nlohmann::json(*c.mirror) : nlohmann::json()}});
  }
  j["candidates"] = names;
  j["candidate_details"] = details;
  j["mirror"] = id.mirror ? nlohmann::json(*id.mirror) : nlohmann::json();
  j["alexander"] = id.alexander.to_string("t");
  j["determinant"] = id.determinant;
  j["homfly"] = id.homfly_known ? nlohmann::json(id.homfly.to_string()) : nlohmann::json();
  j["jones"] = id.jones_known ? nlohmann::json(id.jones.to_string("t", 2)) : nlohmann::json();
  if (!id.homfly_known) j["homfly_error"] = id.homfly_error;
  if (!id.jones_known) j["jones_error"] = id.jones_error;
  j["invariants_used"] = id.homfly_known  ? nlohmann::json::array({"homfly", "linking_numbers"})
                         : id.jones_known ? nlohmann::json::array({"alexander", "jones", "linking_numbers"})
                                          : nlohmann::json::array({"alexander", "linking_numbers"});
  j["linking_numbers"] = id.linking_numbers;
  j["pd"] = id.pd;
  j["reidemeister_moves"] = {{"I", id.moves.reidemeister_1}, {"II", id.moves.reidemeister_2}};
  return j;
}

}  // namespace taut::report
