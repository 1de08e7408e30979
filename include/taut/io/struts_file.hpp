#pragma once
// Strut files (.struts), as taut tighten writes final.struts and ridgerunner writes its strut
// lists: "STRUTS", then "NSTRUTS NKINKS", then one line per strut
// "COMP_A COMP_B EDGE_A EDGE_B S T LENGTH COMPRESSION" and one per kink
// "COMPONENT VERTEX MINRAD COMPRESSION". See docs/file-formats.md.

#include <string>
#include <vector>

#include "taut/geom/link.hpp"

namespace taut::io {

struct StrutRecord {
  int comp_a = 0, comp_b = 0, edge_a = 0, edge_b = 0;
  double s = 0, t = 0;         ///< positions along the edges, in [0, 1]
  double length = 0;           ///< the chord's length
  double compression = 0;      ///< its multiplier (the force along it)
};

struct KinkRecord {
  int component = 0, vertex = 0;
  double minrad = 0, compression = 0;
};

struct StrutsFile {
  std::vector<StrutRecord> struts;
  std::vector<KinkRecord> kinks;
};

/// Parses a strut file; `name` is used in errors. Throws ParseError ("FILE:LINE: what was
/// expected").
StrutsFile read_struts(const std::string& text, const std::string& name);

/// Reads and parses a strut file. Throws ParseError (also for an unreadable file).
StrutsFile read_struts_file(const std::string& path);

/// Throws ParseError (naming the line of the record) unless every strut and kink refers to an
/// edge or vertex of `link`.
void check_struts_fit(const StrutsFile& file, const geom::Link& link, const std::string& name);

std::string write_struts(const StrutsFile& file);

}  // namespace taut::io
