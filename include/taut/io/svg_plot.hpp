#pragma once
// Clean, self-contained SVG plots: the self-contact map of the Atlas of tight knots (Ashton et
// al. Figs. 7, 11) and line plots along the curve (1/MinRad, Fig. 13). The data are prepared by
// the caller (arc-length positions normalised to [0, 1]); this module only draws.

#include <array>
#include <string>
#include <utility>
#include <vector>

namespace taut::io {

struct ContactMap {
  std::string title;
  /// Arc-length interval [a, b) of each component, as fractions of the total length.
  std::vector<std::pair<double, double>> components;
  /// Each strut's two end positions (fractions of the total length); drawn at (s, t) and (t, s).
  std::vector<std::array<double, 2>> struts;
  /// Positions of kinked vertices, marked on the diagonal.
  std::vector<double> kinks;
};

std::string contact_map_svg(const ContactMap& map);

struct LinePlot {
  std::string title, x_label, y_label;
  std::vector<double> x, y;  ///< one polyline; NaN or inf values break it
  /// x intervals shaded behind the curve (e.g. kinked regions).
  std::vector<std::pair<double, double>> highlights;
};

std::string line_plot_svg(const LinePlot& plot);

}  // namespace taut::io
