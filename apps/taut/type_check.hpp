#pragma once
// The knot-type check of the run commands (tighten, adsorb, inflate): the library's
// (topology/type_check.hpp), for P2 curves too, and its line in the printout.

#include <fmt/format.h>
#include <nlohmann/json.hpp>
#include <optional>
#include <string>

#include "taut/fem/p2_curve.hpp"
#include "taut/geom/link.hpp"
#include "taut/topology/identify.hpp"
#include "taut/topology/type_check.hpp"

namespace taut::cli {

using topology::add_type_check;
using topology::identify_quietly;

/// identify_quietly for a P2 curve, sampled at 4 points per element.
inline std::optional<topology::Identification> identify_quietly(const fem::P2Curve& curve) {
  geom::Link l;
  l.components.push_back(fem::sample(curve, 4));
  return identify_quietly(l);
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
