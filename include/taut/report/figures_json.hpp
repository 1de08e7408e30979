#pragma once
// The figures of a measured or identified curve as JSON: `taut measure --json`, `taut identify
// --json` and the Python module share them (field names are the user-facing contract,
// docs/file-formats.md, docs/identify.md).

#include <nlohmann/json.hpp>
#include <optional>

#include "taut/geom/link.hpp"
#include "taut/thickness/smooth_bound.hpp"
#include "taut/thickness/thickness.hpp"
#include "taut/topology/identify.hpp"

namespace taut::report {

/// components, vertices, edges, length, thickness, ropelength, minrad_min, strut_min_half,
/// struts, kinks, rho_g_min, constraint_thickness, tau, vb_gap, edge_length_max/min,
/// self_intersecting, and with a smooth bound smooth_thickness, smooth_ropelength, smooth_length,
/// smooth_converged. Unbounded values are null.
nlohmann::json measure_json(const geom::Link& link, const thickness::ThicknessReport& r,
                            const std::optional<thickness::SmoothBoundReport>& smooth = std::nullopt);

/// strut_list, kink_list (each a list of objects) and rho_g (per vertex), added to `j`.
void add_contact_lists(const thickness::ThicknessReport& r, nlohmann::json& j);

/// components, crossings, projected_crossings, type, candidates, candidate_details, mirror,
/// alexander, determinant, homfly (+ homfly_error), jones (+ jones_error), invariants_used,
/// linking_numbers, pd, reidemeister_moves.
nlohmann::json identification_json(const topology::Identification& id);

}  // namespace taut::report
