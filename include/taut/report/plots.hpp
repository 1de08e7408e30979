#pragma once
// The plots of a curve and of a run directory, as SVG (io::svg_plot draws them): the data are
// prepared here, for `taut plot` and for the HTML report.

#include <string>
#include <vector>

#include "taut/geom/link.hpp"
#include "taut/io/svg_plot.hpp"
#include "taut/thickness/thickness.hpp"

namespace taut::report {

/// The self-contact map of the Atlas of tight knots (Ashton et al. Figs. 7, 11): each strut at
/// its two arc-length positions, components as bands, kinked vertices on the diagonal.
/// The positions of the contact map: struts as pairs of arc-length fractions of the whole link,
/// kinks as fractions, components as bands (the data of contact_map_plot, for pages that draw it).
io::ContactMap contact_map_of(const geom::Link& link, const thickness::ThicknessReport& r);
std::string contact_map_plot(const std::string& name, const geom::Link& link,
                             const thickness::ThicknessReport& r);

/// thickness / MinRad against arc length / thickness (Fig. 13), kinked vertices shaded.
std::string curvature_plot(const std::string& name, const geom::Link& link,
                           const thickness::ThicknessReport& r);

/// The number of kinked regions: maximal runs of consecutive kinked vertices (around the loop on
/// closed components).
int kinked_regions(const geom::Link& link, const thickness::ThicknessReport& r);

/// Which command wrote a run directory, from the header of its log.csv.
enum class RunKind { tighten, adsorb, inflate };
/// Throws std::invalid_argument (FILE:LINE: ...) when log.csv is missing or of no run command.
RunKind run_kind(const std::string& rundir);
const char* run_kind_name(RunKind kind);

/// The named columns of a CSV file written by taut (header line, then numbers), or
/// std::invalid_argument with FILE:LINE.
std::vector<std::vector<double>> read_csv_columns(const std::string& path,
                                                  const std::vector<std::string>& names);

/// The convergence of a run from log.csv: Rop_p per step (tighten), the bending energy per
/// iteration with step (2) shaded (adsorb), the rope-length per outer iteration (inflate).
std::string convergence_plot(const std::string& rundir);

/// All plots of a run's log.csv: the one above, and for tighten the residual (log scale) per
/// step, Rop_p and the residual against CPU time; for adsorb the energies and ||B||, ||C|| (log
/// scale); for inflate min rho_G and its spread.
std::vector<std::string> run_plots(const std::string& rundir);

/// The global radius of curvature rho_G of a polygon at each vertex against arc length (Walker
/// Remark 8 on the sampled curve; Gonzalez-Maddocks), with its minimum in the title.
std::string rho_along_polygon_plot(const std::string& name, const geom::Link& link);

/// rho_G (or the penalty weight f) along an inflated knot, from RUNDIR/f.csv (Walker Fig. 14).
std::string along_curve_plot(const std::string& rundir, bool weight);

}  // namespace taut::report
