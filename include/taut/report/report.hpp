#pragma once
// The HTML report of a run directory (taut tighten, adsorb or inflate): one self-contained file
// that works offline and makes no network request (a Content-Security-Policy forbids them):
// an interactive 3D view of the tube (three.js, bundled at build time; rotate, zoom, struts on
// and off, colour by curvature), the surface of a Walker run, a player over the run's frames
// (RUNDIR/frames.json), the plots of report/plots.hpp and the summary table.

#include <string>
#include <vector>

#include "taut/report/plots.hpp"

namespace taut::report {

struct ReportOptions {
  /// Grid cells along the longest side of the box of the surface mesh (Walker runs).
  int surface_cells = 36;
  /// Throws std::invalid_argument naming the bad field.
  void validate() const;
};

struct Report {
  std::string html;
  RunKind kind = RunKind::tighten;
  int struts = 0;          ///< struts drawn (tighten runs)
  int kinked_regions = 0;  ///< of the final curve (tighten runs)
  int frames = 0;          ///< frames in the player
  int surface_triangles = 0;
  std::vector<std::string> notes;  ///< what the report could not show, and why
};

/// Reads RUNDIR (summary.json, log.csv, final.vect, and frames.json, f.csv when present).
/// Throws std::invalid_argument naming the file (FILE:LINE where there is one) when a file the
/// report needs is missing or malformed.
Report build_report(const std::string& rundir, const ReportOptions& options = {});

}  // namespace taut::report
