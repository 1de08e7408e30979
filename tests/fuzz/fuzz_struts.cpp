// libFuzzer target: strut files (io::read_struts), checked against a trefoil, and a round trip.
#include "fuzz_target.hpp"
#include "taut/catalog/builtin.hpp"
#include "taut/io/parse_error.hpp"
#include "taut/io/struts_file.hpp"

extern "C" int LLVMFuzzerTestOneInput(const uint8_t* data, size_t size) {
  using namespace taut;
  static const geom::Link trefoil = catalog::builtin_curve("trefoil:24");
  try {
    const io::StrutsFile file = io::read_struts(fuzz::as_text(data, size), "fuzz.struts");
    const io::StrutsFile again = io::read_struts(io::write_struts(file), "again");
    if (again.struts.size() != file.struts.size() || again.kinks.size() != file.kinks.size()) std::abort();
    io::check_struts_fit(file, trefoil, "fuzz.struts");
  } catch (const io::ParseError&) {
  }
  return 0;
}
