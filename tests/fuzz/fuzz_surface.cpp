// libFuzzer target: surface specs (surface::make_surface: "sphere:R,...", "torus:R,r", "expr:F"),
// then the surface's value and gradient at a few points.
#include <stdexcept>

#include "fuzz_target.hpp"
#include "taut/surface/surface.hpp"

extern "C" int LLVMFuzzerTestOneInput(const uint8_t* data, size_t size) {
  using namespace taut;
  const std::string text = fuzz::as_text(data, size);
  // The input is an expression unless it names a kind itself.
  const std::string spec = text.find(':') == std::string::npos ? "expr:" + text : text;
  try {
    const auto s = surface::make_surface(spec);
    for (const double x : {0.0, 0.5, -1.25, 3.0}) {
      const geom::Vec3 p(x, 0.25 - x, 1.0 + x * x);
      (void)s->value(p);
      (void)s->gradient(p);
    }
  } catch (const std::invalid_argument&) {
  }
  return 0;
}
