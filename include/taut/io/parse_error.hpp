#pragma once
// The one error type of curve readers: "FILE:LINE: what was expected".

#include <stdexcept>
#include <string>

namespace taut::io {

class ParseError : public std::runtime_error {
 public:
  /// line <= 0 means the error has no line (the message then names the component or field).
  ParseError(std::string file, int line, std::string message);
  const std::string& file() const { return file_; }
  int line() const { return line_; }
  const std::string& message() const { return message_; }

 private:
  std::string file_;
  int line_;
  std::string message_;
};

/// A token of a curve file with the line it came from (1-based).
struct Token {
  std::string text;
  int line = 0;
};

/// Quotes a token for an error message, escaping bytes that are not printable.
std::string quote_token(const std::string& text);

/// Parses a finite double; throws ParseError "expected <what>, found '...'" otherwise.
double parse_finite(const Token& token, const std::string& file, const std::string& what);
/// Parses an integer in [lo, hi]; throws ParseError otherwise.
long parse_integer(const Token& token, const std::string& file, const std::string& what, long lo,
                   long hi);

}  // namespace taut::io
