#pragma once
// The knot-type check of a run's summary (tighten, adsorb, inflate): the type of the start and of the
// result, identified from their invariants, and whether they agree.

#include <fmt/format.h>
#include <nlohmann/json.hpp>
#include <optional>
#include <string>

#include "taut/fem/p2_curve.hpp"
#include "taut/geom/link.hpp"
#include "taut/topology/identify.hpp"

namespace taut::cli {

/// The knot or link type of a curve, or nothing when it cannot be identified (the run goes on).
inline std::optional<topology::Identification> identify_quietly(const geom::Link& link) {
  try {
    return topology::identify(link);
  } catch (const std::exception&) {
    return std::nullopt;
  }
}

/// The same for a P2 curve, sampled at 4 points per element.
inline std::optional<topology::Identification> identify_quietly(const fem::P2Curve& curve) {
  geom::Link l;
  l.components.push_back(fem::sample(curve, 4));
  return identify_quietly(l);
}

/// type_initial, type_final, type_preserved (null when either type is unknown, or for an open
/// arc: its type is that of its direct closure, which moving the arc may change without any
/// strand passage).
inline void add_type_check(nlohmann::json& j, const std::optional<topology::Identification>& before,
                           const std::optional<topology::Identification>& after, bool open) {
  auto name = [](const std::optional<topology::Identification>& id) {
    return id ? nlohmann::json(topology::describe(*id)) : nlohmann::json();
  };
  j["type_initial"] = name(before);
  j["type_final"] = name(after);
  j["type_preserved"] = before && after && !open ? nlohmann::json(topology::same_type(*before, *after))
                                                 : nlohmann::json();
}

/// "type 3_1 -> 3_1 (invariants preserved)\n" for the run's printout ("" when either is unknown).
inline std::string type_line(const std::optional<topology::Identification>& before,
                             const std::optional<topology::Identification>& after, bool open) {
  if (!before || !after) return "";
  return fmt::format("type {} -> {}{}\n", topology::describe(*before), topology::describe(*after),
                     open ? " (of the direct closure: open curves keep no knot type)"
                     : topology::same_type(*before, *after) ? " (invariants preserved)"
                                                            : " (INVARIANTS CHANGED)");
}

}  // namespace taut::cli
