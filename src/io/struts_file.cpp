#include "taut/io/struts_file.hpp"

#include <fmt/format.h>

#include <filesystem>
#include <fstream>
#include <sstream>

#include "taut/io/parse_error.hpp"

namespace taut::io {
namespace {

constexpr long kMaxRecords = 100'000'000;
constexpr long kMaxIndex = 2'000'000'000;

// The non-blank lines of a file, split into fields, '#' starting a comment.
std::vector<std::vector<Token>> record_lines(const std::string& text) {
  std::vector<std::vector<Token>> out;
  std::istringstream in(text);
  std::string line;
  int number = 0;
  while (std::getline(in, line)) {
    ++number;
    if (const size_t hash = line.find('#'); hash != std::string::npos) line.resize(hash);
    std::istringstream words(line);
    std::vector<Token> fields;
    for (std::string w; words >> w;) fields.push_back({w, number});
    if (!fields.empty()) out.push_back(std::move(fields));
  }
  return out;
}

void expect_fields(const std::vector<Token>& f, size_t n, const std::string& name, const char* what) {
  if (f.size() != n)
    throw ParseError(name, f.front().line, fmt::format("expected {} ({} fields), found {} fields", what, n, f.size()));
}

int index_field(const Token& t, const std::string& name, const char* what) {
  return static_cast<int>(parse_integer(t, name, what, 0, kMaxIndex));
}

}  // namespace

StrutsFile read_struts(const std::string& text, const std::string& name) {
  const auto lines = record_lines(text);
  if (lines.empty() || lines[0].size() != 1 || lines[0][0].text != "STRUTS")
    throw ParseError(name, lines.empty() ? 1 : lines[0][0].line,
                     "expected the 'STRUTS' header" +
                         (lines.empty() ? std::string(", found an empty file") : ", found " + quote_token(lines[0][0].text)));
  if (lines.size() < 2) throw ParseError(name, lines[0][0].line, "expected 'NSTRUTS NKINKS' after the header, found end of file");
  expect_fields(lines[1], 2, name, "the counts 'NSTRUTS NKINKS'");
  const long nstruts = parse_integer(lines[1][0], name, "the number of struts", 0, kMaxRecords);
  const long nkinks = parse_integer(lines[1][1], name, "the number of kinks", 0, kMaxRecords);
  const size_t wanted = 2 + static_cast<size_t>(nstruts + nkinks);
  if (lines.size() != wanted)
    throw ParseError(name, lines.back().back().line,
                     fmt::format("the counts say {} struts and {} kinks; the file has {} record lines", nstruts,
                                 nkinks, lines.size() - 2));
  StrutsFile out;
  out.struts.reserve(static_cast<size_t>(nstruts));
  for (long k = 0; k < nstruts; ++k) {
    const auto& f = lines[2 + static_cast<size_t>(k)];
    expect_fields(f, 8, name, "a strut 'COMP_A COMP_B EDGE_A EDGE_B S T LENGTH COMPRESSION'");
    StrutRecord r;
    r.comp_a = index_field(f[0], name, "a component");
    r.comp_b = index_field(f[1], name, "a component");
    r.edge_a = index_field(f[2], name, "an edge");
    r.edge_b = index_field(f[3], name, "an edge");
    r.s = parse_finite(f[4], name, "a position along an edge");
    r.t = parse_finite(f[5], name, "a position along an edge");
    if (r.s < 0 || r.s > 1 || r.t < 0 || r.t > 1)
      throw ParseError(name, f[4].line, "expected positions S and T along the edges in [0, 1]");
    r.length = parse_finite(f[6], name, "a strut length");
    if (r.length < 0) throw ParseError(name, f[6].line, "expected a strut length >= 0, found " + f[6].text);
    r.compression = parse_finite(f[7], name, "a compression");
    out.struts.push_back(r);
  }
  out.kinks.reserve(static_cast<size_t>(nkinks));
  for (long k = 0; k < nkinks; ++k) {
    const auto& f = lines[2 + static_cast<size_t>(nstruts + k)];
    expect_fields(f, 4, name, "a kink 'COMPONENT VERTEX MINRAD COMPRESSION'");
    KinkRecord r;
    r.component = index_field(f[0], name, "a component");
    r.vertex = index_field(f[1], name, "a vertex");
    r.minrad = parse_finite(f[2], name, "a MinRad");
    if (r.minrad < 0) throw ParseError(name, f[2].line, "expected a MinRad >= 0, found " + f[2].text);
    r.compression = parse_finite(f[3], name, "a compression");
    out.kinks.push_back(r);
  }
  return out;
}

void check_struts_fit(const StrutsFile& file, const geom::Link& link, const std::string& name) {
  // Records are lines 3, 4, ... of a file without comments or blank lines: the index names the record.
  auto fail = [&](size_t record, const std::string& what) {
    throw ParseError(name, 0, fmt::format("record {} (0-based, struts first): {}", record, what));
  };
  auto edges = [&](int comp) {
    const auto& c = link.components[static_cast<size_t>(comp)];
    return c.closed ? c.vertex_count() : c.vertex_count() - 1;
  };
  const int ncomp = link.component_count();
  for (size_t k = 0; k < file.struts.size(); ++k) {
    const auto& s = file.struts[k];
    if (s.comp_a >= ncomp || s.comp_b >= ncomp)
      fail(k, fmt::format("component {} or {} of a curve with {}", s.comp_a, s.comp_b, ncomp));
    if (s.edge_a >= edges(s.comp_a) || s.edge_b >= edges(s.comp_b))
      fail(k, fmt::format("edge {} of component {} or edge {} of component {} is not in the curve", s.edge_a,
                          s.comp_a, s.edge_b, s.comp_b));
  }
  for (size_t k = 0; k < file.kinks.size(); ++k) {
    const auto& kk = file.kinks[k];
    if (kk.component >= ncomp || kk.vertex >= link.components[static_cast<size_t>(kk.component)].vertex_count())
      fail(file.struts.size() + k, fmt::format("vertex {} of component {} is not in the curve", kk.vertex, kk.component));
  }
}

StrutsFile read_struts_file(const std::string& path) {
  std::ifstream in(path, std::ios::binary);
  std::error_code ec;
  if (!in || std::filesystem::is_directory(path, ec)) throw ParseError(path, 0, "cannot open the file for reading");
  std::ostringstream buf;
  buf << in.rdbuf();
  return read_struts(buf.str(), path);
}

std::string write_struts(const StrutsFile& file) {
  std::string out = fmt::format("STRUTS\n{} {}\n", file.struts.size(), file.kinks.size());
  for (const auto& s : file.struts)
    out += fmt::format("{} {} {} {} {:.17g} {:.17g} {:.17g} {:.17g}\n", s.comp_a, s.comp_b, s.edge_a, s.edge_b, s.s,
                       s.t, s.length, s.compression);
  for (const auto& k : file.kinks)
    out += fmt::format("{} {} {:.17g} {:.17g}\n", k.component, k.vertex, k.minrad, k.compression);
  return out;
}

}  // namespace taut::io
