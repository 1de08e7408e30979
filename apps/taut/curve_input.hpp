#pragma once
// Curve arguments of the CLI: a file (format from the extension or --format) or builtin:NAME.

#include <algorithm>
#include <iostream>
#include <regex>
#include <optional>
#include <stdexcept>
#include <string>

#include "taut/catalog/curve_spec.hpp"
#include "taut/geom/link.hpp"
#include "taut/io/curve_file.hpp"
#include "taut/io/parse_error.hpp"

namespace taut::cli {

/// The curve of a command-line argument in the one grammar of catalog/curve_spec.hpp (a file, "-",
/// a catalog name, dt:, pd:, a table name), its reading notes printed as warnings. Throws
/// io::ParseError for bad files and std::invalid_argument for bad names or formats; the link is
/// validated.
inline geom::Link load_curve(const std::string& input, const std::string& format) {
  geom::Link link = catalog::curve_of_spec(input, {format, ""});
  for (const auto& note : link.reading_notes) std::cerr << "warning: " << note << "\n";
  return link;
}

/// load_curve, or the one-line error on stderr and nothing.
inline std::optional<geom::Link> load_curve_or_report(const std::string& input,
                                                      const std::string& format) {
  try {
    return load_curve(input, format);
  } catch (const io::ParseError& e) {
    std::cerr << e.what() << "\n";
  } catch (const std::invalid_argument& e) {
    std::cerr << input << ": " << e.what() << "\n";
  }
  return std::nullopt;
}

/// The library's message about an options field in the CLI's words: "TightenOptions.max_steps must
/// be >= 0" -> "--max-steps must be >= 0" (the flags are the fields' names with dashes; a message
/// that names its flag already keeps it once).
inline std::string in_flag_terms(const std::string& message) {
  static const std::regex field(R"(\b[A-Z][A-Za-z]*Options\.([a-z_.]+[a-z]))");
  std::smatch m;
  if (!std::regex_search(message, m, field)) return message;
  std::string flag = "--" + m[1].str();
  std::replace(flag.begin(), flag.end(), '_', '-');
  std::replace(flag.begin(), flag.end(), '.', '-');
  std::string out = m.prefix().str() + flag + m.suffix().str();
  const std::string twice = flag + " (" + flag + ")";
  if (const size_t at = out.find(twice); at != std::string::npos) out.replace(at, twice.size(), flag);
  return out;
}

/// Validates options structs, or prints "taut COMMAND: what is wrong" (in the flags' names) and
/// returns false.
template <class... Options>
bool options_valid_or_report(const char* command, const Options&... options) {
  try {
    (options.validate(), ...);
    return true;
  } catch (const std::invalid_argument& e) {
    std::cerr << "taut " << command << ": " << in_flag_terms(e.what()) << "\n";
    return false;
  }
}

}  // namespace taut::cli
