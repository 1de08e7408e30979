#pragma once
// Curve arguments of the CLI: a file (format from the extension or --format) or builtin:NAME.

#include <string>

#include "taut/catalog/builtin.hpp"
#include "taut/geom/link.hpp"
#include "taut/io/curve_file.hpp"

namespace taut::cli {

/// Throws io::ParseError for bad files and std::invalid_argument for bad names or formats;
/// the link is validated.
inline geom::Link load_curve(const std::string& input, const std::string& format) {
  const std::string prefix = "builtin:";
  geom::Link link;
  if (input.rfind(prefix, 0) == 0) {
    link = catalog::builtin_curve(input.substr(prefix.size()));
  } else if (format.empty()) {
    link = io::read_curve_file(input);
  } else {
    link = io::read_curve_file(input, io::parse_format(format));
  }
  geom::validate_link(link);
  return link;
}

}  // namespace taut::cli
