#include "taut/io/parse_error.hpp"

#include <charconv>
#include <cmath>
#include <cstdio>

namespace taut::io {

ParseError::ParseError(std::string file, int line, std::string message)
    : std::runtime_error(line > 0 ? file + ":" + std::to_string(line) + ": " + message
                                  : file + ": " + message),
      file_(std::move(file)),
      line_(line),
      message_(std::move(message)) {}

std::string quote_token(const std::string& text) {
  std::string out = "'";
  const size_t limit = 40;
  for (size_t i = 0; i < text.size() && i < limit; ++i) {
    const auto c = static_cast<unsigned char>(text[i]);
    if (c >= 0x20 && c < 0x7f) {
      out += static_cast<char>(c);
    } else {
      char buf[8];
      std::snprintf(buf, sizeof buf, "\\x%02x", c);
      out += buf;
    }
  }
  if (text.size() > limit) out += "...";
  return out + "'";
}

double parse_finite(const Token& token, const std::string& file, const std::string& what) {
  double value = 0;
  const char* first = token.text.data();
  const char* last = first + token.text.size();
  if (first != last && *first == '+') ++first;
  const auto [ptr, ec] = std::from_chars(first, last, value);
  if (ec != std::errc() || ptr != last)
    throw ParseError(file, token.line, "expected " + what + ", found " + quote_token(token.text));
  if (!std::isfinite(value))
    throw ParseError(file, token.line,
                     "expected " + what + " (a finite number), found " + quote_token(token.text));
  return value;
}

long parse_integer(const Token& token, const std::string& file, const std::string& what, long lo,
                   long hi) {
  long value = 0;
  const char* first = token.text.data();
  const char* last = first + token.text.size();
  const auto [ptr, ec] = std::from_chars(first, last, value);
  if (ec != std::errc() || ptr != last)
    throw ParseError(file, token.line,
                     "expected " + what + " (an integer), found " + quote_token(token.text));
  if (value < lo || value > hi)
    throw ParseError(file, token.line,
                     "expected " + what + " between " + std::to_string(lo) + " and " +
                         std::to_string(hi) + ", found " + token.text);
  return value;
}

}  // namespace taut::io
