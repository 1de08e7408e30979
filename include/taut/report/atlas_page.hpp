#pragma once
// The web page of a shipped atlas (data/atlas, or what `taut atlas --export` wrote): one
// self-contained HTML file that works offline, like the paper's Fig. 11 for every type: the
// table of all rows against the published figures, and a panel for the type chosen in it (click a
// row, or open the page at #NAME) with the 3D view of the tube and its struts, the contact map,
// the curvature along the curve and the type's figures.

#include <map>
#include <string>

#include "taut/atlas/summary.hpp"

namespace taut::report {

struct AtlasPage {
  std::string html;
  int types = 0;  ///< panels in the page
};

/// Reads DIR/atlas.csv and the curves it names. Throws io::ParseError for a malformed table or
/// curve file.
AtlasPage build_atlas_page(const std::string& shipped_dir, const std::map<std::string, atlas::Published>& published = {});

}  // namespace taut::report
