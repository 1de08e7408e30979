#pragma once
// (Private to src/report.) Text placed into the pages: escaped for HTML, or kept from closing the
// <script> element it is inside.

#include <fmt/format.h>

#include <string>

namespace taut::report::detail {

inline std::string escape_html(const std::string& s) {
  std::string out;
  for (char c : s) {
    switch (c) {
      case '<': out += "&lt;"; break;
      case '>': out += "&gt;"; break;
      case '&': out += "&amp;"; break;
      case '"': out += "&quot;"; break;
      default: out += c;
    }
  }
  return out;
}

inline std::string inside_script(std::string text) {
  for (size_t at = 0; (at = text.find("</", at)) != std::string::npos; at += 3) text.replace(at, 2, "<\\/");
  return text;
}

// The head of a self-contained page: no request is allowed (the Content-Security-Policy forbids
// every source but inline scripts, inline styles and data:/blob: images).
inline std::string page_head(const std::string& title, const char* style) {
  return "<!DOCTYPE html>\n<html lang=\"en\">\n<head>\n<meta charset=\"utf-8\">\n"
         "<meta http-equiv=\"Content-Security-Policy\" content=\"default-src 'none'; script-src 'unsafe-inline'; "
         "style-src 'unsafe-inline'; img-src data: blob:\">\n"
         "<meta name=\"viewport\" content=\"width=device-width, initial-scale=1\">\n" +
         fmt::format("<title>{}</title>\n<style>{}</style>\n</head>\n<body>\n", escape_html(title), style);
}

// The end of a page: a script (the viewer's) and the closing tags.
inline std::string page_end(const std::string& script) {
  return "<script>" + inside_script(script) + "</script>\n</body>\n</html>\n";
}

}  // namespace taut::report::detail
