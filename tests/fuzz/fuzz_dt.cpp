// libFuzzer target: DT codes (catalog::parse_dt_code) and their planar realisation
// (catalog::pd_from_dt), whose PD code must pass the diagram checks.
#include <stdexcept>

#include "fuzz_target.hpp"
#include "taut/catalog/diagram_curve.hpp"
#include "taut/io/parse_error.hpp"
#include "taut/topology/pd_code.hpp"

extern "C" int LLVMFuzzerTestOneInput(const uint8_t* data, size_t size) {
  using namespace taut;
  try {
    const std::vector<int> dt = catalog::parse_dt_code(fuzz::as_text(data, size));
    const topology::PdCode pd = catalog::pd_from_dt(dt);
    topology::diagram_from_pd(pd, "fuzz");  // a realised code is a valid diagram: ParseError is a finding
  } catch (const std::invalid_argument&) {
  }
  return 0;
}
