// libFuzzer target: the VECT reader (io::read_vect), then validation and a round trip.
#include "fuzz_target.hpp"

extern "C" int LLVMFuzzerTestOneInput(const uint8_t* data, size_t size) {
  return taut::fuzz::curve_reader_target(data, size, taut::io::CurveFormat::vect);
}
