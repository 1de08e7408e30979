// libFuzzer target: the TSV/XYZ/CSV reader (io::read_tsv), then validation and a round trip.
#include "fuzz_target.hpp"

extern "C" int LLVMFuzzerTestOneInput(const uint8_t* data, size_t size) {
  return taut::fuzz::curve_reader_target(data, size, taut::io::CurveFormat::tsv);
}
