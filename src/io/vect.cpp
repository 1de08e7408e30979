// Geomview VECT, as read and written by plCurve:
//   VECT / npolylines nvertices ncolors / nv[i] (negative = closed) / nc[i] / xyz... / rgba...
// '#' starts a comment anywhere; ridgerunner's "# Constraint ..." lines are kept.

#include <fmt/format.h>

#include <cstdlib>
#include <string_view>

#include "taut/io/curve_file.hpp"
#include "taut/io/parse_error.hpp"

namespace taut::io {
namespace {

constexpr long kMaxPolylines = 10'000'000;
constexpr long kMaxVertices = 100'000'000;

struct Tokens {
  std::vector<Token> list;
  size_t next = 0;
  int last_line = 1;
  std::vector<std::string> constraints;
};

Tokens tokenize(const std::string& text) {
  Tokens t;
  int line = 1;
  size_t i = 0;
  while (i < text.size()) {
    const char c = text[i];
    if (c == '\n') {
      ++line;
      ++i;
    } else if (c == ' ' || c == '\t' || c == '\r' || c == '\f' || c == '\v') {
      ++i;
    } else if (c == '#') {
      const size_t end = text.find('\n', i);
      const std::string comment = text.substr(i, end == std::string::npos ? end : end - i);
      if (comment.rfind("# Constraint", 0) == 0 || comment.rfind("#Constraint", 0) == 0)
        t.constraints.push_back(comment);
      i = end == std::string::npos ? text.size() : end;
    } else {
      size_t j = i;
      while (j < text.size() &&
             std::string_view(" \t\r\n\f\v#").find(text[j]) == std::string_view::npos)
        ++j;
      t.list.push_back({text.substr(i, j - i), line});
      i = j;
    }
  }
  t.last_line = t.list.empty() ? 1 : t.list.back().line;  // where the data stops
  return t;
}

const Token& take(Tokens& t, const std::string& name, const std::string& what) {
  if (t.next >= t.list.size())
    throw ParseError(name, t.last_line, "expected " + what + ", found end of file");
  return t.list[t.next++];
}

}  // namespace

geom::Link read_vect(const std::string& text, const std::string& name) {
  Tokens t = tokenize(text);
  const Token& head = take(t, name, "the 'VECT' header");
  if (head.text != "VECT")
    throw ParseError(name, head.line,
                     "expected the 'VECT' header, found " + quote_token(head.text));
  const long npoly = parse_integer(take(t, name, "the number of polylines"), name,
                                   "the number of polylines", 1, kMaxPolylines);
  const Token& nv_tok = take(t, name, "the number of vertices");
  const long nvert = parse_integer(nv_tok, name, "the number of vertices", 1, kMaxVertices);
  const Token& nc_tok = take(t, name, "the number of colours");
  const long ncol = parse_integer(nc_tok, name, "the number of colours", 0, kMaxVertices);
  // Every count and coordinate is a token, so a short file is detected before allocating.
  auto require = [&](long tokens) {
    if (t.list.size() - t.next >= static_cast<size_t>(tokens)) return;
    throw ParseError(name, t.list.back().line,
                     fmt::format("expected {} polylines with {} vertices and {} colours; the "
                                 "file ends early (truncated?)",
                                 npoly, nvert, ncol));
  };
  require(2 * npoly);

  geom::Link link;
  long vsum = 0;
  for (long k = 0; k < npoly; ++k) {
    const Token& tok = take(t, name, "a polyline vertex count");
    const long nv =
        parse_integer(tok, name, "a polyline vertex count", -kMaxVertices, kMaxVertices);
    if (nv == 0) throw ParseError(name, tok.line, "expected a non-zero polyline vertex count");
    geom::Component c;
    c.closed = nv < 0;
    c.vertices.resize(std::labs(nv), 3);
    vsum += std::labs(nv);
    link.components.push_back(std::move(c));
  }
  if (vsum != nvert) {
    throw ParseError(
        name, nv_tok.line,
        fmt::format("the header says {} vertices but the polylines have {}", nvert, vsum));
  }
  std::vector<long> ncolors(npoly);
  std::vector<long> drop_colors;
  long csum = 0;
  for (long k = 0; k < npoly; ++k) {
    const Token& tok = take(t, name, "a polyline colour count");
    const long nv = link.components[k].vertex_count();
    ncolors[k] = parse_integer(tok, name, "a polyline colour count", 0, kMaxVertices);
    // Geomview defines 0, 1 or one colour per vertex; plCurve writes other counts (its tight-knot
    // data: 360 colours on 523 vertices). Colours do not matter to taut: read them, keep none.
    if (ncolors[k] != 0 && ncolors[k] != 1 && ncolors[k] != nv) {
      link.reading_notes.push_back(fmt::format(
          "{}:{}: polyline {} has {} colours for {} vertices (expected 0, 1 or {}); its colours are ignored", name,
          tok.line, k, ncolors[k], nv, nv));
      drop_colors.push_back(k);
    }
    csum += ncolors[k];
  }
  if (csum != ncol) {
    throw ParseError(
        name, nc_tok.line,
        fmt::format("the header says {} colours but the polylines have {}", ncol, csum));
  }
  require(3 * nvert + 4 * ncol);
  for (auto& c : link.components) {
    for (int i = 0; i < c.vertex_count(); ++i)
      for (int d = 0; d < 3; ++d)
        c.vertices(i, d) = parse_finite(take(t, name, "a coordinate"), name, "a coordinate");
  }
  for (long k = 0; k < npoly; ++k) {
    for (long i = 0; i < ncolors[k]; ++i) {
      double rgba[4];
      for (double& x : rgba)
        x = parse_finite(take(t, name, "a colour"), name, "a colour component");
      link.components[k].colors.push_back({rgba[0], rgba[1], rgba[2], rgba[3]});
    }
  }
  if (t.next < t.list.size()) {
    const Token& extra = t.list[t.next];
    throw ParseError(
        name, extra.line,
        "expected end of file after the last colour, found " + quote_token(extra.text));
  }
  for (const long k : drop_colors) link.components[static_cast<size_t>(k)].colors.clear();
  link.constraint_lines = std::move(t.constraints);
  return link;
}

std::string write_vect(const geom::Link& link, int digits) {
  std::string out = "VECT\n";
  for (const auto& line : link.constraint_lines) out += line + "\n";
  size_t ncol = 0;
  for (const auto& c : link.components) ncol += c.colors.size();
  out += fmt::format("{} {} {}\n", link.component_count(), link.vertex_count(), ncol);
  for (const auto& c : link.components)
    out += fmt::format("{} ", c.closed ? -c.vertex_count() : c.vertex_count());
  out.back() = '\n';
  for (const auto& c : link.components) out += fmt::format("{} ", c.colors.size());
  out.back() = '\n';
  out += "\n";
  for (const auto& c : link.components)
    for (int i = 0; i < c.vertex_count(); ++i)
      out += fmt::format("{:.{}g} {:.{}g} {:.{}g}\n", c.vertices(i, 0), digits, c.vertices(i, 1), digits,
                         c.vertices(i, 2), digits);
  if (ncol > 0) out += "\n";
  for (const auto& c : link.components)
    for (const auto& col : c.colors)
      out += fmt::format("{} {} {} {}\n", col.r, col.g, col.b, col.a);
  return out;
}

}  // namespace taut::io
