#include "taut/atlas/starts.hpp"

#include <algorithm>
#include <stdexcept>

#include "taut/catalog/diagram_curve.hpp"
#include "taut/geom/resample.hpp"

namespace taut::atlas {

geom::Link atlas_start(const geom::Link& input) {
  const bool stick = std::any_of(input.components.begin(), input.components.end(),
                                 [](const geom::Component& c) { return c.vertex_count() < kStickVertices; });
  if (!stick) return input;
  try {
    return catalog::redraw_from_diagram(input, 3);
  } catch (const std::exception&) {
  }
  geom::Link rounded = input;
  try {
    for (auto& c : rounded.components)
      if (c.closed && c.vertex_count() < kStickVertices) c = geom::round_corners(c, 0.4, 3, false);
  } catch (const std::invalid_argument&) {
    throw std::invalid_argument("the polygon meets itself (its strands intersect or touch): it is not a knot or link");
  }
  return rounded;
}

}  // namespace taut::atlas
