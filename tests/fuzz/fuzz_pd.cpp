// libFuzzer target: PD codes in their three spellings (topology::parse_pd_code), then the checks
// that build the diagram (topology::diagram_from_pd).
#include "fuzz_target.hpp"
#include "taut/io/parse_error.hpp"
#include "taut/topology/pd_code.hpp"

extern "C" int LLVMFuzzerTestOneInput(const uint8_t* data, size_t size) {
  using namespace taut;
  const std::string text = fuzz::as_text(data, size);
  topology::looks_like_pd_code(text);
  try {
    const topology::PdCode code = topology::parse_pd_code(text, "fuzz");
    topology::diagram_from_pd(code, "fuzz");
  } catch (const io::ParseError&) {
  }
  return 0;
}
