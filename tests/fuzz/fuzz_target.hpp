#pragma once
// What every fuzz target of tests/fuzz/ shares: the input as text, and the rule that a parser may
// refuse input only with the errors its header documents (any other exception, crash, hang or
// sanitizer report is a finding).

#include <cstddef>
#include <cstdint>
#include <cstdlib>
#include <string>

#include <stdexcept>

#include "taut/geom/link.hpp"
#include "taut/io/curve_file.hpp"
#include "taut/io/parse_error.hpp"

namespace taut::fuzz {

inline std::string as_text(const uint8_t* data, size_t size) {
  return std::string(reinterpret_cast<const char*>(data), size);
}

/// A parsed curve must be what its writer writes back and its reader reads again.
template <class Write, class Read>
void check_round_trip(const geom::Link& link, Write write, Read read) {
  const geom::Link again = read(write(link));
  if (again.component_count() != link.component_count() || again.vertex_count() != link.vertex_count()) std::abort();
  for (int k = 0; k < link.component_count(); ++k)
    if (again.components[k].closed != link.components[k].closed ||
        again.components[k].vertices != link.components[k].vertices)
      std::abort();
}

/// A curve reader's target: parse in `format`, validate, and round-trip through the format's
/// writer and reader.
inline int curve_reader_target(const uint8_t* data, size_t size, io::CurveFormat format) {
  try {
    const geom::Link link = io::parse_curve(as_text(data, size), format, "fuzz");
    geom::validate_link(link);
    check_round_trip(
        link, [&](const geom::Link& l) { return io::format_curve(l, format); },
        [&](const std::string& t) { return io::parse_curve(t, format, "again"); });
  } catch (const io::ParseError&) {
  } catch (const std::invalid_argument&) {  // validate_link
  }
  return 0;
}

}  // namespace taut::fuzz
