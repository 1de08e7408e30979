// taut's JSON curve file:
//   {"format": "taut-curve", "version": 1,
//    "components": [{"closed": true, "vertices": [[x, y, z], ...], "colors": [[r, g, b, a]]}],
//    "constraints": ["# Constraint ..."]}

#include <algorithm>
#include <cmath>
#include <nlohmann/json.hpp>

#include "taut/io/curve_file.hpp"
#include "taut/io/parse_error.hpp"

namespace taut::io {
namespace {

using nlohmann::json;

int line_of_byte(const std::string& text, size_t byte) {
  const size_t end = std::min(byte, text.size());
  return 1 +
         static_cast<int>(std::count(text.begin(), text.begin() + static_cast<long>(end), '\n'));
}

double number_at(const json& v, const std::string& name, const std::string& where) {
  if (!v.is_number()) throw ParseError(name, 0, where + ": expected a number");
  const double x = v.get<double>();
  if (!std::isfinite(x)) throw ParseError(name, 0, where + ": expected a finite number");
  return x;
}

geom::Component component_from(const json& j, const std::string& name, const std::string& where) {
  if (!j.is_object()) throw ParseError(name, 0, where + ": expected an object");
  geom::Component c;
  const auto closed = j.find("closed");
  if (closed != j.end() && !closed->is_boolean())
    throw ParseError(name, 0, where + ".closed: expected true or false");
  c.closed = closed == j.end() || closed->get<bool>();
  const auto verts = j.find("vertices");
  if (verts == j.end() || !verts->is_array())
    throw ParseError(name, 0, where + ".vertices: expected an array of [x, y, z]");
  c.vertices.resize(static_cast<long>(verts->size()), 3);
  for (size_t i = 0; i < verts->size(); ++i) {
    const std::string at = where + ".vertices[" + std::to_string(i) + "]";
    const json& v = (*verts)[i];
    if (!v.is_array() || v.size() != 3) throw ParseError(name, 0, at + ": expected [x, y, z]");
    for (int d = 0; d < 3; ++d) c.vertices(static_cast<long>(i), d) = number_at(v[d], name, at);
  }
  if (const auto cols = j.find("colors"); cols != j.end()) {
    if (!cols->is_array()) throw ParseError(name, 0, where + ".colors: expected an array");
    for (size_t i = 0; i < cols->size(); ++i) {
      const std::string at = where + ".colors[" + std::to_string(i) + "]";
      const json& v = (*cols)[i];
      if (!v.is_array() || v.size() != 4) throw ParseError(name, 0, at + ": expected [r, g, b, a]");
      c.colors.push_back({number_at(v[0], name, at), number_at(v[1], name, at),
                          number_at(v[2], name, at), number_at(v[3], name, at)});
    }
    const size_t n = c.colors.size();
    if (n != 0 && n != 1 && n != static_cast<size_t>(c.vertex_count()))
      throw ParseError(name, 0, where + ".colors: expected 0, 1 or one colour per vertex");
  }
  return c;
}

}  // namespace

geom::Link read_json(const std::string& text, const std::string& name) {
  json doc;
  try {
    doc = json::parse(text);
  } catch (const json::parse_error& e) {
    std::string what = e.what();
    const size_t cut = what.find("syntax error");
    throw ParseError(
        name, line_of_byte(text, e.byte),
        "expected valid JSON: " + (cut == std::string::npos ? what : what.substr(cut)));
  } catch (const json::out_of_range& e) {
    // A number beyond double's range (1e999): the library names the token, not its place.
    const std::string what = e.what();
    const size_t open = what.find('\''), close = what.rfind('\'');
    const std::string token = open < close ? what.substr(open + 1, close - open - 1) : "";
    const size_t at = token.empty() ? std::string::npos : text.find(token);
    throw ParseError(name, at == std::string::npos ? 0 : line_of_byte(text, at + 1),
                     "expected a finite number" + (token.empty() ? std::string() : ", found " + token));
  }
  if (!doc.is_object() || !doc.contains("components") || !doc["components"].is_array())
    throw ParseError(name, 1, "expected an object with a \"components\" array");
  geom::Link link;
  const json& comps = doc["components"];
  for (size_t k = 0; k < comps.size(); ++k)
    link.components.push_back(
        component_from(comps[k], name, "components[" + std::to_string(k) + "]"));
  if (const auto cons = doc.find("constraints"); cons != doc.end()) {
    if (!cons->is_array()) throw ParseError(name, 0, "constraints: expected an array of strings");
    for (const auto& s : *cons) {
      if (!s.is_string()) throw ParseError(name, 0, "constraints: expected an array of strings");
      link.constraint_lines.push_back(s.get<std::string>());
    }
  }
  return link;
}

std::string write_json(const geom::Link& link) {
  json doc;
  doc["format"] = "taut-curve";
  doc["version"] = 1;
  doc["components"] = json::array();
  for (const auto& c : link.components) {
    json jc;
    jc["closed"] = c.closed;
    jc["vertices"] = json::array();
    for (int i = 0; i < c.vertex_count(); ++i)
      jc["vertices"].push_back({c.vertices(i, 0), c.vertices(i, 1), c.vertices(i, 2)});
    if (!c.colors.empty()) {
      jc["colors"] = json::array();
      for (const auto& col : c.colors) jc["colors"].push_back({col.r, col.g, col.b, col.a});
    }
    doc["components"].push_back(std::move(jc));
  }
  if (!link.constraint_lines.empty()) doc["constraints"] = link.constraint_lines;
  return doc.dump(1) + "\n";
}

}  // namespace taut::io
