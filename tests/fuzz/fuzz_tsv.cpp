// libFuzzer target: the TSV/XYZ/CSV reader (io::read_tsv), then validation and a round trip.
#include <stdexcept>

#include "fuzz_target.hpp"
#include "taut/io/curve_file.hpp"
#include "taut/io/parse_error.hpp"

extern "C" int LLVMFuzzerTestOneInput(const uint8_t* data, size_t size) {
  using namespace taut;
  try {
    const geom::Link link = io::parse_curve(fuzz::as_text(data, size), io::CurveFormat::tsv, "fuzz.tsv");
    geom::validate_link(link);
    fuzz::check_round_trip(link, io::write_tsv, [](const std::string& t) { return io::read_tsv(t, "again"); });
  } catch (const io::ParseError&) {
  } catch (const std::invalid_argument&) {  // validate_link
  }
  return 0;
}
