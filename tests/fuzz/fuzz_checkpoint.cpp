// libFuzzer target: tightening checkpoints (tighten::parse_checkpoint: JSON holding the plan, the
// engine's memory and VECT curves), and the checkpoint written back from what was read.
#include <stdexcept>

#include "fuzz_target.hpp"
#include "taut/io/parse_error.hpp"
#include "taut/tighten/run_directory.hpp"

extern "C" int LLVMFuzzerTestOneInput(const uint8_t* data, size_t size) {
  using namespace taut;
  try {
    const tighten::PipelineState st = tighten::parse_checkpoint(fuzz::as_text(data, size), "checkpoint.json");
    const tighten::PipelineState again = tighten::parse_checkpoint(tighten::state_to_json(st).dump(), "again");
    if (again.stage != st.stage || again.attempts.size() != st.attempts.size()) std::abort();
  } catch (const io::ParseError&) {
  } catch (const std::invalid_argument&) {
  }
  return 0;
}
