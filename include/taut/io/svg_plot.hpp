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

/// A further curve of a LinePlot, over the same x.
struct Series {
  std::string name;
  std::vector<double> y;
};

struct LinePlot {
  std::string title, x_label, y_label;
  std::vector<double> x, y;  ///< one polyline; NaN or inf values break it
  /// x intervals shaded behind the curve (e.g. kinked regions).
  std::vector<std::pair<double, double>> highlights;
  std::vector<Series> more;  ///< further curves over x, with a legend
  std::string y_name;        ///< the first curve's name in the legend (when there are more)
  bool log_y = false;        ///< logarithmic y axis (values <= 0 are left out)
  bool from_zero = true;     ///< linear y axis from 0 (else from the smallest value)
};

std::string line_plot_svg(const LinePlot& plot);

}  // namespace taut::io
