#pragma once
// The knot-type check of a run's summary (tighten, adsorb, inflate): the type of the start and of the
// result, identified from their invariants, and whether they agree.

#include <nlohmann/json.hpp>
#include <optional>

#include "taut/geom/link.hpp"
#include "taut/topology/identify.hpp"

namespace taut::topology {

/// The knot or link type of a curve, or nothing when it cannot be identified (the run goes on).
inline std::optional<Identification> identify_quietly(const geom::Link& link) {
  try {
    return identify(link);
  } catch (const std::exception&) {
    return std::nullopt;
  }
}

/// type_initial, type_final, type_preserved (null when either type is unknown, or for an open
/// arc: its type is that of its direct closure, which moving the arc may change without any
/// strand passage).
inline void add_type_check(nlohmann::json& j, const std::optional<Identification>& before,
                           const std::optional<Identification>& after, bool open) {
  auto name = [](const std::optional<Identification>& id) {
    return id ? nlohmann::json(describe(*id)) : nlohmann::json();
  };
  j["type_initial"] = name(before);
  j["type_final"] = name(after);
  j["type_preserved"] = before && after && !open ? nlohmann::json(same_type(*before, *after)) : nlohmann::json();
}

}  // namespace taut::topology
